// A lab's scene: one shape shown by several objects, each with its own object and
// world transform and a way of moving. The same description drives the live picture
// (the render thread poses it before every frame, at the wall clock's time) and the
// checks (posed at fixed times, so a check sees the same frames on every run).
//
// Motions are written as data, not code, so that a scene can cross to the render
// thread and back in a message. A pose at time t (seconds) is:
//   scale     = scale * (1 + pulse.amount sin(2π t / pulse.period))
//   rotate    = rotate + spin t                      (degrees about x, y, z)
//   translate = translate + glide.offset sin(2π t / glide.period)
//   world rotate = world.rotate + orbit t, world translate = world.translate
import type { EaselCore, MeshInput } from './core';

export type Vec3 = [number, number, number];

/** The colour every lab's picture is drawn on, the page's and the checks' alike. */
export const LAB_BACKGROUND: Vec3 = [20, 23, 29];

export interface ObjectMotion {
  scale?: Vec3;
  rotate?: Vec3;
  translate?: Vec3;
  world?: { rotate?: Vec3; translate?: Vec3 };
  /** Grows and shrinks: the scale swells by `amount` (0.5: 50%) and back every `period` seconds. */
  pulse?: { amount: number; period: number };
  /** Spins about its own axes, degrees per second about x, y, z. */
  spin?: Vec3;
  /** Glides to translate + offset and back through translate - offset every `period` seconds. */
  glide?: { offset: Vec3; period: number };
  /** Orbits the scene's origin: world rotation, degrees per second about x, y, z. */
  orbit?: Vec3;
}

export interface LabScene {
  /** A shape the core generates (models.ts): every object shows it. */
  shape: string;
  /** A mesh every object shows instead of the shape (lab 2: the student's own shapes). */
  mesh?: MeshInput;
  objects: ObjectMotion[];
}

export interface Pose {
  scale: Vec3;
  rotate: Vec3;
  translate: Vec3;
  worldRotate: Vec3;
  worldTranslate: Vec3;
}

const ONE: Vec3 = [1, 1, 1];
const ZERO: Vec3 = [0, 0, 0];

/** Where an object is when nothing moved it. */
export const IDENTITY: Pose = { scale: ONE, rotate: ZERO, translate: ZERO, worldRotate: ZERO, worldTranslate: ZERO };

/** A pose with only some parts set. */
export function pose(parts: Partial<Pose>): Pose {
  return { ...IDENTITY, ...parts };
}

/** Where an object is at time t seconds. */
export function poseAt(m: ObjectMotion, t: number): Pose {
  const v = new Float64Array(15);
  writePose(v, m, t);
  const at = (i: number): Vec3 => [v[i], v[i + 1], v[i + 2]];
  return { scale: at(0), rotate: at(3), translate: at(6), worldRotate: at(9), worldTranslate: at(12) };
}

/** The pose at time t as 15 numbers (scale, rotate, translate, world rotate, world
 * translate) written into `out`: no allocation, for posing the live scene every frame. */
export function writePose(out: Float32Array | Float64Array, m: ObjectMotion, t: number): void {
  const grow = m.pulse ? 1 + m.pulse.amount * Math.sin((2 * Math.PI * t) / m.pulse.period) : 1;
  const glide = m.glide ? Math.sin((2 * Math.PI * t) / m.glide.period) : 0;
  const scale = m.scale ?? ONE,
    rotate = m.rotate ?? ZERO,
    translate = m.translate ?? ZERO;
  const spin = m.spin ?? ZERO,
    offset = m.glide?.offset ?? ZERO,
    orbit = m.orbit ?? ZERO;
  const worldRotate = m.world?.rotate ?? ZERO,
    worldTranslate = m.world?.translate ?? ZERO;
  for (let k = 0; k < 3; k++) {
    out[k] = scale[k] * grow;
    out[3 + k] = rotate[k] + spin[k] * t;
    out[6 + k] = translate[k] + offset[k] * glide;
    out[9 + k] = worldRotate[k] + orbit[k] * t;
    out[12 + k] = worldTranslate[k];
  }
}

/** Loads the scene's mesh or shape and makes one object per motion (the load leaves one); the scene's counts. */
export function buildScene(core: EaselCore, scene: LabScene): { vertices: number; triangles: number } {
  const shape = scene.mesh ? core.loadMesh(scene.mesh) : core.loadShape(scene.shape);
  for (let i = 1; i < scene.objects.length; i++) core.addObject();
  const n = scene.objects.length;
  return { vertices: shape.vertices * n, triangles: shape.triangles * n };
}

const POSE = new Float32Array(15);

/** Sets every object's transforms to its pose at time t seconds (between frames), allocating nothing. */
export function poseScene(core: EaselCore, scene: LabScene, t: number): void {
  for (let i = 0; i < scene.objects.length; i++) {
    writePose(POSE, scene.objects[i], t);
    core.setPose(i, POSE);
  }
}

/** Puts an object where a pose says, in the same 15 numbers as writePose. */
export function setPose(core: EaselCore, object: number, p: Pose): void {
  core.setPose(object, [...p.scale, ...p.rotate, ...p.translate, ...p.worldRotate, ...p.worldTranslate]);
}

/** The live scene of a render thread: posed before each frame at the wall clock's time. */
export class SceneClock {
  private readonly start = performance.now();
  constructor(readonly scene: LabScene) {}

  pose(core: EaselCore): void {
    poseScene(core, this.scene, (performance.now() - this.start) / 1000);
  }
}
