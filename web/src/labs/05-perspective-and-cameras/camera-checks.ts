// What lab 5's checks are made of: the student's screen stage run on the lab's
// scene through seeded cameras, its screen streams held against the reference's;
// the student's perspective() held against the frame's own projection matrix; and
// the student's orbit() run on seeded drags against the orbit the page's mouse
// drives (ui/orbit-controls.ts), written out here as the specification.
import { compareNumbers, numbersFinding, show, type Check, type Finding } from '../lab-check';
import type { Hide, LabRunner } from '../lab-runner';
import { LAB_BACKGROUND, buildScene, poseScene, type LabScene, type Vec3 } from '../../engine/lab-scene';
import type { CameraOptions, Options } from '../../engine/options';

/** A camera and the framebuffer it draws into (whose shape is the aspect ratio). */
export interface Shot {
  width: number;
  height: number;
  camera: CameraOptions;
}

const BASE: Options = {
  shading: 'flat',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  debug: 'none',
  background: LAB_BACKGROUND,
};

const shotText = (s: Shot) =>
  `${s.width} x ${s.height} pixels, fovY ${show(s.camera.fovY ?? 45)}\u00b0, the eye at ${vec(s.camera.eye)}`;
const vec = (v: number[]) => `(${v.map((x) => show(Math.round(x * 1e4) / 1e4)).join(', ')})`;

// ---- the screen streams -----------------------------------------------------

interface Streams {
  xy: Int32Array;
  z: Float32Array;
  invW: Float32Array;
}

/**
 * The screen stage's output for a frame, the student's or the reference's, for
 * every vertex of the list. The student's stage is given nothing to draw (after the
 * lab's own hiding, the visible list is emptied): the frame's contract holds each
 * drawn vertex to a depth in 0..1 and would stop the frame at the first one out,
 * and a check of positions must not fail on depth. The stage still projects every
 * vertex, and each check compares what it looks at.
 */
function screenStreams(runner: LabRunner, student: boolean, hide: Hide): Streams {
  let out: Streams | null = null;
  runner.setHide((f) => {
    hide(f);
    f.setVisibleCount(0);
  });
  try {
    runner.run(student, 'screen', {
      after: 'screen',
      edit: (f) => (out = { xy: f.screenXY.slice(), z: f.screenZ.slice(), invW: f.screenInvW.slice() }),
    });
  } finally {
    runner.setHide(hide);
  }
  return out!;
}

// Pixels in 24.8 fixed point: float32 and double round the same position to
// neighbouring 1/256 pixels at most. Depth (0 to 1) and 1/w (below 1 here): a
// float32's last bits, far below this.
const XY_TOLERANCE = 1;
const DEPTH_TOLERANCE = 2e-5;

/**
 * The lab's scene at time t through each shot, with the student's screen stage and
 * the reference's; compares the pixel positions or the depths of every vertex.
 */
export function screenCheck(c: {
  id: string;
  title: string;
  scene: LabScene;
  t: number;
  shots: Shot[];
  varies: string;
  stream: 'xy' | 'depth';
  hide: Hide;
}): Check {
  return {
    id: c.id,
    title: c.title,
    run(runner) {
      buildScene(runner.core, c.scene);
      poseScene(runner.core, c.scene, c.t);
      const what = c.stream === 'xy' ? 'the pixel position (24.8 fixed point)' : 'the window depth and 1/w';
      const compared = `${what} of every vertex of the lab's scene after your screen stage against the reference's, for ${c.varies}`;
      let finding: Finding | null = null;
      for (const shot of c.shots) {
        runner.set({ ...BASE, width: shot.width, height: shot.height, camera: shot.camera });
        const yours = screenStreams(runner, true, c.hide),
          reference = screenStreams(runner, false, c.hide);
        finding =
          c.stream === 'xy'
            ? compareXY(compared, shot, yours, reference)
            : compareDepth(runner, compared, shot, yours, reference);
        if (!finding.pass) return finding;
      }
      return finding!;
    },
  };
}

function compareXY(compared: string, shot: Shot, yours: Streams, reference: Streams): Finding {
  const m = compareNumbers(yours.xy, reference.xy, XY_TOLERANCE);
  const name = (i: number) => `vertex ${i >> 1} ${i & 1 ? 'y' : 'x'} in pixels \u00d7 256 (${shotText(shot)})`;
  const f = numbersFinding(compared, m, XY_TOLERANCE, name, [yours.xy.length, reference.xy.length]);
  if (f.pass || m.index < 0) return f;
  const v = m.index >> 1;
  const px = (s: Int32Array) => `(${show(s[2 * v] / 256)}, ${show(s[2 * v + 1] / 256)})`;
  return { ...f, detail: `${f.detail}: yours lands at pixel ${px(yours.xy)}, the reference's at ${px(reference.xy)}` };
}

/** Depth, then 1/w; a failure says what the row of the matrix they come from holds, in yours and in the reference's. */
function compareDepth(runner: LabRunner, compared: string, shot: Shot, yours: Streams, reference: Streams): Finding {
  let f: Finding | null = null;
  for (const [stream, name, row] of [
    ['z', 'window depth', 2],
    ['invW', '1/w', 3],
  ] as const) {
    const m = compareNumbers(yours[stream], reference[stream], DEPTH_TOLERANCE);
    f = numbersFinding(compared, m, DEPTH_TOLERANCE, (i) => `the ${name} of vertex ${i} (${shotText(shot)})`, [
      yours[stream].length,
      reference[stream].length,
    ]);
    if (!f.pass) return { ...f, detail: `${f.detail}; ${rowFinding(runner, shot, row, name)}` };
  }
  return f!;
}

/** Where a wrong depth or 1/w comes from: row `row` of the student's perspective() (z or w of clip space), or, where that row is right, the divide and viewport. */
function rowFinding(runner: LabRunner, shot: Shot, row: 2 | 3, name: string): string {
  const { P, args, call } = referenceProjection(runner, shot);
  const pick = (m: ArrayLike<number>) => [0, 1, 2, 3].map((c) => m[4 * c + row]);
  const reference = pick(P);
  let yours: number[];
  try {
    yours = pick(matrix(studentFunction(runner, 'perspective', 'perspective(fovY, aspect, near, far)')(...args)));
  } catch (error) {
    return error instanceof Error ? error.message : String(error);
  }
  const text = (r: number[]) => `[${r.map(show).join(' ')}]`;
  const what = row === 2 ? 'z, which the divide makes the depth' : 'w, whose inverse is 1/w';
  if (compareNumbers(yours, reference, MATRIX_TOLERANCE, MATRIX_TOLERANCE).beyond > 0) {
    return `row ${row} of your ${call} makes ${what}: yours is ${text(yours)}, the reference's ${text(reference)}`;
  }
  return `row ${row} of your ${call} is the reference's ${text(reference)}, so the ${name} goes wrong after it, in toPixels`;
}

// ---- the projection matrix --------------------------------------------------

/** The module's projection matrix for a shot, the frame's after the view stage, and the call to perspective() that should make it (from the frame's own camera). */
function referenceProjection(
  runner: LabRunner,
  shot: Shot,
): { P: Float32Array; args: [number, number, number, number]; call: string } {
  runner.set({ ...BASE, width: shot.width, height: shot.height, camera: shot.camera });
  let P = new Float32Array(16);
  let args: [number, number, number, number] = [0, 0, 0, 0];
  runner.run(false, 'view', {
    after: 'view',
    edit: (f) => {
      P = f.projMatrix.slice();
      args = [f.camera.fovY, f.width / f.height, f.camera.near, f.camera.far];
    },
  });
  return { P, args, call: `perspective(${args.map(show).join(', ')})` };
}

// Each element within 1e-5 x (1 + |the reference's|): relative for the large ones
// (s / a reaches 8), absolute near 0. The reference is float32, 6e-8 relative.
const MATRIX_TOLERANCE = 1e-5;

/** perspective(fovY, aspect, near, far) against the frame's projection matrix, for each shot. */
export function matrixCheck(c: { id: string; title: string; scene: LabScene; shots: Shot[] }): Check {
  return {
    id: c.id,
    title: c.title,
    run(runner) {
      const perspective = studentFunction(runner, 'perspective', 'perspective(fovY, aspect, near, far)');
      buildScene(runner.core, c.scene);
      const compared = `your perspective(fovY, aspect, near, far) against the projection matrix the reference builds, for ${c.shots.length} cameras and framebuffers`;
      let finding: Finding | null = null;
      for (const shot of c.shots) {
        const { P: reference, args, call } = referenceProjection(runner, shot);
        const yours = matrix(perspective(...args));
        const m = compareNumbers(yours, reference, MATRIX_TOLERANCE, MATRIX_TOLERANCE);
        const allowed = MATRIX_TOLERANCE * (1 + Math.abs(m.reference));
        finding = numbersFinding(compared, m, allowed, (i) => `row ${i % 4}, column ${i >> 2} of ${call}`, [
          yours.length,
          reference.length,
        ]);
        finding = {
          ...finding,
          detail: `${finding.detail}; each element may be off by 1e-5 \u00d7 (1 + |the reference's|)`,
        };
        if (!finding.pass) return finding;
      }
      return finding!;
    },
  };
}

function matrix(value: unknown): Float64Array {
  if (!Array.isArray(value) && !ArrayBuffer.isView(value))
    throw new Error(`your perspective() returned ${typeof value}, not 16 numbers`);
  return Float64Array.from(value as ArrayLike<number>);
}

function studentFunction(runner: LabRunner, name: string, signature: string): (...args: unknown[]) => unknown {
  const f = runner.exports('screen')[name];
  if (typeof f !== 'function')
    throw new Error(`your screen tab exports no function ${name}: write export function ${signature} { ... }`);
  return f as (...args: unknown[]) => unknown;
}

// ---- the orbit --------------------------------------------------------------

/** A drag: moves of the mouse in pixels, x right and y down, from a camera. */
export interface Drag {
  from: { eye: Vec3; target: Vec3 };
  moves: [number, number][];
}

const DEG = Math.PI / 180;
/** Degrees the camera turns per pixel the mouse moves, and the elevation it stops at. */
const DEGREES_PER_PIXEL = 0.5,
  MAX_ELEVATION = 89;
// The eye within 1e-6 of the distance from the target: the orbit's error, in
// double, is a few ulps of that distance, and any mistake turns it by degrees.
const ORBIT_TOLERANCE = 1e-6;

/** Where one move takes the eye: round the target, the azimuth back by dx, the elevation up by dy, the distance kept. */
function orbited(eye: Vec3, target: Vec3, dx: number, dy: number): Vec3 {
  const d = [0, 1, 2].map((k) => eye[k] - target[k]);
  const distance = Math.hypot(d[0], d[1], d[2]);
  const azimuth = Math.atan2(d[0], d[2]) - dx * DEGREES_PER_PIXEL * DEG;
  const elevation = Math.max(
    -MAX_ELEVATION * DEG,
    Math.min(MAX_ELEVATION * DEG, Math.asin(d[1] / distance) + dy * DEGREES_PER_PIXEL * DEG),
  );
  const ce = Math.cos(elevation);
  return [
    target[0] + distance * ce * Math.sin(azimuth),
    target[1] + distance * Math.sin(elevation),
    target[2] + distance * ce * Math.cos(azimuth),
  ];
}

/**
 * Each drag move by move through the student's orbit(camera, dx, dy), each move
 * from the camera the last one returned; the eye after every move against where
 * the page's orbit puts it, the target and up left as they were.
 */
export function orbitCheck(c: { id: string; title: string; drags: () => Drag[]; varies: string }): Check {
  return {
    id: c.id,
    title: c.title,
    run(runner): Finding {
      const orbit = studentFunction(runner, 'orbit', 'orbit(camera, dx, dy)');
      const drags = c.drags();
      const compared = `the camera your orbit(camera, dx, dy) returns after each move of ${drags.length} drags against the page's orbit, for ${c.varies}`;
      let worst = 0,
        moves = 0;
      for (const drag of drags) {
        let camera = { eye: [...drag.from.eye], target: [...drag.from.target], up: [0, 1, 0] };
        let expected = drag.from.eye;
        const distance = Math.hypot(...[0, 1, 2].map((k) => drag.from.eye[k] - drag.from.target[k]));
        const tolerance = ORBIT_TOLERANCE * distance;
        for (const [dx, dy] of drag.moves) {
          const before = camera;
          expected = orbited(expected, drag.from.target, dx, dy);
          camera = cameraOf(orbit({ eye: [...before.eye], target: [...before.target], up: [...before.up] }, dx, dy));
          moves++;
          const off = Math.max(...[0, 1, 2].map((k) => Math.abs(camera.eye[k] - expected[k])));
          const moved = Math.max(
            ...[0, 1, 2].map(
              (k) => Math.abs(camera.target[k] - drag.from.target[k]) + Math.abs(camera.up[k] - [0, 1, 0][k]),
            ),
          );
          const step = `the move (${dx}, ${dy}) from the eye at ${vec(before.eye)} round ${vec(drag.from.target)}`;
          if (!(moved <= tolerance))
            return {
              pass: false,
              compared,
              detail: `after ${step}, your camera's target is ${vec(camera.target)} and its up ${vec(camera.up)}: an orbit keeps both`,
              numbers: { moves, worst: moved },
            };
          if (!(off <= tolerance))
            return {
              pass: false,
              compared,
              detail: `after ${step}, your eye is at ${vec(camera.eye)}, the page's orbit puts it at ${vec(expected)} (off by ${show(off)}, allowed 1e-6 \u00d7 the distance ${show(distance)} from the target, ${show(tolerance)})`,
              numbers: { moves, worst: off, tolerance },
            };
          worst = Math.max(worst, off);
        }
      }
      return {
        pass: true,
        compared,
        detail: `after all ${moves} moves your eye is where the page's orbit puts it: the largest difference is ${show(worst)} (allowed 1e-6 \u00d7 the eye's distance from the target)`,
        numbers: { moves, worst },
      };
    },
  };
}

/** The camera a student's orbit() returned, as plain arrays; throws saying what it should be. */
export function cameraOf(value: unknown): { eye: number[]; target: number[]; up: number[] } {
  const c = value as Record<string, unknown> | null;
  const three = (v: unknown) =>
    (Array.isArray(v) || ArrayBuffer.isView(v)) &&
    (v as ArrayLike<number>).length === 3 &&
    Array.from(v as ArrayLike<number>).every(Number.isFinite);
  if (!c || !three(c.eye) || !three(c.target) || !three(c.up))
    throw new Error('your orbit() should return a camera { eye, target, up }, each [x, y, z] of finite numbers');
  return {
    eye: Array.from(c.eye as ArrayLike<number>),
    target: Array.from(c.target as ArrayLike<number>),
    up: Array.from(c.up as ArrayLike<number>),
  };
}
