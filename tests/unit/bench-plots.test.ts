// The benchmark's plots: plain SVG, one point per row shown, fitted lines, log axes.
import { describe, expect, test } from 'vitest';
import { speedErrorPlot, speedErrorRows, timeTrianglesPlot } from '../../web/src/ui/benchmarks/plots.js';
import { logAxis, place, tickLabel } from '../../web/src/ui/benchmarks/svg.js';
import { DRAGONS, ladder, row } from './bench-rows';

const points = (svg: string) =>
  [...svg.matchAll(/<(circle|rect) class="bp-point"[^>]*data-renderer="([^"]*)" data-model="([^"]*)"/g)].map(
    (m) => `${m[2]} ${m[3]} ${m[1]}`,
  );

describe('speed against error', () => {
  const rows = [
    row({
      model: 'teapot',
      renderer: 'easel:halfspace',
      fps: 400,
      error: { coverage: 0, maxDiff: 1, meanDiff: 1e-4, psnr: 90 },
    }),
    row({
      model: 'teapot',
      renderer: 'canvas2d',
      fps: 150,
      error: { coverage: 0.002, maxDiff: 90, meanDiff: 1.4, psnr: 33 },
    }),
    row({
      model: 'bunny',
      renderer: 'webgl2',
      fps: 15,
      error: { coverage: 4e-5, maxDiff: 100, meanDiff: 0.014, psnr: null },
    }),
    // An exact picture: drawn at the floor of the log axis.
    row({
      model: 'spot',
      renderer: 'easel:dda',
      fps: 450,
      error: { coverage: 0, maxDiff: 0, meanDiff: 0, psnr: null },
    }),
    // Not shown: another mode, no reference (wireframe), a tessellated teapot.
    row({ model: 'teapot', renderer: 'easel:halfspace', mode: 'phong' }),
    row({ model: 'teapot', renderer: 'easel:halfspace', mode: 'wireframe', error: null }),
    row({ model: 'teapot-12', renderer: 'easel:halfspace', tessellation: 12 }),
  ];

  test('has one point per renderer and model, in Gouraud', () => {
    const svg = speedErrorPlot(rows);
    expect(points(svg)).toEqual([
      'easel:halfspace teapot circle',
      'canvas2d teapot circle',
      'webgl2 bunny circle',
      'easel:dda spot circle',
    ]);
    expect(speedErrorRows(rows)).toHaveLength(4);
  });

  test('is a standalone SVG document with its axes and legend labelled', () => {
    const svg = speedErrorPlot(rows);
    expect(svg.startsWith('<svg xmlns="http://www.w3.org/2000/svg"')).toBe(true);
    expect(svg.trimEnd().endsWith('</svg>')).toBe(true);
    expect(svg).toContain('mean colour difference from the exact reference');
    expect(svg).toContain('frames per second (log)');
    for (const renderer of ['easel:halfspace', 'canvas2d', 'webgl2', 'easel:dda'])
      expect(svg).toContain(`>${renderer}</text>`);
    expect(svg).toContain('>≤10⁻⁶</text>'); // the exact picture sits at the floor
  });

  test('puts faster higher and closer further left', () => {
    const svg = speedErrorPlot(rows);
    const at = (model: string) => {
      const m = new RegExp(`cx="([\\d.]+)" cy="([\\d.]+)"[^>]*><title>[^<]*${model}`).exec(
        svg.replace(/ data-[a-z]+="[^"]*"/g, ''),
      );
      return m ? [Number(m[1]), Number(m[2])] : null;
    };
    const halfspace = at('easel:halfspace, teapot')!;
    const canvas = at('canvas2d, teapot')!;
    expect(halfspace[0]).toBeLessThan(canvas[0]);
    expect(halfspace[1]).toBeLessThan(canvas[1]); // y grows downwards
  });

  test('escapes what it writes', () => {
    expect(speedErrorPlot([row({ model: '<mine & yours>', renderer: 'easel:halfspace' })])).toContain(
      '&lt;mine &amp; yours&gt;',
    );
  });
});

describe('frame time against triangles', () => {
  const rows = [
    ...ladder('easel:halfspace', DRAGONS, 4, 0.00008),
    ...ladder(
      'easel:halfspace',
      [
        ['teapot', 2256],
        ['teapot-24', 36672],
      ],
      1,
      0.0002,
    ),
    ...ladder('canvas2d', DRAGONS, 6, 0.001),
    row({ model: 'bunny', renderer: 'canvas2d', triangles: 69451 }),
  ];

  test('has one point per ladder row, squares for the teapot, and a fitted line per renderer and ladder', () => {
    const svg = timeTrianglesPlot(rows);
    expect(points(svg)).toHaveLength(DRAGONS.length * 2 + 2);
    expect(points(svg).filter((p) => p.endsWith('rect'))).toEqual([
      'easel:halfspace teapot rect',
      'easel:halfspace teapot-24 rect',
    ]);
    expect(svg.match(/<polyline class="bp-fit"/g)).toHaveLength(3);
    expect(svg).toContain('easel:halfspace, dragon: 80.0 µs per 1,000 triangles');
  });

  test('spans the triangle counts on a log axis', () => {
    const svg = timeTrianglesPlot(rows);
    for (const tick of ['1k', '10k', '100k', '1M']) expect(svg).toContain(`>${tick}</text>`);
  });
});

describe('log axes', () => {
  test('run from decade to decade, with 2 and 5 between when short', () => {
    expect(logAxis([3, 70])).toMatchObject({ min: 1, max: 100, ticks: [1, 2, 5, 10, 20, 50, 100] });
    expect(logAxis([3, 700]).ticks).toEqual([1, 10, 100, 1000]);
    expect(logAxis([0.002, 30000]).ticks).toEqual([0.001, 0.01, 0.1, 1, 10, 100, 1000, 10000, 100000]);
  });

  test('place values by their logarithm, and values under the floor at it', () => {
    const axis = logAxis([1, 100]);
    expect(place(axis, 10, 0, 200)).toBe(100);
    const floored = logAxis([0, 0.5], 1e-3);
    expect(floored.clamped).toBe(true);
    expect(place(floored, 0, 0, 300)).toBe(0);
  });

  test('label ticks briefly', () => {
    expect([1500, 2e6, 0.01, 1e-5, 2e-5, 100].map(tickLabel)).toEqual(['1.5k', '2M', '0.01', '10⁻⁵', '2×10⁻⁵', '100']);
  });
});
