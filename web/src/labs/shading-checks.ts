// What the shading labs' checks share: meshes whose vertex normals the reference
// averages from their faces, and pictures compared within a tolerance of colour.
// A shaded picture is worked out in floats by the reference and in doubles by a
// stage in JavaScript: a colour that lands near the middle of two 8-bit levels
// may round to either, so one level of difference is rounding, not a bug.
import { show, type Finding, type Picture } from '../engine/lab-check';
import type { LabRunner } from '../engine/lab-runner';
import type { Material } from '../engine/core';
import { IDENTITY, setPose, type Pose } from '../engine/lab-scene';
import { heatMap } from '../engine/picture-diff';

export interface MeshData {
  positions: Float32Array;
  indices: Uint32Array;
}

/** A shape the core generates, as positions and indices only (its own normals left out). */
export function shapeMesh(runner: LabRunner, shape: string, tessellation = 0): MeshData {
  runner.core.loadShape(shape, tessellation);
  setPose(runner.core, 0, IDENTITY);
  const { positions, indices } = runner.run(false, 'object');
  return { positions, indices };
}

/**
 * Loads a mesh without normals, so the reference averages them from its faces,
 * weighted by area (average_normals in the scene), as the lab asks the student
 * to; one object per pose.
 */
export function loadWithoutNormals(runner: LabRunner, mesh: MeshData, poses: Pose[]): void {
  runner.core.loadMesh(mesh);
  for (let i = 1; i < poses.length; i++) runner.core.addObject();
  poses.forEach((p, i) => setPose(runner.core, i, p));
}

/** Runs `check` with the scene's material set to `material`, and sets the defaults (options.ts) back after, for the checks that follow. */
export function withMaterial<T>(runner: LabRunner, material: Material, check: () => T): T {
  runner.set({ material });
  try {
    return check();
  } finally {
    runner.set({ material: {} });
  }
}

/** Two RGBA8 pictures: a pixel differs when a channel is more than `levels` apart; pass when at most `allowed` do. */
export function shadedPictureFinding(compared: string, width: number, height: number, yours: Uint8ClampedArray, reference: Uint8ClampedArray, levels: number, allowed: number): Finding {
  const within = yours.slice();
  let worst = 0, total = 0;
  for (let i = 0; i < within.length; i += 4) {
    for (let k = 0; k < 3; k++) {
      const d = Math.abs(yours[i + k] - reference[i + k]);
      worst = Math.max(worst, d);
      total += d;
    }
    const near = [0, 1, 2].every((k) => Math.abs(yours[i + k] - reference[i + k]) <= levels);
    if (near) within.set(reference.subarray(i, i + 3), i);
  }
  const { heat, differing } = heatMap(within, reference);
  const picture: Picture = { width, height, yours, reference, diff: heat, differing };
  const pixels = width * height;
  const mean = total / (3 * pixels);
  const numbers = { differing, allowed, pixels, worst, mean, levels };
  const spread = `the largest difference is ${worst} of 255 levels, the mean ${show(mean)}`;
  const detail =
    differing === 0
      ? `all ${pixels} pixels within ${levels} level${levels === 1 ? '' : 's'} of the reference's; ${spread}`
      : `${differing} of ${pixels} pixels differ by more than ${levels} level${levels === 1 ? '' : 's'} (allowed ${allowed}): red in the difference picture; ${spread}`;
  return { pass: differing <= allowed, compared, detail, numbers, picture };
}
