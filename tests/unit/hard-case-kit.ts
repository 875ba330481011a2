// What the hard-case suites share: the module, the variants they run, the table of
// figures printed at the end, and one way to draw a scene and measure a variant
// against the reference renderer (with the NaN and opacity checks every case makes).
import { afterAll, beforeAll, expect } from 'vitest';
import { EaselCore, type Options } from '../../web/src/engine/core';
import { loadModule } from './module';

/** The module's core; set before the first test of a suite that calls useHardCases(). */
export let core: EaselCore;

export const RASTERS = ['halfspace', 'dda'] as const;
export type Raster = (typeof RASTERS)[number];
export const findings: Record<string, string | number>[] = [];

/** Loads the module before the suite's tests and prints the findings after them. */
export function useHardCases(): void {
  beforeAll(async () => {
    core = new EaselCore(await loadModule());
  });
  afterAll(() => console.table(findings));
}

export function loadView(points: number[][], indices: number[], uvs?: number[][]) {
  core.loadMesh({ positions: new Float32Array(points.flat()), indices: new Uint32Array(indices), uvs: uvs && new Float32Array(uvs.flat()) });
  core.setObjectTransform(0, { translate: [0, 0, 0] });
}

/** Options, then the reference picture for them. */
export function drawScene(o: Options) {
  core.set({ shading: 'flat', cull: false, zbuffer: true, ...o, debug: 'none' });
  core.referenceRender();
}

/** Draws with one variant; checks the buffers for NaN; returns the error and a copy of the picture. */
export function measure(raster: Raster, label: string, notes = '') {
  core.set({ raster, debug: 'none' });
  core.render();
  const { rgba } = core.pixels();
  const depth = core.depth();
  if (depth) expect(depth.every((z) => z >= 0 && z <= 1), `${label}: depth`).toBe(true);
  for (let i = 3; i < rgba.length; i += 4) if (rgba[i] !== 255) expect.fail(`${label}: alpha at pixel ${(i - 3) / 4}`);
  expect(core.referenceDepth().every((z) => z >= 0 && z <= 1)).toBe(true);
  const error = core.error();
  findings.push({ case: label, raster, coverage: Number(error.coverage.toFixed(5)), maxDiff: error.maxDiff,
                  psnr: Number(error.psnr.toFixed(1)), depthOrder: error.depthOrder, notes });
  return { error, rgba };
}
