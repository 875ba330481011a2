// Lab 4, View space (the paper's A4): the view stage. The camera's look-at
// transform, back-face culling, the painter's algorithm and flat shading, on a
// row of turning cubes drawn without a z-buffer, so the draw order is all that
// decides which face is in front.
import { between, compareNumbers, numbersFinding, show, type Check, type Finding } from '../lab-check';
import { defineLab } from '../define-lab';
import { seeded } from '../seeded.js';
import { pictureCheck } from '../scene-checks';
import type { LabRunner, Snapshot } from '../lab-runner';
import { LAB_BACKGROUND, buildScene, poseScene, type LabScene, type Vec3 } from '../../engine/lab-scene';
import type { CameraOptions, Options } from '../../engine/options';
import { firstFew } from '../../engine/words';

const scene: LabScene = {
  shape: 'cube',
  objects: [-3, -1, 1, 3].map((x, i) => ({
    scale: [0.62, 0.62, 0.62] as Vec3,
    translate: [x, 0, i % 2 ? -0.6 : 0.6] as Vec3,
    spin: [20 + 10 * i, 35 - 8 * i, 0] as Vec3,
  })),
};

const view: Options = {
  shading: 'flat',
  raster: 'halfspace',
  zbuffer: false,
  cull: true,
  camera: { eye: [1.5, 2.8, 6.8], target: [0, 0, 0] },
};

const FLAT: Options = {
  shading: 'flat',
  raster: 'halfspace',
  debug: 'none',
  width: 240,
  height: 150,
  background: LAB_BACKGROUND,
};
const CAMERAS = 5;
// Float rounding of positions (view space, a few units) and of colours.
const POSITION_TOLERANCE = 1e-4;
const COLOUR_TOLERANCE = 1 / 255;

/** Seeded cameras around the scene: eyes at 5 to 9 units, aimed near the origin, up tilted a little. */
function cameras(seed: number, projection: CameraOptions['projection'] = 'perspective'): CameraOptions[] {
  const random = seeded(seed);
  return Array.from({ length: CAMERAS }, () => {
    const azimuth = between(random, -3.1, 3.1),
      elevation = between(random, -1.2, 1.2),
      distance = between(random, 5, 9);
    const eye = [
      distance * Math.cos(elevation) * Math.sin(azimuth),
      distance * Math.sin(elevation),
      distance * Math.cos(elevation) * Math.cos(azimuth),
    ];
    const target = [between(random, -0.5, 0.5), between(random, -0.5, 0.5), between(random, -0.5, 0.5)];
    const up = [between(random, -0.3, 0.3), 1, between(random, -0.3, 0.3)];
    return { eye, target, up, projection };
  });
}

/** A way of looking: the projection, and whether culling and the z-buffer are on. */
interface Look {
  projection: NonNullable<CameraOptions['projection']>;
  cull: boolean;
  zbuffer: boolean;
}

const PERSPECTIVE: Look = { projection: 'perspective', cull: true, zbuffer: true };
const ORTHOGRAPHIC: Look = { ...PERSPECTIVE, projection: 'orthographic' };
const UNCULLED: Look = { ...PERSPECTIVE, cull: false };
const PAINTED: Look = { ...PERSPECTIVE, zbuffer: false };

const lookText = (l: Look) => `${l.projection}, culling ${l.cull ? 'on' : 'off'}, z-buffer ${l.zbuffer ? 'on' : 'off'}`;
const cameraText = (c: CameraOptions, l: Look) =>
  `the camera at (${c.eye.map(show).join(', ')}) looking at (${c.target.map(show).join(', ')}), ${lookText(l)}`;

/**
 * For each look, the scene at time t through seeded cameras (`seed` for the first
 * look, the seed 100 on for the next), with the student's stage and the reference;
 * stops at the first camera `compare` fails. `compare` says what it compared; this
 * adds through which cameras.
 */
function throughCameras(
  id: string,
  title: string,
  seed: number,
  looks: Look[],
  compare: (yours: Snapshot, reference: Snapshot, camera: string) => Finding,
): Check {
  return {
    id,
    title,
    run(runner: LabRunner) {
      runner.set(FLAT);
      buildScene(runner.core, scene);
      poseScene(runner.core, scene, 1.3);
      const through = `, from ${CAMERAS} seeded cameras each ${looks.map(lookText).join('; ')}`;
      let finding: Finding | null = null;
      for (const [i, look] of looks.entries()) {
        for (const camera of cameras(seed + 100 * i, look.projection)) {
          runner.set({ camera, cull: look.cull, zbuffer: look.zbuffer });
          const found = compare(runner.run(true, 'view'), runner.run(false, 'view'), cameraText(camera, look));
          finding = { ...found, compared: found.compared + through };
          if (!finding.pass) return finding;
        }
      }
      return finding!;
    },
  };
}

function lookAt(yours: Snapshot, reference: Snapshot, camera: string): Finding {
  const m = compareNumbers(yours.positions, reference.positions, POSITION_TOLERANCE);
  return numbersFinding(
    `the view-space position of every vertex after your view stage against the reference's`,
    m,
    POSITION_TOLERANCE,
    (i) => `vertex ${Math.floor(i / 3)} ${'xyz'[i % 3]} for ${camera}`,
    [yours.positions.length, reference.positions.length],
  );
}

/** The triangles one list has and the other does not. */
function difference(a: Uint32Array, b: Uint32Array): number[] {
  const inB = new Set(b);
  return [...a].filter((t) => !inB.has(t));
}

const some = (ts: number[]) => firstFew(ts.map(String), 6);

/** The same triangles kept, each once. */
function sameSet(yours: Snapshot, reference: Snapshot, camera: string): Finding {
  const extra = difference(yours.visible, reference.visible),
    missing = difference(reference.visible, yours.visible);
  const numbers = {
    yours: yours.visible.length,
    reference: reference.visible.length,
    extra: extra.length,
    missing: missing.length,
  };
  const compared = 'the triangles your view stage kept against those the reference kept';
  if (!extra.length && !missing.length && yours.visible.length === reference.visible.length) {
    return {
      pass: true,
      compared,
      detail: `the same ${reference.visible.length} of ${reference.indices.length / 3} triangles, every time`,
      numbers,
    };
  }
  const parts = [];
  if (extra.length) parts.push(`you kept ${extra.length} the reference culled (triangles ${some(extra)})`);
  if (missing.length) parts.push(`you culled ${missing.length} the reference kept (triangles ${some(missing)})`);
  if (!parts.length)
    parts.push(`you kept ${yours.visible.length} entries for ${reference.visible.length} triangles: some twice`);
  return { pass: false, compared, detail: `for ${camera}, ${parts.join('; ')}`, numbers };
}

/** Back to front: each triangle's key (the sum of its corners' view z) no greater than the next one's. */
function backToFront(yours: Snapshot, reference: Snapshot, camera: string): Finding {
  const set = sameSet(yours, reference, camera);
  if (!set.pass) return set;
  const p = reference.positions,
    idx = reference.indices;
  const key = (t: number) => p[3 * idx[3 * t] + 2] + p[3 * idx[3 * t + 1] + 2] + p[3 * idx[3 * t + 2] + 2];
  const compared = `the order your view stage left the kept triangles in, with the z-buffer off: farthest first, by the sum of their corners' view z (from the reference's view-space positions)`;
  const v = yours.visible;
  for (let i = 1; i < v.length; i++) {
    if (key(v[i - 1]) > key(v[i]) + 1e-5) {
      return {
        pass: false,
        compared,
        numbers: { position: i, triangles: v.length },
        detail: `for ${camera}, triangle ${v[i - 1]} (z sum ${show(key(v[i - 1]))}) is drawn before triangle ${v[i]} (z sum ${show(key(v[i]))}), which is farther: yours paints the nearer one first, and the farther one over it`,
      };
    }
  }
  return {
    pass: true,
    compared,
    detail: `all ${v.length} triangles back to front, every time`,
    numbers: { triangles: v.length },
  };
}

function faceColours(yours: Snapshot, reference: Snapshot, camera: string): Finding {
  // Only the kept triangles have a colour; compare those, r g b each.
  const pick = (s: Snapshot) =>
    Float32Array.from([...reference.visible].flatMap((t) => [0, 1, 2].map((k) => s.faceColors[3 * t + k])));
  const m = compareNumbers(pick(yours), pick(reference), COLOUR_TOLERANCE);
  return numbersFinding(
    `the flat colour of every kept triangle after your view stage against the reference's (r, g, b from 0 to 1)`,
    m,
    COLOUR_TOLERANCE,
    (i) => `triangle ${reference.visible[Math.floor(i / 3)]} ${'rgb'[i % 3]} for ${camera}`,
    [yours.faceColors.length, reference.faceColors.length],
  );
}

export default defineLab({
  number: 4,
  title: 'View space',
  paper: 'A4',
  summary: 'The view stage: the camera transform, back-face culling, the painter\u2019s algorithm and flat shading.',
  scene,
  view,
  stages: ['view'],
  // The reference's look-at matrix is the answer: the checks give the stage NaN in its place.
  hide: (frame) => frame.viewMatrix.fill(NaN),
  checks: [
    throughCameras('look-at', 'The camera transform', 401, [PERSPECTIVE, ORTHOGRAPHIC], lookAt),
    throughCameras('culling', 'Back faces culled', 402, [PERSPECTIVE], sameSet),
    throughCameras('culling-orthographic', 'Back faces culled, orthographic', 403, [ORTHOGRAPHIC], sameSet),
    throughCameras(
      'no-culling',
      'Every face kept when culling is off',
      404,
      [UNCULLED, { ...ORTHOGRAPHIC, cull: false }],
      sameSet,
    ),
    throughCameras(
      'painter',
      "The painter's order",
      405,
      [PAINTED, { ...PAINTED, cull: false }, { ...PAINTED, projection: 'orthographic' }],
      backToFront,
    ),
    // With culling off faces are seen from behind: their normals must turn to the eye.
    throughCameras(
      'flat-colours',
      'Flat shading',
      406,
      [PERSPECTIVE, UNCULLED, { ...ORTHOGRAPHIC, cull: false }],
      faceColours,
    ),
    pictureCheck({
      id: 'picture',
      title: 'The picture',
      scene,
      t: 2.2,
      options: { ...FLAT, ...view },
      allowed: 12,
      compared:
        "the lab's picture with the z-buffer off, drawn to the end after your view stage, against the reference's",
    }),
  ],
});
