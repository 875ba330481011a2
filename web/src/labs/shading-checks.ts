// What the shading labs' checks share: meshes whose vertex normals the reference
// averages from their faces, and pictures compared within a tolerance of colour.
// A shaded picture is worked out in floats by the reference and in doubles by a
// stage in JavaScript: a colour that lands near the middle of two 8-bit levels
// may round to either, so one level of difference is rounding, not a bug.
import type { Finding } from './lab-check';
import type { LabRunner } from './lab-runner';
import type { Material } from '../engine/options';
import { IDENTITY, setPose, type Pose } from '../engine/lab-scene';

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
  poses.forEach((p, i) => {
    setPose(runner.core, i, p);
  });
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

/** Several pictures as one finding: the first that fails stands for all, its name before its detail; when none fails, every detail. */
export function firstFailing(compared: string, findings: { name: string; finding: Finding }[]): Finding {
  const failed = findings.find((f) => !f.finding.pass);
  const detail = failed
    ? `${failed.name}: ${failed.finding.detail}`
    : findings.map((f) => `${f.name}: ${f.finding.detail}`).join('; ');
  return { ...(failed ?? findings[0]).finding, compared, detail };
}
