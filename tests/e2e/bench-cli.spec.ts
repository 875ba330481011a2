// The benchmark's command line, run for real on the built page with its smallest
// plan: it measures, writes latest.json with where it was measured, latest.md with
// the paper's Table 1 beside the figures of this run, the plots and the hard cases,
// and exits 0. Without --save it leaves the repository's results alone. (Its figures
// are not judged here: a benchmark reports, it does not fail because a figure is slow.)
import { spawnSync } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import * as f from '../../web/src/ui/benchmarks/format.js';
import { expect, test } from './fixtures';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const results = path.join(root, 'bench/results');
const out = path.join(root, 'bench/out');

/** The sha256 of every file of the repository's results. */
const resultsDigest = () =>
  fs
    .readdirSync(results)
    .sort()
    .map(
      (name) =>
        `${name} ${crypto
          .createHash('sha256')
          .update(fs.readFileSync(path.join(results, name)))
          .digest('hex')}`,
    );

test('npm run bench -- --plan tiny measures, writes every output to bench/out/, and leaves bench/results/ alone', async () => {
  test.setTimeout(300_000);
  const before = resultsDigest();
  fs.rmSync(path.join(out, 'latest.json'), { force: true });
  const run = spawnSync(process.execPath, ['bench/speed-error.mjs', '--plan', 'tiny', '--port', '4275'], {
    cwd: root,
    encoding: 'utf8',
    timeout: 280_000,
  });
  expect(run.status, `${run.stdout}\n${run.stderr}`).toBe(0);
  expect(resultsDigest()).toEqual(before);

  const result = JSON.parse(fs.readFileSync(path.join(out, 'latest.json'), 'utf8'));
  const head = spawnSync('git', ['rev-parse', 'HEAD'], { cwd: root, encoding: 'utf8' }).stdout.trim();
  expect(result).toMatchObject({
    width: 800,
    height: 600,
    cores: expect.any(Number),
    browser: expect.stringMatching(/Chrome/),
    browserVersion: expect.stringMatching(/^\d+\.\d+\.\d+\.\d+$/),
    commit: head,
    dirty: expect.any(Boolean),
  });
  expect(Date.now() - Date.parse(result.date)).toBeLessThan(600_000);
  expect(result.rows.length).toBeGreaterThanOrEqual(2);
  for (const row of result.rows) {
    expect(row).toMatchObject({
      model: expect.any(String),
      triangles: expect.any(Number),
      mode: expect.any(String),
      renderer: expect.stringMatching(/^(easel:\w+|canvas2d|webgl2)$/),
      medianMs: expect.any(Number),
      p95Ms: expect.any(Number),
      fps: expect.any(Number),
      heapBytes: expect.any(Number),
    });
    expect(row.medianMs).toBeGreaterThan(0);
    expect(Object.keys(row.stages)).toEqual(expect.arrayContaining(['object', 'raster', 'present']));
    expect(row.error.coverage).toBeGreaterThanOrEqual(0);
    expect(row.error.coverage).toBeLessThanOrEqual(1);
  }
  expect(result.hardCases.some((c: { raster: string; holds: boolean }) => c.raster === 'halfspace' && c.holds)).toBe(
    true,
  );
  // A renderer that cannot show what an invariant needs (which triangle won a pixel) has not kept it: not measured, never "holds".
  type HardCaseRow = { case: string; raster: string; invariant: string; holds: boolean | null; depthOrder: number };
  const unmeasured = (result.hardCases as HardCaseRow[]).filter(
    (c) => c.depthOrder < 0 && c.invariant.includes('depth order'),
  );
  expect(unmeasured.length).toBeGreaterThan(0);
  for (const c of unmeasured) expect(c.holds, `${c.case} on ${c.raster}`).not.toBe(true);

  // Table 1's teapot row carries this run's triangles and frame rates, renderer by renderer.
  const report = fs.readFileSync(path.join(out, 'latest.md'), 'utf8');
  const teapot = (renderer: string) =>
    result.rows.find(
      (r: { model: string; renderer: string; mode: string }) =>
        r.model === 'teapot' && r.renderer === renderer && r.mode === 'gouraud',
    );
  const cells = ['easel:halfspace', 'canvas2d'].map((r) => f.fps(teapot(r).fps));
  expect(report).toContain(
    `| Teapot | 2,256 | ${f.count(teapot('easel:halfspace').triangles)} | 42.7 | ${cells.join(' | ')} |`,
  );
  expect(report).toContain(`commit \`${head.slice(0, 7)}\``);
  for (const plot of ['speed-error.svg', 'time-triangles.svg'])
    expect(fs.readFileSync(path.join(out, plot), 'utf8')).toMatch(/^<svg/);
});
