// Lab 4, View space (the paper's A4): the view stage. The camera's look-at
// transform, back-face culling, the painter's algorithm and flat shading, on a
// row of turning cubes drawn without a z-buffer, so the draw order is all that
// decides which face is in front.
import { between, compareNumbers, numbersFinding, seeded, show, type Check, type Finding, type LabChecks } from '../../engine/lab-check';
import { pictureCheck } from '../scene-checks';
import type { LabRunner, Snapshot } from '../../engine/lab-runner';
import { buildScene, poseScene, type LabScene, type Vec3 } from '../../engine/lab-scene';
import type { CameraOptions, SetOptions } from '../../engine/protocol';

export const scene: LabScene = {
  shape: 'cube',
  objects: [-3, -1, 1, 3].map((x, i) => ({
    scale: [0.62, 0.62, 0.62] as Vec3,
    translate: [x, 0, i % 2 ? -0.6 : 0.6] as Vec3,
    spin: [20 + 10 * i, 35 - 8 * i, 0] as Vec3,
  })),
};

export const view: SetOptions = {
  shading: 'flat',
  raster: 'halfspace',
  zbuffer: false,
  cull: true,
  camera: { eye: [1.5, 2.8, 6.8], target: [0, 0, 0] },
};

const FLAT: SetOptions = { shading: 'flat', raster: 'halfspace', debug: 'none', width: 240, height: 150, background: [20, 23, 29] };
const CAMERAS = 5;
// Float rounding of positions (view space, a few units) and of colours.
const POSITION_TOLERANCE = 1e-4;
const COLOUR_TOLERANCE = 1 / 255;

/** Seeded cameras around the scene: eyes at 5 to 9 units, aimed near the origin, up tilted a little. */
function cameras(seed: number, projection: CameraOptions['projection'] = 'perspective'): CameraOptions[] {
  const random = seeded(seed);
  return Array.from({ length: CAMERAS }, () => {
    const azimuth = between(random, -3.1, 3.1), elevation = between(random, -1.2, 1.2), distance = between(random, 5, 9);
    const eye = [distance * Math.cos(elevation) * Math.sin(azimuth), distance * Math.sin(elevation), distance * Math.cos(elevation) * Math.cos(azimuth)];
    const target = [between(random, -0.5, 0.5), between(random, -0.5, 0.5), between(random, -0.5, 0.5)];
    const up = [between(random, -0.3, 0.3), 1, between(random, -0.3, 0.3)];
    return { eye, target, up, projection };
  });
}

const cameraText = (c: CameraOptions) => `the camera at (${c.eye.map(show).join(', ')}) looking at (${c.target.map(show).join(', ')})`;

/** For each camera, the scene at time t seen through it, with the student's stage and the reference; stops at the first camera `compare` fails. */
function throughCameras(id: string, title: string, seed: number, options: SetOptions, compare: (yours: Snapshot, reference: Snapshot, camera: string) => Finding, projection?: CameraOptions['projection']): Check {
  return {
    id,
    title,
    run(runner: LabRunner) {
      runner.set({ ...FLAT, ...options });
      buildScene(runner.core, scene);
      poseScene(runner.core, scene, 1.3);
      let finding: Finding | null = null;
      for (const camera of cameras(seed, projection)) {
        runner.set({ camera });
        finding = compare(runner.run(true, 'view'), runner.run(false, 'view'), cameraText(camera));
        if (!finding.pass) return finding;
      }
      return finding!;
    },
  };
}

function lookAt(yours: Snapshot, reference: Snapshot, camera: string): Finding {
  const m = compareNumbers(yours.positions, reference.positions, POSITION_TOLERANCE);
  return numbersFinding(`the view-space position of every vertex after your view stage against the reference's, from ${CAMERAS} seeded cameras`, m, POSITION_TOLERANCE,
    (i) => `vertex ${Math.floor(i / 3)} ${'xyz'[i % 3]} for ${camera}`, [yours.positions.length, reference.positions.length]);
}

/** The triangles one list has and the other does not. */
function difference(a: Uint32Array, b: Uint32Array): number[] {
  const inB = new Set(b);
  return [...a].filter((t) => !inB.has(t));
}

const some = (ts: number[]) => `${ts.slice(0, 6).join(', ')}${ts.length > 6 ? ', …' : ''}`;

function sameSet(what: string) {
  return (yours: Snapshot, reference: Snapshot, camera: string): Finding => {
    const extra = difference(yours.visible, reference.visible), missing = difference(reference.visible, yours.visible);
    const numbers = { yours: yours.visible.length, reference: reference.visible.length, extra: extra.length, missing: missing.length };
    const compared = `the triangles your view stage kept (${what}) against those the reference kept, from ${CAMERAS} seeded cameras`;
    if (!extra.length && !missing.length && yours.visible.length === reference.visible.length) {
      return { pass: true, compared, detail: `the same ${reference.visible.length} of ${reference.indices.length / 3} triangles, every time`, numbers };
    }
    const parts = [];
    if (extra.length) parts.push(`you kept ${extra.length} the reference culled (triangles ${some(extra)})`);
    if (missing.length) parts.push(`you culled ${missing.length} the reference kept (triangles ${some(missing)})`);
    if (!parts.length) parts.push(`you kept ${yours.visible.length} entries for ${reference.visible.length} triangles: some twice`);
    return { pass: false, compared, detail: `for ${camera}, ${parts.join('; ')}`, numbers };
  };
}

/** Back to front: each triangle's key (the sum of its corners' view z) no greater than the next one's. */
function backToFront(yours: Snapshot, reference: Snapshot, camera: string): Finding {
  const set = sameSet('with the z-buffer off')(yours, reference, camera);
  if (!set.pass) return set;
  const p = reference.positions, idx = reference.indices;
  const key = (t: number) => p[3 * idx[3 * t] + 2] + p[3 * idx[3 * t + 1] + 2] + p[3 * idx[3 * t + 2] + 2];
  const compared = `the order your view stage left the kept triangles in, with the z-buffer off: farthest first, by the sum of their corners' view z (from the reference's view-space positions), from ${CAMERAS} seeded cameras`;
  const v = yours.visible;
  for (let i = 1; i < v.length; i++) {
    if (key(v[i - 1]) > key(v[i]) + 1e-5) {
      return {
        pass: false, compared, numbers: { position: i, triangles: v.length },
        detail: `for ${camera}, triangle ${v[i - 1]} (z sum ${show(key(v[i - 1]))}) is drawn before triangle ${v[i]} (z sum ${show(key(v[i]))}), which is farther: yours paints the nearer one first, and the farther one over it`,
      };
    }
  }
  return { pass: true, compared, detail: `all ${v.length} triangles back to front, every time`, numbers: { triangles: v.length } };
}

function faceColours(yours: Snapshot, reference: Snapshot, camera: string): Finding {
  // Only the kept triangles have a colour; compare those, r g b each.
  const pick = (s: Snapshot) => Float32Array.from([...reference.visible].flatMap((t) => [0, 1, 2].map((k) => s.faceColors[3 * t + k])));
  const m = compareNumbers(pick(yours), pick(reference), COLOUR_TOLERANCE);
  return numbersFinding(`the flat colour of every kept triangle after your view stage against the reference's (r, g, b from 0 to 1), from ${CAMERAS} seeded cameras`, m, COLOUR_TOLERANCE,
    (i) => `triangle ${reference.visible[Math.floor(i / 3)]} ${'rgb'[i % 3]} for ${camera}`, [yours.faceColors.length, reference.faceColors.length]);
}


export const lab: LabChecks = {
  number: 4,
  stages: ['view'],
  // The reference's look-at matrix is the answer: the checks give the stage NaN in its place.
  hide: (frame) => frame.viewMatrix.fill(NaN),
  checks: [
    throughCameras('look-at', 'The camera transform', 401, { zbuffer: true, cull: true }, lookAt),
    throughCameras('culling', 'Back faces culled', 402, { zbuffer: true, cull: true }, sameSet('culling on')),
    throughCameras('culling-orthographic', 'Back faces culled, orthographic', 403, { zbuffer: true, cull: true }, sameSet('culling on, orthographic'), 'orthographic'),
    throughCameras('no-culling', 'Every face kept when culling is off', 404, { zbuffer: true, cull: false }, sameSet('culling off')),
    throughCameras('painter', "The painter's order", 405, { zbuffer: false, cull: true }, backToFront),
    throughCameras('flat-colours', 'Flat shading', 406, { zbuffer: true, cull: true }, faceColours),
    pictureCheck({ id: 'picture', title: 'The picture', scene, t: 2.2, options: { ...FLAT, ...view }, allowed: 12,
      compared: "the lab's picture with the z-buffer off, drawn to the end after your view stage, against the reference's" }),
  ],
};
