// What the hard-case suites share: the module, the variants they run, one way to show
// a scene (web/src/labs/hard-case-scenes.js) and measure a variant against the reference
// renderer, and the findings: one row per case and variant with its figures, the
// invariant the case must keep, in words, and whether that variant kept it. Every
// variant is judged; the half-space one must keep every invariant (a case it is known
// to break is kept as an `it.fails` test naming the finding). The table is printed at
// the end of each suite, and with EASEL_HARD_CASES_OUT=<folder> also written there as
// <suite>.json for the benchmark (bench/hard-cases.mjs).
import fs from 'node:fs';
import path from 'node:path';
import { afterAll, beforeAll, expect } from 'vitest';
import { EaselCore } from '../../web/src/engine/core';
import type { Options } from '../../web/src/engine/options';
import type { Scene } from '../../web/src/labs/hard-case-scenes.js';
import { loadModule } from './module';

/** The module's core; set before the first test of a suite that calls useHardCases(). */
export let core: EaselCore;

export const RASTERS = ['halfspace', 'dda'] as const;
export type Raster = (typeof RASTERS)[number];

export type Figures = Record<string, string | number>;
export interface Finding {
  case: string;
  raster: string;
  invariant: string;
  holds: boolean;
  [figure: string]: string | number | boolean;
}
export const findings: Finding[] = [];

/** Loads the module before the suite's tests; prints and writes the findings after them. */
export function useHardCases(suite: string): void {
  beforeAll(async () => {
    core = new EaselCore(await loadModule());
  });
  afterAll(() => {
    const columns = [...new Set(findings.flatMap((f) => Object.keys(f)))].filter((k) => k !== 'invariant');
    console.table(findings, columns);
    const out = process.env.EASEL_HARD_CASES_OUT;
    if (!out) return;
    fs.mkdirSync(out, { recursive: true });
    fs.writeFileSync(path.join(out, `${suite}.json`), JSON.stringify(findings, null, 1));
  });
}

/** Loads the scene's triangles where they are given (no centring) and sets its target
 * and camera, flat shaded without culling unless `o` says otherwise; draws the reference. */
export function show(scene: Scene, o: Options = {}) {
  core.loadMesh({
    positions: new Float32Array(scene.points.flat()),
    indices: new Uint32Array(scene.indices),
    uvs: scene.uvs && new Float32Array(scene.uvs.flat()),
  });
  core.setObjectTransform(0, { translate: [0, 0, 0] });
  drawScene({ width: scene.width, height: scene.height, camera: scene.camera, ...o });
}

/** Sets the options (flat shading, no culling unless given) and draws the reference. */
export function drawScene(o: Options) {
  core.set({ shading: 'flat', cull: false, zbuffer: true, ...o, debug: 'none' });
  core.referenceRender();
}

export type Measured = ReturnType<typeof measure>;

/** Draws with one variant; checks its buffers for NaN; returns the error and a copy of the picture. */
export function measure(raster: Raster) {
  core.set({ raster, debug: 'none' });
  core.render();
  const { rgba } = core.pixels();
  const depth = core.depth();
  if (depth)
    expect(
      depth.every((z) => z >= 0 && z <= 1),
      `${raster}: depth`,
    ).toBe(true);
  for (let i = 3; i < rgba.length; i += 4)
    if (rgba[i] !== 255) expect.fail(`${raster}: alpha ${rgba[i]} at pixel ${(i - 3) / 4}`);
  expect(
    core.referenceDepth().every((z) => z >= 0 && z <= 1),
    'reference depth',
  ).toBe(true);
  return { error: core.error(), rgba };
}

/** The error figures every row shows. */
export function errorFigures(e: Measured['error']): Figures {
  return {
    coverage: Number(e.coverage.toFixed(5)),
    maxDiff: e.maxDiff,
    psnr: Number(e.psnr.toFixed(1)),
    depthOrder: e.depthOrder,
  };
}

/** Whether `check` (expect calls) passes; an error that is not a failed expectation is a bug, and thrown. */
function passes(check: () => void): boolean {
  try {
    check();
    return true;
  } catch (error) {
    if ((error as Error)?.name !== 'AssertionError') throw error;
    return false;
  }
}

/**
 * One case on every variant: `run(raster)` draws it and returns what was measured,
 * `figures(m)` the row's figures, `check(m)` the invariant in expect calls. Each
 * variant's row records whether it held; the half-space variant must keep it unless
 * `enforce` is false (a known finding, asserted by its own `it.fails`).
 */
export function eachRaster<M>(
  label: string,
  invariant: string,
  run: (raster: Raster) => M,
  figures: (m: M) => Figures,
  check: (m: M) => void,
  enforce = true,
): M[] {
  const measured = RASTERS.map((raster) => {
    const m = run(raster);
    findings.push({ case: label, raster, invariant, holds: passes(() => check(m)), ...figures(m) });
    return m;
  });
  if (enforce) check(measured[RASTERS.indexOf('halfspace')]); // fails with the expectation's own message
  return measured;
}
