// What lab 2's checks are made of. The student's shapes are functions beside the
// object stage, cube() and cylinder(segments), cone(segments), sphere(segments),
// each returning a mesh; the checks call them in the check thread and hold each
// mesh against the one the compiled module makes for the same parameters.
//
// The student's vertices may come in any order, so nothing here is compared
// vertex for vertex: counts, sets of points, edges after welding, and pictures.
import { closePicturesFinding, pictureDetail, show, type Check, type Finding, pictureOf } from '../lab-check';
import type { LabRunner } from '../lab-runner';
import { LAB_BACKGROUND, IDENTITY, setPose, type Vec3 } from '../../engine/lab-scene';
import type { Options } from '../../engine/options';

export type ShapeName = 'cube' | 'cylinder' | 'cone' | 'sphere';

export interface Mesh {
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
}

/** A shape and its parameter: cube() has none. */
export interface Case {
  shape: ShapeName;
  segments?: number;
}

/** What one mesh showed: a failure's detail names the worst place found. */
export interface Verdict {
  pass: boolean;
  detail: string;
  numbers: Record<string, number>;
}

// float32 rounding of coordinates up to 1, computed in double or in float and in
// either order of operations: far below this, and far above it for any real mistake.
const TOLERANCE = 1e-4;

export const caseText = (c: Case) => `${c.shape}(${c.segments ?? ''})`;

// ---- the meshes -------------------------------------------------------------

/** Calls the student's function for a case; throws, saying what is wrong, unless it returns a well-formed mesh. */
function studentMesh(runner: LabRunner, c: Case): Mesh {
  const make = runner.exports('object')[c.shape];
  if (typeof make !== 'function')
    throw new Error(
      `your code exports no function ${c.shape}: write export function ${c.shape}(${c.segments === undefined ? '' : 'segments'}) { ... }`,
    );
  let value: unknown;
  try {
    value = make(c.segments);
  } catch (error) {
    throw new Error(`your ${caseText(c)} threw: ${error instanceof Error ? error.message : String(error)}`);
  }
  return asMesh(value, caseText(c));
}

/** The module's own shape for a case, in object space: the list after an object stage that moves nothing. */
export function referenceMesh(runner: LabRunner, c: Case): Mesh {
  runner.set({ shading: 'gouraud' }); // the shading that carries normals
  runner.core.loadShape(c.shape, c.segments ?? 0);
  setPose(runner.core, 0, IDENTITY);
  const { positions, normals, indices } = runner.run(false, 'object');
  return { positions, normals, indices };
}

/** The student's mesh, or what is wrong with it: a check says so as its finding. */
function tryMesh(runner: LabRunner, c: Case): Mesh | string {
  try {
    return studentMesh(runner, c);
  } catch (error) {
    return error instanceof Error ? error.message : String(error);
  }
}

/** A student's mesh as the pipeline keeps it; throws, saying what is wrong with it. */
export function asMesh(value: unknown, name: string): Mesh {
  if (typeof value !== 'object' || value === null)
    throw new Error(
      `your ${name} returned ${value === null ? 'null' : typeof value}, not { positions, normals, indices }`,
    );
  const v = value as Record<string, unknown>;
  const positions = floats(v.positions, `${name}.positions`);
  const normals = floats(v.normals, `${name}.normals`);
  const count = positions.length / 3;
  if (count === 0) throw new Error(`your ${name} has no vertices yet`);
  if (!Number.isInteger(count))
    throw new Error(`your ${name}.positions holds ${positions.length} numbers: 3 per vertex`);
  if (normals.length !== positions.length)
    throw new Error(
      `your ${name}.normals holds ${normals.length} numbers where its ${count} vertices need ${positions.length}`,
    );
  const indices = Float64Array.from(list(v.indices, `${name}.indices`));
  if (indices.length === 0 || indices.length % 3)
    throw new Error(`your ${name}.indices holds ${indices.length} numbers: 3 per triangle, at least one triangle`);
  const bad = indices.findIndex((i) => !Number.isInteger(i) || i < 0 || i >= count);
  if (bad >= 0) throw new Error(`your ${name}.indices[${bad}] is ${indices[bad]}: not a vertex of the ${count}`);
  return { positions, normals, indices: Uint32Array.from(indices) };
}

function list(value: unknown, name: string): ArrayLike<number> {
  if (!Array.isArray(value) && !ArrayBuffer.isView(value))
    throw new Error(
      `your ${name} is ${value === undefined ? 'missing' : typeof value}: it should be an array of numbers`,
    );
  return value as unknown as ArrayLike<number>;
}

function floats(value: unknown, name: string): Float32Array {
  const a = Float32Array.from(list(value, name));
  const bad = a.findIndex((x) => !Number.isFinite(x));
  if (bad >= 0) throw new Error(`your ${name}[${bad}] is ${a[bad]}, not a number`);
  return a;
}

// ---- points -----------------------------------------------------------------

const at = (a: Float32Array, v: number): Vec3 => [a[3 * v], a[3 * v + 1], a[3 * v + 2]];
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
/** The largest difference of a coordinate: what TOLERANCE bounds. */
const apart = (a: Vec3, b: Vec3) => Math.max(Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]), Math.abs(a[2] - b[2]));
// Coordinates to 4 decimals: cos(pi / 2) is 6e-17, and shows as 0.
const pointText = (p: Vec3) => `(${p.map((x) => show(Math.round(x * 1e4) / 1e4)).join(', ')})`;

/** The vertices of a mesh in cells TOLERANCE wide: those near a point are in its cell or the 26 around it. */
class PointGrid {
  private readonly cells = new Map<string, number[]>();
  constructor(readonly positions: Float32Array) {
    for (let v = 0; v < positions.length / 3; v++) {
      const key = this.cell(at(positions, v)).join();
      this.cells.set(key, [...(this.cells.get(key) ?? []), v]);
    }
  }

  /** The vertices within TOLERANCE of p, in order. */
  near(p: Vec3): number[] {
    const [x, y, z] = this.cell(p);
    const found: number[] = [];
    for (let dx = -1; dx <= 1; dx++)
      for (let dy = -1; dy <= 1; dy++)
        for (let dz = -1; dz <= 1; dz++)
          for (const v of this.cells.get([x + dx, y + dy, z + dz].join()) ?? [])
            if (apart(at(this.positions, v), p) <= TOLERANCE) found.push(v);
    return found.sort((a, b) => a - b);
  }

  /** The nearest vertex to p and how far it is, or none within TOLERANCE. */
  nearest(p: Vec3): { v: number; distance: number } | null {
    let best: { v: number; distance: number } | null = null;
    for (const v of this.near(p)) {
      const distance = apart(at(this.positions, v), p);
      if (!best || distance < best.distance) best = { v, distance };
    }
    return best;
  }

  private cell(p: Vec3): Vec3 {
    return [Math.floor(p[0] / TOLERANCE), Math.floor(p[1] / TOLERANCE), Math.floor(p[2] / TOLERANCE)];
  }
}

/** Each vertex's stand-in: the first vertex at the same point, so that a seam's two copies count as one. */
function weld(positions: Float32Array): Uint32Array {
  const grid = new PointGrid(positions);
  return Uint32Array.from({ length: positions.length / 3 }, (_, v) => grid.near(at(positions, v))[0]);
}

// ---- the verdicts -----------------------------------------------------------

export function counts(yours: Mesh, reference: Mesh): Verdict {
  const v = [yours.positions.length / 3, reference.positions.length / 3];
  const t = [yours.indices.length / 3, reference.indices.length / 3];
  const pass = v[0] === v[1] && t[0] === t[1];
  const numbers = { vertices: v[0], triangles: t[0], referenceVertices: v[1], referenceTriangles: t[1] };
  return {
    pass,
    detail: `yours has ${v[0]} vertices and ${t[0]} triangles, the reference ${v[1]} and ${t[1]}`,
    numbers,
  };
}

/** Every vertex of each mesh at a vertex of the other. */
export function samePoints(yours: Mesh, reference: Mesh): Verdict {
  const stray = (from: Mesh, to: Mesh) => {
    const grid = new PointGrid(to.positions);
    for (let v = 0; v < from.positions.length / 3; v++) if (!grid.nearest(at(from.positions, v))) return v;
    return -1;
  };
  const mine = stray(yours, reference);
  if (mine >= 0)
    return {
      pass: false,
      detail: `your vertex ${mine} at ${pointText(at(yours.positions, mine))} is where the reference has none (allowed ${show(TOLERANCE)} off)`,
      numbers: { vertex: mine },
    };
  const missed = stray(reference, yours);
  if (missed >= 0)
    return {
      pass: false,
      detail: `the reference has a vertex at ${pointText(at(reference.positions, missed))} and yours has none there`,
      numbers: { vertex: missed },
    };
  return { pass: true, detail: '', numbers: { vertices: yours.positions.length / 3 } };
}

/**
 * Closed and consistently wound: after welding, every directed edge a->b is used by
 * exactly one triangle and its reverse b->a by exactly one other. An edge used twice
 * one way sits between two triangles wound against each other; an edge without its
 * reverse borders a hole.
 */
export function closed(yours: Mesh): Verdict {
  const id = weld(yours.positions);
  const edges = new Map<string, number>();
  const tris = yours.indices.length / 3;
  for (let t = 0; t < tris; t++) {
    const corner = [0, 1, 2].map((k) => id[yours.indices[3 * t + k]]);
    if (corner[0] === corner[1] || corner[1] === corner[2] || corner[2] === corner[0]) {
      return {
        pass: false,
        detail: `triangle ${t} has two corners at ${pointText(at(yours.positions, corner[0] === corner[1] ? corner[0] : corner[2]))}: it has no area`,
        numbers: { triangle: t },
      };
    }
    for (let k = 0; k < 3; k++) {
      const key = `${corner[k]}>${corner[(k + 1) % 3]}`;
      edges.set(key, (edges.get(key) ?? 0) + 1);
    }
  }
  const edgeText = (key: string) =>
    key
      .split('>')
      .map((v) => pointText(at(yours.positions, Number(v))))
      .join(' to ');
  for (const [key, count] of edges) {
    if (count > 1)
      return {
        pass: false,
        detail: `${count} triangles run along the edge from ${edgeText(key)} the same way: a triangle there is wound the wrong way`,
        numbers: { edges: edges.size, count },
      };
    const [a, b] = key.split('>');
    if (!edges.has(`${b}>${a}`))
      return {
        pass: false,
        detail: `the edge from ${edgeText(key)} has no triangle on its other side: the surface is open there`,
        numbers: { edges: edges.size, count: 0 },
      };
  }
  return { pass: true, detail: '', numbers: { edges: edges.size } };
}

/**
 * Every triangle counter-clockwise seen from outside. All four shapes are convex
 * and centred on the origin, so the outside of a triangle is away from the origin:
 * its (b - a) x (c - a) must point the way its corner a does.
 */
export function outward(yours: Mesh): Verdict {
  const tris = yours.indices.length / 3;
  let inward = 0,
    first = -1;
  for (let t = 0; t < tris; t++) {
    const [a, b, c] = [0, 1, 2].map((k) => at(yours.positions, yours.indices[3 * t + k]));
    const flat = noArea(a, b, c);
    if (flat)
      return {
        pass: false,
        detail: `triangle ${t} ${flat}: it has no area, so it faces neither way`,
        numbers: { triangle: t },
      };
    if (dot(cross(sub(b, a), sub(c, a)), a) <= 0) {
      inward++;
      if (first < 0) first = t;
    }
  }
  if (inward === 0) return { pass: true, detail: '', numbers: { triangles: tris, inward } };
  const corners = [0, 1, 2].map((k) => pointText(at(yours.positions, yours.indices[3 * first + k]))).join(' ');
  return {
    pass: false,
    detail: `${inward} of ${tris} triangles face the inside, the first triangle ${first}: ${corners} runs clockwise seen from outside`,
    numbers: { triangles: tris, inward },
  };
}

/** Why a triangle has no area (two corners at one point, or all three on a line), or null when it has some. */
function noArea(a: Vec3, b: Vec3, c: Vec3): string | null {
  const same = [
    [a, b],
    [b, c],
    [c, a],
  ].find(([p, q]) => apart(p, q) <= TOLERANCE);
  if (same) return `has two corners at ${pointText(same[0])}`;
  const n = cross(sub(b, a), sub(c, a));
  // Twice the area over the longest edge squared is the height over that edge in
  // edge lengths: below TOLERANCE the corners lie on one line.
  const longest = Math.max(...[sub(b, a), sub(c, b), sub(a, c)].map((e) => dot(e, e)));
  return Math.sqrt(dot(n, n)) <= TOLERANCE * longest
    ? `has its corners ${[a, b, c].map(pointText).join(' ')} on one line`
    : null;
}

/** Unit normals, and each the reference's at that point: a point on an edge has one normal for each face it belongs to, any of them will do. */
export function normals(yours: Mesh, reference: Mesh): Verdict {
  const grid = new PointGrid(reference.positions);
  let worst = 0;
  for (let v = 0; v < yours.positions.length / 3; v++) {
    const n = at(yours.normals, v),
      p = at(yours.positions, v);
    const length = Math.sqrt(dot(n, n));
    if (!(Math.abs(length - 1) <= TOLERANCE))
      return {
        pass: false,
        detail: `the normal ${pointText(n)} of vertex ${v} at ${pointText(p)} is ${show(length)} long, not 1`,
        numbers: { vertex: v, length },
      };
    const there = unique(grid.near(p).map((w) => at(reference.normals, w)));
    if (there.length === 0)
      return {
        pass: false,
        detail: `vertex ${v} at ${pointText(p)} is where the reference has none, so it has no normal to compare with`,
        numbers: { vertex: v },
      };
    const off = Math.min(...there.map((m) => apart(n, m)));
    if (off > TOLERANCE) {
      const inward = dot(n, p) < 0 ? ': it points into the shape' : ''; // every shape is convex about the origin
      return {
        pass: false,
        detail: `the normal of vertex ${v} at ${pointText(p)} is ${pointText(n)}; the reference's there ${there.length > 1 ? 'are' : 'is'} ${there.map(pointText).join(' or ')}${inward}`,
        numbers: { vertex: v, worst: off, tolerance: TOLERANCE },
      };
    }
    worst = Math.max(worst, off);
  }
  return { pass: true, detail: '', numbers: { normals: yours.normals.length / 3, worst } };
}

/** Vectors without repeats: a seam's two copies of a vertex have one normal. */
function unique(vectors: Vec3[]): Vec3[] {
  return vectors.filter((a, i) => vectors.findIndex((b) => apart(a, b) <= TOLERANCE) === i);
}

// ---- checks made of verdicts ------------------------------------------------

/**
 * A check over several cases: the first case that fails is the finding, with how
 * many fail. Passing, the numbers are summed over the cases (`worst` is the largest).
 */
export function meshCheck(c: {
  id: string;
  title: string;
  compared: string;
  cases: Case[];
  passed: string;
  verdict: (yours: Mesh, reference: Mesh) => Verdict;
}): Check {
  return {
    id: c.id,
    title: c.title,
    run(runner): Finding {
      const names = c.cases.map(caseText).join(', ');
      const compared = `${c.compared}, for ${names}`;
      const total: Record<string, number> = {};
      const failures: Finding[] = [];
      for (const shape of c.cases) {
        const yours = tryMesh(runner, shape);
        if (typeof yours === 'string') {
          failures.push({ pass: false, compared, detail: yours, numbers: {} });
          continue;
        }
        const v = c.verdict(yours, referenceMesh(runner, shape));
        if (!v.pass)
          failures.push({ pass: false, compared, detail: `${caseText(shape)}: ${v.detail}`, numbers: v.numbers });
        for (const [k, x] of Object.entries(v.numbers))
          total[k] = k === 'worst' ? Math.max(total[k] ?? 0, x) : (total[k] ?? 0) + x;
      }
      if (failures.length > 0) {
        const [first] = failures;
        return {
          ...first,
          detail: `${first.detail} (${failures.length} of ${c.cases.length} shapes fail this check)`,
          numbers: { ...first.numbers, failing: failures.length },
        };
      }
      const figures = Object.entries(total)
        .map(([k, x]) => `${k} ${show(x)}`)
        .join(', ');
      return { pass: true, compared, detail: `${c.passed} (${figures})`, numbers: total };
    },
  };
}

const GRID = 2; // the four shapes, two by two

/**
 * The four shapes drawn by the reference pipeline, the student's meshes and the
 * module's, each `size` pixels square, two by two, from the same camera. The mesh
 * stays where it was made (loading centres a mesh: the pose undoes that), so a
 * shape built off-centre shows it. Or what is wrong, when a mesh cannot be drawn.
 */
function drawShapes(
  runner: LabRunner,
  cases: Case[],
  size: number,
  options: Options,
): { yours: Uint8ClampedArray; reference: Uint8ClampedArray } | string {
  const meshes = cases.map((shape) => tryMesh(runner, shape));
  const broken = meshes.find((m) => typeof m === 'string');
  if (typeof broken === 'string') return broken;
  runner.set({
    width: size,
    height: size,
    raster: 'halfspace',
    zbuffer: true,
    cull: true,
    debug: 'none',
    background: LAB_BACKGROUND,
    ...options,
  });
  const draw = (load: () => void) => {
    load();
    setPose(runner.core, 0, IDENTITY);
    return runner.run(false, 'raster').pixels;
  };
  const yours = (meshes as Mesh[]).map((m) => draw(() => runner.core.loadMesh(m)));
  const reference = cases.map((shape) => draw(() => runner.core.loadShape(shape.shape, shape.segments ?? 0)));
  return { yours: grid(yours, size), reference: grid(reference, size) };
}

/** What a picture of the four shapes compares: where they cover it, or their colours. */
export type Looks = 'silhouette' | 'shading';

/**
 * The four shapes, flat-shaded and compared by where they cover the picture
 * (`silhouette`), or Gouraud-shaded with their own normals, culling on, and
 * compared by colour within one 8-bit level (`shading`): a face wound the wrong
 * way is culled where it should be drawn, and a wrong normal is lit wrongly.
 */
export function shapesPictureCheck(c: {
  id: string;
  title: string;
  cases: [Case, Case, Case, Case];
  size: number;
  view: Options;
  allowed: number;
  looks: Looks;
}): Check {
  return {
    id: c.id,
    title: c.title,
    run(runner): Finding {
      const names = c.cases.map(caseText).join(', ');
      const compared =
        c.looks === 'silhouette'
          ? `the silhouettes of your ${names} against the reference's, each drawn flat-shaded from the same camera`
          : `the colours of your ${names} against the reference's, each drawn Gouraud-shaded with its normals, back faces culled, from the same camera (within one 8-bit level)`;
      const drawn = drawShapes(runner, c.cases, c.size, {
        ...c.view,
        shading: c.looks === 'silhouette' ? 'flat' : 'gouraud',
      });
      if (typeof drawn === 'string') return { pass: false, compared, detail: drawn, numbers: {} };
      const width = GRID * c.size,
        height = GRID * c.size;
      if (c.looks === 'shading')
        return closePicturesFinding(compared, width, height, drawn.yours, drawn.reference, 1, c.allowed);
      const [a, b] = [silhouette(drawn.yours), silhouette(drawn.reference)];
      const picture = pictureOf(width, height, a, b);
      const differing = picture.differing;
      const detail = pictureDetail(
        differing,
        width * height,
        c.allowed,
        ' in coverage, covered by one shape and not the other',
      );
      return {
        pass: differing <= c.allowed,
        compared,
        detail,
        numbers: { differing, allowed: c.allowed, pixels: width * height },
        picture,
      };
    },
  };
}

/** Pictures `size` square, two to a row. */
function grid(pictures: Uint8ClampedArray[], size: number): Uint8ClampedArray {
  const row = 4 * size,
    out = new Uint8ClampedArray(GRID * GRID * row * size);
  pictures.forEach((p, i) => {
    const left = (i % GRID) * row,
      top = Math.floor(i / GRID) * size;
    for (let y = 0; y < size; y++) out.set(p.subarray(y * row, (y + 1) * row), (top + y) * GRID * row + left);
  });
  return out;
}

/** Light where a shape covers the picture, dark where the background shows. */
function silhouette(rgba: Uint8ClampedArray): Uint8ClampedArray {
  const out = new Uint8ClampedArray(rgba.length);
  for (let i = 0; i < rgba.length; i += 4) {
    const covered =
      rgba[i] !== LAB_BACKGROUND[0] || rgba[i + 1] !== LAB_BACKGROUND[1] || rgba[i + 2] !== LAB_BACKGROUND[2];
    out.fill(covered ? 230 : 40, i, i + 3);
    out[i + 3] = 255;
  }
  return out;
}
