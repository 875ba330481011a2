// The benchmark's command line, run for real on the built page with its smallest
// plan: it measures, writes latest.json in the schema, latest.md with the
// paper's Table 1, the plots and the hard cases, and exits 0. (Its figures are not
// judged here: a benchmark reports, it does not fail because a figure is slow.)
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { expect, test } from './fixtures';

test('npm run bench -- --plan tiny measures and writes every output', async () => {
  test.setTimeout(300_000);
  const out = fs.mkdtempSync(path.join(os.tmpdir(), 'easel-bench-'));
  const run = spawnSync(process.execPath, ['bench/speed-error.mjs', '--plan', 'tiny', '--out', out, '--port', '4275'], { encoding: 'utf8', timeout: 280_000 });
  expect(run.status, `${run.stdout}\n${run.stderr}`).toBe(0);
  const result = JSON.parse(fs.readFileSync(path.join(out, 'latest.json'), 'utf8'));
  expect(result).toMatchObject({ width: 800, height: 600, cores: expect.any(Number), browser: expect.stringMatching(/Chrome/) });
  expect(result.rows.length).toBeGreaterThanOrEqual(2);
  for (const row of result.rows) {
    expect(row).toMatchObject({ model: expect.any(String), triangles: expect.any(Number), mode: expect.any(String), renderer: expect.stringMatching(/^(easel:\w+|canvas2d|webgl2)$/),
                                medianMs: expect.any(Number), p95Ms: expect.any(Number), fps: expect.any(Number), heapBytes: expect.any(Number) });
    expect(row.medianMs).toBeGreaterThan(0);
    expect(Object.keys(row.stages)).toEqual(expect.arrayContaining(['object', 'raster', 'present']));
    expect(row.error.coverage).toBeGreaterThanOrEqual(0);
    expect(row.error.coverage).toBeLessThanOrEqual(1);
  }
  expect(result.hardCases.some((c: { raster: string; holds: boolean }) => c.raster === 'halfspace' && c.holds)).toBe(true);
  const report = fs.readFileSync(path.join(out, 'latest.md'), 'utf8');
  expect(report).toMatch(/42\.7/); // the paper's teapot, beside ours
  for (const plot of ['speed-error.svg', 'time-triangles.svg']) expect(fs.readFileSync(path.join(out, plot), 'utf8')).toMatch(/^<svg/);
});
