// The options of set(): their names, their shapes, and the one check of both.
//
// Options enter at two boundaries: window.easel.set() on the page's main thread,
// which returns nothing and so must throw at once, and EaselCore.set() in the
// render thread, where the panel's changes arrive. Both call checkOptions(), so a
// bad option reads the same wherever it came from (house rule 4).
//
// TypeScript checks names and shapes: known keys, one of the listed names, true or
// false, finite numbers (as 32-bit floats) where numbers go, [x, y, z] where a
// vector goes. The C API checks every value again (sizes, ranges, lights, a camera
// that can see) with its own messages. Two kinds of value are checked here as well:
// the background, which is packed into one RGBA8 number before the C API sees it,
// and the camera's numbers and aim (the eye off the target, up across the view),
// because the page's orbit controls take the camera over at once and carry on
// from it. The canvas's size range is window.easel's to check (checkSize).
import { firstFew } from './words';

export const SHADINGS = ['wireframe', 'flat', 'gouraud', 'phong', 'textured', 'bump'] as const;
export type Shading = (typeof SHADINGS)[number];

/** Raster variants in C++, by their number in the C API. */
export const CORE_RASTERS = ['dda', 'halfspace'] as const;
/** Every raster variant: canvas2d and webgl2 live in the page (canvas2d-raster.ts, webgl2-raster.ts). */
export const RASTERS = [...CORE_RASTERS, 'canvas2d', 'webgl2'] as const;

export const DEBUG_VIEWS = ['none', 'overdraw', 'depth', 'normals', 'triangles'] as const;
export type DebugView = (typeof DEBUG_VIEWS)[number];

export const PROJECTIONS = ['perspective', 'orthographic'] as const;
/** Window depth: standard is 0 at the near plane and 1 at the far one (nearer is
 * less); reversed is 1 near and 0 far (nearer is greater), which keeps a float's
 * precision where perspective crowds the far depths. */
export const DEPTH_MODES = ['standard', 'reversed'] as const;
export type DepthMode = (typeof DEPTH_MODES)[number];
export const TEXTURE_FILTERS = ['nearest', 'bilinear'] as const;
export const TEXTURE_WRAPS = ['repeat', 'clamp'] as const;
export const LIGHT_KINDS = ['directional', 'point'] as const;

export const OPTION_KEYS = [
  'width',
  'height',
  'shading',
  'raster',
  'zbuffer',
  'depth',
  'cull',
  'camera',
  'debug',
  'texture',
  'background',
  'material',
  'lights',
  'threads',
] as const;
export const CAMERA_KEYS = ['eye', 'target', 'up', 'fovY', 'near', 'far', 'projection', 'orthoHeight'] as const;
export const TEXTURE_KEYS = ['filter', 'wrap'] as const;
export const MATERIAL_KEYS = ['albedo', 'ambient', 'diffuse', 'specular', 'shininess'] as const;
const LIGHT_KEYS = {
  directional: ['kind', 'direction', 'color'],
  point: ['kind', 'position', 'color'],
} as const;

export interface CameraOptions {
  eye: number[];
  target: number[];
  up?: number[];
  fovY?: number;
  near?: number;
  far?: number;
  projection?: (typeof PROJECTIONS)[number];
  /** Orthographic only: the height seen. Without it, what fovY sees at the target. */
  orthoHeight?: number;
}

export interface Material {
  /** r g b from 0 to 1. */
  albedo?: number[];
  ambient?: number;
  diffuse?: number;
  specular?: number;
  shininess?: number;
}

export type Light =
  | { kind: 'directional'; direction: number[]; color?: number[] }
  | { kind: 'point'; position: number[]; color?: number[] };

export interface Options {
  width?: number;
  height?: number;
  shading?: Shading;
  raster?: string;
  zbuffer?: boolean;
  /** The z-buffer's form for frames whose screen and raster stages are the
   * reference's; a student's screen or raster stage always gets the standard one. */
  depth?: DepthMode;
  cull?: boolean;
  camera?: CameraOptions;
  debug?: DebugView;
  texture?: { filter?: (typeof TEXTURE_FILTERS)[number]; wrap?: (typeof TEXTURE_WRAPS)[number] };
  /** The clear colour, r g b from 0 to 255. */
  background?: number[];
  material?: Material;
  /** World-space lights (at most 4); they replace the current ones. */
  lights?: Light[];
  /** The threads the reference stages draw on (the raster stage in bands of rows,
   * the vertex and triangle loops of object, world and view in runs), from 1 to what
   * the page can have: its cores where it is cross-origin isolated, else 1. A frame
   * on several is the frame on one, to the bit. */
  threads?: number;
}

/** The position of `value` in `names`; throws naming both when it is not there. */
export function oneOf(what: string, value: unknown, names: readonly string[]): number {
  const i = typeof value === 'string' ? names.indexOf(value) : -1;
  if (i < 0) throw new Error(`${what}: ${show(value)} is not one of ${names.join(', ')}`);
  return i;
}

/** The most pixels a side of the canvas may have (easel_set_size in the C API). */
export const MAX_SIDE = 4096;

/** Throws when width or height is outside 1 to MAX_SIDE, naming it. The render
 * thread leaves this to the C API, whose message names the size as a whole. */
export function checkSize(o: Options): void {
  for (const key of ['width', 'height'] as const) {
    const v = o[key];
    if (v !== undefined && !(Number.isInteger(v) && v >= 1 && v <= MAX_SIDE))
      fail(key, v, `a whole number of pixels from 1 to ${MAX_SIDE}`);
  }
}

/** Throws on the first option with an unknown name or the wrong shape, naming it,
 * its value and what it may be. Options left undefined are not there. */
export function checkOptions(o: Options): void {
  record('options', o, OPTION_KEYS, 'the options are');
  for (const key of ['width', 'height'] as const) {
    if (o[key] !== undefined && !Number.isInteger(o[key])) fail(key, o[key], 'a whole number');
  }
  if (o.shading !== undefined) oneOf('shading', o.shading, SHADINGS);
  if (o.raster !== undefined) oneOf('raster', o.raster, RASTERS);
  if (o.debug !== undefined) oneOf('debug', o.debug, DEBUG_VIEWS);
  if (o.depth !== undefined) oneOf('depth', o.depth, DEPTH_MODES);
  for (const key of ['zbuffer', 'cull'] as const) {
    if (o[key] !== undefined && typeof o[key] !== 'boolean') fail(key, o[key], 'true or false');
  }
  // The most there can be is the core's to say (easel_set_threads).
  if (o.threads !== undefined && !(Number.isInteger(o.threads) && o.threads >= 1))
    fail('threads', o.threads, 'a whole number from 1');
  if (o.camera !== undefined) {
    const c = o.camera;
    record('camera', c, CAMERA_KEYS, 'the camera options are');
    vec3('camera.eye', c.eye);
    vec3('camera.target', c.target);
    if (c.up !== undefined) vec3('camera.up', c.up);
    for (const key of ['fovY', 'near', 'far', 'orthoHeight'] as const) number(`camera.${key}`, c[key]);
    if (c.fovY !== undefined && !(c.fovY > 0 && c.fovY < 180))
      fail('camera.fovY', c.fovY, 'an angle between 0 and 180 degrees');
    if (c.near !== undefined && !(c.near > 0)) fail('camera.near', c.near, 'a positive number');
    if (c.far !== undefined && !(c.far > 0)) fail('camera.far', c.far, 'a positive number');
    if (c.near !== undefined && c.far !== undefined && !(c.near < c.far)) {
      throw new Error(`camera: near ${c.near} and far ${c.far} are not 0 < near < far`);
    }
    if (c.orthoHeight !== undefined && !(c.orthoHeight >= 0))
      fail('camera.orthoHeight', c.orthoHeight, '0 (fit to fovY) or a positive number');
    if (c.projection !== undefined) oneOf('camera.projection', c.projection, PROJECTIONS);
    cameraCanSee(c);
  }
  if (o.texture !== undefined) {
    record('texture', o.texture, TEXTURE_KEYS, 'the texture options are');
    if (o.texture.filter !== undefined) oneOf('texture.filter', o.texture.filter, TEXTURE_FILTERS);
    if (o.texture.wrap !== undefined) oneOf('texture.wrap', o.texture.wrap, TEXTURE_WRAPS);
  }
  const bg = o.background;
  if (
    bg !== undefined &&
    !(Array.isArray(bg) && bg.length === 3 && bg.every((c) => Number.isInteger(c) && c >= 0 && c <= 255))
  ) {
    fail('background', bg, '[r, g, b], whole numbers from 0 to 255');
  }
  if (o.material !== undefined) {
    const m = o.material;
    record('material', m, MATERIAL_KEYS, 'the material options are');
    if (m.albedo !== undefined) vec3('material.albedo', m.albedo, '[r, g, b]');
    for (const key of ['ambient', 'diffuse', 'specular', 'shininess'] as const) number(`material.${key}`, m[key]);
  }
  if (o.lights !== undefined) {
    if (!Array.isArray(o.lights)) fail('lights', o.lights, 'an array of lights');
    o.lights.forEach((l, i) => {
      const what = `lights[${i}]`;
      if (!isRecord(l)) fail(what, l, "a light: { kind: 'directional', direction } or { kind: 'point', position }");
      const kind = LIGHT_KINDS[oneOf(`${what}.kind`, l.kind, LIGHT_KINDS)];
      record(what, l, LIGHT_KEYS[kind], `a ${kind} light has`);
      const where = kind === 'directional' ? 'direction' : 'position';
      vec3(`${what}.${where}`, (l as Record<string, unknown>)[where]);
      if (l.color !== undefined) vec3(`${what}.color`, l.color, '[r, g, b]');
    });
  }
}

// ---- shapes -------------------------------------------------------------------

function fail(what: string, value: unknown, expected: string): never {
  throw new Error(`${what}: ${show(value)} is not ${expected}`);
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** An object whose keys are all in `keys` (keys whose value is undefined count as absent). */
function record(what: string, value: unknown, keys: readonly string[], listed: string): void {
  if (!isRecord(value)) fail(what, value, 'an object');
  for (const key in value) {
    if (value[key] !== undefined && !keys.includes(key)) {
      const where = what === 'options' ? '' : `${what}: `;
      throw new Error(`${where}unknown option '${key}' (${show(value[key])}); ${listed}: ${keys.join(', ')}`);
    }
  }
}

function vec3(what: string, value: unknown, form = '[x, y, z]'): void {
  if (!(Array.isArray(value) && value.length === 3 && value.every(Number.isFinite))) {
    fail(what, value, `three finite numbers ${form}`);
  }
  if (!value.every(isFloat)) fail(what, value, `three numbers ${form} ${FLOAT_RANGE}`);
}

function number(what: string, value: unknown): void {
  if (value !== undefined && !Number.isFinite(value)) fail(what, value, 'a finite number');
  if (value !== undefined && !isFloat(value)) fail(what, value, `a number ${FLOAT_RANGE}`);
}

// The pipeline keeps numbers as 32-bit floats: 1e39 is finite here and infinite there.
const FLOAT_RANGE = 'within ±3.4e38 (the range of a 32-bit float)';
const isFloat = (v: unknown) => Number.isFinite(Math.fround(v as number));

/** The eye away from the target, and up not along the line between them: a camera
 * the C API can aim (easel_set_camera makes the same test, in float). */
function cameraCanSee(c: CameraOptions): void {
  const d = [0, 1, 2].map((i) => Math.fround(c.target[i]) - Math.fround(c.eye[i]));
  if (!(Math.hypot(...d) > 0)) {
    throw new Error(
      `camera.target: ${show(c.target)} is the same point as camera.eye; the target must be a point other than the eye`,
    );
  }
  const u = c.up ?? [0, 1, 0];
  const across = [d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0]];
  if (!(Math.hypot(...across) > 1e-6 * Math.hypot(...d) * Math.hypot(...u))) {
    const which = c.up ? '' : ' (the default)';
    throw new Error(
      `camera.up: ${show(u)}${which} is zero or parallel to the view direction from camera.eye to camera.target; up must point across it`,
    );
  }
}

/** A value as a message shows it: strings quoted, NaN and Infinity as themselves. */
function show(value: unknown): string {
  if (typeof value === 'string') return `'${value}'`;
  if (Array.isArray(value)) return `[${firstFew(value.map(show), 8)}]`;
  if (typeof value === 'object' && value !== null) {
    try {
      return JSON.stringify(value);
    } catch {
      return String(value);
    }
  }
  return String(value);
}
