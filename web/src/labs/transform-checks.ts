// Checks shared by the labs whose stage moves vertices by a matrix (the object and
// world stages). The probe is a tetrahedron with corners at the origin and at the
// ends of the three axes, so where a stage puts them *is* the matrix it applied:
// the origin lands on the translation, and corner k minus the origin is column k.
// Each check poses a few probes with seeded transforms, runs the stage and the
// reference on them, and compares every vertex; a failure shows both matrices.
import type { Options, StageName } from '../engine/core';
import { between, compareNumbers, numbersFinding, seeded, show, type Check, type Finding } from '../engine/lab-check';
import { buildScene, pose, poseScene, setPose, type LabScene, type Pose, type Vec3 } from '../engine/lab-scene';

const PROBE = {
  positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]),
  indices: new Uint32Array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]),
};
const AXES = ['x', 'y', 'z'];
// float32 arithmetic in two orders: a few ulps of numbers up to about 10.
const TOLERANCE = 1e-4;

const PROBES = 4;

/** Seeded poses for a probe check: each of the probes gets `make(random)`. */
export function poses(seed: number, make: (random: () => number) => Partial<Pose>): () => Pose[] {
  return () => {
    const random = seeded(seed);
    return Array.from({ length: PROBES }, () => pose(make(random)));
  };
}

export const angle = (random: () => number) => between(random, -180, 180);
export const vec3 = (f: () => number): Vec3 => [f(), f(), f()];

export interface ProbeCheck {
  id: string;
  title: string;
  stage: StageName;
  /** What the poses vary, for the report: "uneven scales". */
  varies: string;
  /** Seeded poses, one probe each. */
  poses: () => Pose[];
  /** What the pose shows of itself in a message: "scale (1.5, -0.3, 2)". */
  describe: (p: Pose) => string;
  /** The stream compared: positions (the default) or normals. */
  stream?: 'positions' | 'normals';
  /** Options for the frames (wireframe, the default, carries no normals). */
  options?: Options;
}

/** Places one probe per pose and compares the stage's output vertex for vertex. */
export function probeCheck(c: ProbeCheck): Check {
  return {
    id: c.id,
    title: c.title,
    run(runner) {
      const poses = c.poses();
      const stream = c.stream ?? 'positions';
      runner.set({ shading: 'wireframe', ...c.options });
      runner.core.loadMesh({ positions: PROBE.positions, indices: PROBE.indices });
      for (let i = 1; i < poses.length; i++) runner.core.addObject();
      poses.forEach((p, i) => setPose(runner.core, i, p));
      const yours = runner.run(true, c.stage)[stream];
      const reference = runner.run(false, c.stage)[stream];
      const what = stream === 'positions' ? 'corners' : 'vertex normals';
      const compared = `the ${what} of ${poses.length} probe tetrahedra after your ${c.stage} stage against the reference's, for ${c.varies}`;
      const m = compareNumbers(yours, reference, TOLERANCE);
      const finding = numbersFinding(compared, m, TOLERANCE, (i) => `${vertexName(i)} (${c.describe(poses[Math.floor(i / 12)])})`, [yours.length, reference.length]);
      if (finding.pass || m.index < 0 || stream !== 'positions') return finding;
      const object = Math.floor(m.index / 12);
      const matrices = `the corners show your transform ${matrixText(yours, object)}, the reference's ${matrixText(reference, object)}`;
      return { ...finding, detail: `${finding.detail}; ${matrices}` };
    },
  };
}

/** Poses the lab's own scene at fixed times and compares every vertex of every frame. */
export function sceneCheck(c: { id: string; title: string; stage: StageName; scene: LabScene; times: number[]; options?: Options }): Check {
  return {
    id: c.id,
    title: c.title,
    run(runner) {
      runner.set({ shading: 'wireframe', ...c.options });
      buildScene(runner.core, c.scene);
      let last: Finding | null = null;
      for (const t of c.times) {
        poseScene(runner.core, c.scene, t);
        const yours = runner.run(true, c.stage).positions;
        const reference = runner.run(false, c.stage).positions;
        const compared = `every vertex of the lab's ${c.scene.objects.length} ${plural(c.scene.shape)} after your ${c.stage} stage, at ${c.times.length} moments of the animation`;
        const m = compareNumbers(yours, reference, TOLERANCE);
        last = numbersFinding(compared, m, TOLERANCE, (i) => `at t = ${t} s, ${vertexName(i)}`, [yours.length, reference.length]);
        if (!last.pass) return last;
      }
      return last!;
    },
  };
}

const plural = (shape: string) => (shape === 'tetrahedron' ? 'tetrahedra' : `${shape}s`);

function vertexName(i: number): string {
  return `vertex ${Math.floor(i / 3)} ${AXES[i % 3]}`;
}

/** The affine matrix a probe's corners show, as rows [a b c | t]. */
function matrixText(positions: Float32Array, object: number): string {
  const p = (corner: number, k: number) => positions[12 * object + 3 * corner + k];
  const rows = AXES.map((_, r) => `[${[1, 2, 3].map((c) => show(p(c, r) - p(0, r))).join(' ')} | ${show(p(0, r))}]`);
  return rows.join(' ');
}

export function vec(v: Vec3): string {
  return `(${v.map(show).join(', ')})`;
}
