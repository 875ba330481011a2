// latest.md: the paper's Table 1 beside ours, speed against error per renderer,
// cost against work, memory, and the hard cases raster by raster.
import { describe, expect, test } from 'vitest';
import { markdownReport, table } from '../../web/src/ui/benchmarks/report.js';
import type { BenchResult } from '../../web/src/ui/benchmarks/report';
import { DRAGONS, ladder, row } from './bench-rows';

const rows = [
  row({ model: 'teapot', triangles: 2256, renderer: 'easel:halfspace', fps: 417.5 }),
  row({
    model: 'teapot',
    triangles: 2256,
    renderer: 'webgl2',
    fps: 111.2,
    error: { coverage: 5e-5, maxDiff: 116, meanDiff: 0.0104, psnr: 54.2 },
  }),
  row({
    model: 'spot',
    triangles: 5856,
    renderer: 'easel:halfspace',
    fps: 433.1,
    error: { coverage: 0, maxDiff: 0, meanDiff: 0, psnr: null },
  }),
  row({
    model: 'teapot',
    triangles: 2256,
    renderer: 'easel:halfspace',
    mode: 'wireframe',
    error: null,
    depthOrder: null,
    versusWebgl2: { coverage: 0.0125, maxDiff: 200, meanDiff: 0.5, psnr: 30 },
    streams: ['position', 'color'],
  }),
  ...ladder('easel:halfspace', DRAGONS, 4, 0.00008),
];

const result: BenchResult = {
  browser:
    'Mozilla/5.0 (X11; Linux x86_64) AppleWebKit/537.36 (KHTML, like Gecko) HeadlessChrome/156.0.0.0 Safari/537.36',
  browserVersion: '156.0.8078.73',
  cores: 2,
  commit: '0123456789abcdef0123456789abcdef01234567',
  dirty: false,
  width: 800,
  height: 600,
  isolated: true,
  plan: 'quick',
  date: '2026-12-12T09:00:00.000Z',
  elapsedS: 61.4,
  rows,
  hardCases: [
    {
      case: 'closed mesh',
      raster: 'halfspace',
      invariant: 'every covered pixel exactly once',
      holds: true,
      doubleHits: 0,
      psnr: null,
    },
    {
      case: 'far off screen',
      raster: 'dda',
      invariant: 'covers what the oracle covers',
      holds: false,
      coverage: 0.00123456,
      note: 'x | y',
    },
    {
      case: 'closed mesh',
      raster: 'dda',
      invariant: 'every covered pixel exactly once',
      holds: true,
      doubleHits: 0,
      psnr: Infinity,
    },
    {
      case: 'closed mesh',
      raster: 'canvas2d',
      invariant: 'every covered pixel exactly once',
      holds: null,
      coverage: 0,
    },
  ],
  missing: ['bunny'],
  failures: [{ what: 'dragon, gouraud, canvas2d', message: 'the page crashed' }],
};

const section = (md: string, title: string) => {
  const start = md.indexOf(`\n## ${title}`);
  expect(start, title).toBeGreaterThan(0);
  const end = md.indexOf('\n## ', start + 1);
  return md.slice(start, end < 0 ? undefined : end);
};

describe('the report', () => {
  const md = markdownReport(result);

  test('says where and how it was measured', () => {
    expect(md.startsWith('# Speed against error\n')).toBe(true);
    expect(md).toContain(
      'Chromium 156.0.8078.73 (headless) on 2 cores at 800 × 600, cross-origin isolated, commit `0123456`:',
    );
    expect(markdownReport({ ...result, dirty: true })).toContain('commit `0123456` with uncommitted changes:');
    expect(md).toContain('the quick set (`npm run bench -- --quick`), 8 rows in 61 s');
  });

  test("sets the paper's Table 1 beside ours, Spot standing in for the X-Wing, with the triangles measured", () => {
    const paper = section(md, 'Table 1');
    expect(paper).toContain('| model | triangles (paper) | triangles (measured) | paper | easel:halfspace | webgl2 |');
    expect(paper).toContain('| Teapot | 2,256 | 2,256 | 42.7 | 418 | 111 |');
    expect(paper).toContain('| X-Wing (paper) / Spot (here) | 6,124 | 5,856 | 36.5 | 433 | — |');
    expect(paper).toContain('| Bunny | 69,451 | — | 11.3 | — | — |');
    expect(paper).toMatch(/\| Dragon \| 871,414 \| 871,414 \| 1\.4 \| [\d.]+ \| — \|/);
    // A bunny of another count is printed as measured, not as the paper's.
    const other = markdownReport({
      ...result,
      rows: [...rows, row({ model: 'bunny', triangles: 69666, renderer: 'easel:halfspace', fps: 80 })],
    });
    expect(section(other, 'Table 1')).toContain('| Bunny | 69,451 | 69,666 | 11.3 | 80.0 | — |');
    expect(paper).toContain('2.6 GHz Xeon Mac');
  });

  test('gives speed against error renderer by renderer, every mode, with the figures against WebGL2', () => {
    const speed = section(md, 'Speed against error');
    expect(speed).toContain('![Speed against error](speed-error.svg)');
    expect(speed.indexOf('### easel:halfspace')).toBeLessThan(speed.indexOf('### webgl2'));
    expect(speed).toContain(
      '| teapot | 2,256 | gouraud | 1 | 418 | 10.0 | 12.0 | 0% | 1 | 0.010 | 60.0 | 0 | — | — | — |',
    );
    expect(speed).toContain('| spot | 5,856 | gouraud | 1 | 433 | 10.0 | 12.0 | 0% | 0 | 0 | ∞ | 0 |');
    // Wireframe: no reference, but the comparison with WebGL2.
    expect(speed).toContain(
      '| teapot | 2,256 | wireframe | 1 | 100 | 10.0 | 12.0 | — | — | — | — | — | 1.3% | 0.50 | 30.0 |',
    );
  });

  test('says how the two WebGL2 rows differ beside Table 1, and keeps webgl2-app out of the memory', () => {
    const app = row({
      model: 'teapot',
      triangles: 2256,
      renderer: 'webgl2-app',
      fps: 300,
      streams: [],
      heapBytes: 2 ** 30,
    });
    const report = markdownReport({ ...result, rows: [...rows, app] });
    const paper = section(report, 'Table 1');
    expect(paper).toContain('`webgl2` is the pipeline’s own triangle list drawn on the GPU');
    expect(paper).toContain('`webgl2-app` is WebGL2 as an application uses it, where `webgl2` is');
    expect(paper).toContain('Gouraud only');
    expect(paper).toContain('| Teapot | 2,256 | 2,256 | 42.7 | 418 | 111 | 300 |');
    // Each renderer against it, the ratio to quote; models without an app row are left out.
    expect(paper).toContain('### Against WebGL2 as an application uses it');
    expect(paper).toContain('| model | webgl2-app fps | easel:halfspace | webgl2 |');
    expect(paper).toContain('| Teapot | 300 | 1.39× | 0.37× |');
    expect(paper).not.toMatch(/\| Spot \| \d/);
    expect(section(report, 'Speed against error')).toContain('### webgl2-app');
    const memory = section(report, 'Memory per scene');
    expect(memory).toContain('| teapot | 2,256 | 64 MiB | 64 MiB |');
    expect(memory).not.toContain('| gouraud |  | webgl2-app');
    // Without either row, neither is described.
    expect(md).not.toContain('`webgl2-app` is');
    expect(md).not.toContain('Against WebGL2 as an application');
  });

  test('says how many threads the easel rows drew on, and the one-thread row beside them', () => {
    const app = row({ model: 'teapot', triangles: 2256, renderer: 'webgl2-app', fps: 300, threads: null });
    const many = rows.map((r) =>
      r.renderer === 'easel:halfspace' && r.mode !== 'wireframe' ? { ...r, threads: 2 } : r,
    );
    const alone = row({ model: 'teapot', triangles: 2256, renderer: 'easel:halfspace@1', fps: 209, threads: 1 });
    const report = markdownReport({ ...result, rows: [...many, alone, app] });
    const paper = section(report, 'Table 1');
    expect(paper).toContain(
      'The easel rows are drawn on 2 threads, the render thread and 1 more (wireframe on one: lines are drawn on one thread); `easel:halfspace@1` on the render thread alone.',
    );
    expect(paper).toContain(
      '`easel:halfspace@1` is the exact variant with its raster stage on the render thread alone',
    );
    expect(paper).toContain('| Teapot | 300 | 1.39× | 0.37× | 0.70× |');
    expect(section(report, 'Speed against error')).toContain('| teapot | 2,256 | gouraud | 2 | 418 |');
    // All on one thread: said so.
    expect(section(markdownReport({ ...result, rows: [...rows, app] }), 'Table 1')).toContain(
      'Every easel row is drawn on one thread, the render thread.',
    );
  });

  test('fits cost against work', () => {
    const cost = section(md, 'Cost against work');
    expect(cost).toContain('![Frame time against triangles](time-triangles.svg)');
    expect(cost).toContain('| easel:halfspace | 80.0 | 4.00 |');
    expect(cost).toContain('| dragon | 871,414 | 73.7 |');
  });

  test('shows the memory and the streams of each scene', () => {
    const memory = section(md, 'Memory per scene');
    expect(memory).toContain('| teapot | 2,256 | 64 MiB | 64 MiB |');
    expect(memory).toContain('| wireframe | position, color | easel:halfspace | teapot |');
    expect(memory).toContain('| teapot | gouraud | position, normal, color, depth | 3.50 MiB |');
  });

  test('groups the hard cases by raster, failures marked', () => {
    const hard = section(md, 'Hard cases');
    expect(hard).toContain('### halfspace: 1 of 1 hold');
    expect(hard).toContain('| closed mesh | every covered pixel exactly once | holds | doubleHits 0; psnr ∞ |');
    expect(hard).toContain('### dda: 1 of 2 hold');
    expect(hard.slice(hard.indexOf('### dda'))).toContain(
      '| closed mesh | every covered pixel exactly once | holds | doubleHits 0; psnr ∞ |',
    );
    expect(hard).toContain(
      '| far off screen | covers what the oracle covers | **fails** | coverage 0.001235; note x \\| y |',
    );
    expect(hard).toContain('### canvas2d: 0 of 1 hold, 1 not measured');
    expect(hard).toContain('| closed mesh | every covered pixel exactly once | not measured | coverage 0 |');
  });

  test('names what it could not measure', () => {
    const missing = section(md, 'Not measured');
    expect(missing).toContain('- bunny: not in this deployment');
    expect(missing).toContain('- dragon, gouraud, canvas2d: the page crashed');
  });
});

test('a table has a header, an alignment row and escaped cells', () => {
  expect(table(['a', 'b'], [['x|y', '2']])).toBe('| a | b |\n| --- | ---: |\n| x\\|y | 2 |');
});
