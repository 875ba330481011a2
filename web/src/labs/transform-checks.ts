// Checks shared by the labs whose stage moves vertices by a matrix (the object and
// world stages). The probe is a tetrahedron with corners at the origin and at the
// ends of the three axes, so where a stage puts them *is* the matrix it applied:
// the origin lands on the translation, and corner k minus the origin is column k.
// Each check poses a few probes with seeded transforms, runs the stage and the
// reference on them, and compares every vertex; a failure shows both matrices.
import { STAGES, type StageName } from '../engine/core';
import type { Options } from '../engine/options';
import { between, compareNumbers, numbersFinding, show, type Check, type Finding } from './lab-check';
import { seeded } from './seeded.js';
import type { LabRunner } from './lab-runner';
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
  /** The stream compared: positions (the default), normals or tangents. */
  stream?: VertexStream;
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
      poses.forEach((p, i) => {
        setPose(runner.core, i, p);
      });
      const yours = streamAfter(runner, true, c.stage, stream);
      const reference = streamAfter(runner, false, c.stage, stream);
      const what = stream === 'positions' ? 'corners' : `vertex ${stream}`;
      const compared = `the ${what} of ${poses.length} probe tetrahedra after your ${c.stage} stage against the reference's, for ${c.varies}`;
      const m = compareNumbers(yours, reference, TOLERANCE);
      const finding = numbersFinding(
        compared,
        m,
        TOLERANCE,
        (i) => `${vertexName(i)} (${c.describe(poses[Math.floor(i / 12)])})`,
        [yours.length, reference.length],
      );
      if (finding.pass || m.index < 0 || stream !== 'positions') return finding;
      const object = Math.floor(m.index / 12);
      const handed = cornersHanded(runner, c.stage, poses.length);
      const matrices = untouched(yours, handed, object)
        ? `your stage left probe ${object}'s corners where they were handed to it, so it applied no transform; the reference's is ${matrixText(reference, object)}`
        : `the corners show your transform ${matrixText(yours, object)}, the reference's ${matrixText(reference, object)}`;
      return { ...finding, detail: `${finding.detail}; ${matrices}` };
    },
  };
}

/** The probes' corners as the stage was handed them: their own for the object stage, else the reference's after the stage before. */
function cornersHanded(runner: LabRunner, stage: StageName, probes: number): Float32Array {
  const before = STAGES.indexOf(stage) - 1;
  if (before < 0) return Float32Array.from({ length: 12 * probes }, (_, k) => PROBE.positions[k % 12]);
  return streamAfter(runner, false, STAGES[before], 'positions');
}

/** Whether a probe's corners came out of the stage as they went in. */
function untouched(out: Float32Array, handed: Float32Array, object: number): boolean {
  for (let k = 12 * object; k < 12 * object + 12; k++) if (out[k] !== handed[k]) return false;
  return true;
}

/** A vertex stream a scene check compares: where the vertices are, or the directions they carry. */
export type VertexStream = 'positions' | 'normals' | 'tangents';

/** Vertex stream `stream` as the stage left it: a copy. */
function streamAfter(runner: LabRunner, student: boolean, stage: StageName, stream: VertexStream): Float32Array {
  let out = new Float32Array(0);
  runner.run(student, stage, { after: stage, edit: (f) => (out = f[stream].slice()) });
  return out;
}

/**
 * Poses the lab's own scene at fixed times and compares every vertex of every
 * frame: its position, or (`streams`) the directions it carries, which only the
 * shaded modes have (normals) and bump mapping (tangents).
 */
export function sceneCheck(c: {
  id: string;
  title: string;
  stage: StageName;
  scene: LabScene;
  times: number[];
  options?: Options;
  streams?: VertexStream[];
}): Check {
  const streams = c.streams ?? ['positions'];
  return {
    id: c.id,
    title: c.title,
    run(runner) {
      runner.set({ shading: 'wireframe', ...c.options });
      buildScene(runner.core, c.scene);
      let last: Finding | null = null;
      const what =
        streams.length === 1 && streams[0] === 'positions'
          ? 'every vertex'
          : `the ${streams.join(' and ')} of every vertex`;
      const compared = `${what} of the lab's ${c.scene.objects.length} ${plural(c.scene.shape)} after your ${c.stage} stage, at ${c.times.length} moments of the animation`;
      for (const t of c.times) {
        poseScene(runner.core, c.scene, t);
        for (const stream of streams) {
          const yours = streamAfter(runner, true, c.stage, stream);
          const reference = streamAfter(runner, false, c.stage, stream);
          const m = compareNumbers(yours, reference, TOLERANCE);
          const name = (i: number) =>
            `at t = ${t} s, ${stream === 'positions' ? '' : `the ${stream} of `}${vertexName(i)}`;
          last = numbersFinding(compared, m, TOLERANCE, name, [yours.length, reference.length]);
          if (!last.pass) return last;
        }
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
