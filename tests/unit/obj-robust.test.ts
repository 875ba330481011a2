// OBJ files as they come from the wild, through the real WebAssembly module:
// concave polygons cut by ear clipping (every triangle inside the polygon, their
// area the polygon's, the polygon's winding), degenerate polygons, and faces that
// name texture coordinates or normals the file does not define, which load without
// that stream and with a warning naming the line.
import fs from 'node:fs';
import path from 'node:path';
import { beforeAll, describe, expect, test } from 'vitest';

import { type EaselModule, loadModelBytes, loadModule, type MeshView, root } from './module';

let m: EaselModule;
beforeAll(async () => {
  m = await loadModule();
});

const utf8 = (s: string) => new TextEncoder().encode(s);
const warnings = () => m.UTF8ToString(m._easel_last_warnings());

function load(text: string): MeshView {
  const mesh = loadModelBytes(m, utf8(text));
  if ('error' in mesh) throw new Error(mesh.error);
  return mesh;
}

type P2 = [number, number];
type V3 = [number, number, number];

/** Twice the signed area of a polygon (the shoelace formula). */
const shoelace = (p: P2[]) =>
  p.reduce((sum, [x, y], i) => {
    const [nx, ny] = p[(i + 1) % p.length];
    return sum + x * ny - nx * y;
  }, 0);

/** Even-odd point in polygon. */
function insidePolygon([x, y]: P2, p: P2[]): boolean {
  let inside = false;
  for (let i = 0, j = p.length - 1; i < p.length; j = i++) {
    const [xi, yi] = p[i];
    const [xj, yj] = p[j];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** A plane in space: a 2D point (u, v) sits at origin + u e1 + v e2 (e1, e2 orthonormal). */
interface Plane {
  origin: V3;
  e1: V3;
  e2: V3;
}
const flat: Plane = { origin: [0, 0, 0], e1: [1, 0, 0], e2: [0, 1, 0] };
const s = Math.SQRT1_2;
const tilted: Plane = { origin: [1, -2, 3], e1: [s, 0, s], e2: [-0.5, s, 0.5] };
const yz: Plane = { origin: [4, 0, 0], e1: [0, 0, 1], e2: [0, 1, 0] }; // seen from +x, clockwise

const embed = (p: P2, q: Plane): V3 => [0, 1, 2].map((k) => q.origin[k] + p[0] * q.e1[k] + p[1] * q.e2[k]) as V3;
const flatten = (p: V3, q: Plane): P2 => {
  const d = [0, 1, 2].map((k) => p[k] - q.origin[k]);
  return [d[0] * q.e1[0] + d[1] * q.e1[1] + d[2] * q.e1[2], d[0] * q.e2[0] + d[1] * q.e2[1] + d[2] * q.e2[2]];
};

const objOf = (points: V3[], face = points.map((_, i) => i + 1).join(' ')) =>
  `${points.map((p) => `v ${p.join(' ')}`).join('\n')}\nf ${face}\n`;

/** The mesh's triangles in the polygon's plane. */
function trianglesIn(mesh: MeshView, plane: Plane): P2[][] {
  const at = (i: number): V3 => [mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]];
  const out: P2[][] = [];
  for (let t = 0; t < mesh.triangles; t++) out.push([0, 1, 2].map((k) => flatten(at(mesh.indices[3 * t + k]), plane)));
  return out;
}

/** Loads `polygon` (given counter-clockwise) in `plane` and checks its triangles:
 * n - 2 of them, none turning against the polygon, each inside it (its centroid),
 * and together the polygon's area. */
function expectTriangulated(polygon: P2[], plane: Plane, face?: string) {
  const area = shoelace(polygon) / 2;
  expect(area).toBeGreaterThan(0);
  const corners = face ? face.split(' ').length : polygon.length;
  const mesh = load(
    objOf(
      polygon.map((p) => embed(p, plane)),
      face,
    ),
  );
  expect(mesh.triangles).toBe(corners - 2);
  let sum = 0;
  for (const tri of trianglesIn(mesh, plane)) {
    const a = shoelace(tri) / 2;
    expect(a).toBeGreaterThanOrEqual(-1e-6); // the polygon's winding
    sum += a;
    if (a < 1e-6) continue; // a sliver of repeated or collinear corners has no inside
    const centroid: P2 = [(tri[0][0] + tri[1][0] + tri[2][0]) / 3, (tri[0][1] + tri[1][1] + tri[2][1]) / 3];
    expect(insidePolygon(centroid, polygon), `triangle ${JSON.stringify(tri)}`).toBe(true);
  }
  expect(sum).toBeCloseTo(area, 5);
  return mesh;
}

// Concave: an L whose first corner sees the notch (a fan from it would cover the
// notch), an arrow, a five-pointed star.
const ell: P2[] = [
  [2, 1],
  [1, 1],
  [1, 2],
  [0, 2],
  [0, 0],
  [2, 0],
];
const arrow: P2[] = [
  [3, 0],
  [5, 2],
  [3, 4],
  [3, 3],
  [0, 3],
  [0, 1],
  [3, 1],
];
const star: P2[] = Array.from({ length: 10 }, (_, i) => {
  const r = i % 2 ? 0.8 : 2;
  const a = (Math.PI * i) / 5 + 0.3;
  return [r * Math.cos(a), r * Math.sin(a)];
});

describe('polygons are cut by ear clipping', () => {
  test('a concave L hexagon: inside, with its area and winding, in any plane', () => {
    expect(shoelace(ell) / 2).toBe(3);
    for (const plane of [flat, tilted, yz]) expectTriangulated(ell, plane);
  });

  test('an arrow and a five-pointed star', () => {
    for (const plane of [flat, tilted, yz]) {
      expectTriangulated(arrow, plane);
      expectTriangulated(star, plane);
    }
  });

  test('a convex polygon gives the fan from its first corner, as before', () => {
    const hexagon: P2[] = Array.from({ length: 6 }, (_, i) => [Math.cos(i), Math.sin(i)]);
    const mesh = expectTriangulated(hexagon, tilted);
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5]);
  });

  test('clockwise in the file stays clockwise', () => {
    const mesh = load(objOf(ell.map((p) => embed(p, flat)).reverse()));
    for (const tri of trianglesIn(mesh, flat)) expect(shoelace(tri)).toBeLessThanOrEqual(0);
    const total = trianglesIn(mesh, flat).reduce((sum, tri) => sum + shoelace(tri) / 2, 0);
    expect(total).toBeCloseTo(-3, 6);
  });

  test('a repeated point, collinear corners: every corner kept, the area whole', () => {
    expectTriangulated(ell, flat, '1 2 2 3 4 5 6'); // the reflex corner twice
    expectTriangulated(ell, tilted, '1 2 3 4 5 5 6'); // a convex one twice
    const square: P2[] = [
      [0, 0],
      [1, 0],
      [2, 0],
      [2, 2],
      [1, 2],
      [0, 2],
    ]; // two corners in the middle of edges
    expectTriangulated(square, flat);
  });

  test('a polygon with no area loads as n - 2 slivers, never refused or dropped', () => {
    const mesh = load('v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nv 4 0 0\nf 1 2 3 4 5\nf 1 1 1 1\n');
    expect(mesh.triangles).toBe(3 + 2);
    expect(Array.from(mesh.indices.slice(0, 9))).toEqual([0, 1, 2, 0, 2, 3, 0, 3, 4]);
  });

  test("tinyobjloader's issue-319 file (Meshlab): concave 7-, 8- and 5-gons, one with a repeated point", () => {
    const file = path.join(root, 'tests/fixtures/obj/tinyobjloader-issue-319-002.obj');
    const text = fs.readFileSync(file, 'utf8');
    const v = [...text.matchAll(/^v (\S+) (\S+) (\S+)/gm)].map((r) => [Number(r[1]), Number(r[2])] as P2);
    const faces = [...text.matchAll(/^f (.+)$/gm)].map((r) => r[1].trim().split(/\s+/).map(Number));
    const mesh = load(text);
    expect(mesh.triangles).toBe(faces.reduce((n, f) => n + f.length - 2, 0));
    let t = 0;
    for (const face of faces) {
      // Each face lies in a plane z = constant; areas are taken from its first corner.
      const o = v[face[0] - 1];
      const polygon = face.map((i): P2 => [v[i - 1][0] - o[0], v[i - 1][1] - o[1]]);
      const area = shoelace(polygon) / 2;
      let sum = 0;
      for (let k = 0; k < face.length - 2; k++, t++) {
        const tri = [0, 1, 2].map((c): P2 => {
          const i = mesh.indices[3 * t + c];
          return [mesh.positions[3 * i] - Math.fround(o[0]), mesh.positions[3 * i + 1] - Math.fround(o[1])];
        });
        const a = shoelace(tri) / 2;
        expect(Math.sign(a) * Math.sign(area)).toBeGreaterThanOrEqual(0);
        sum += a;
      }
      expect(Math.abs(sum - area)).toBeLessThan(Math.abs(area) * 1e-3);
    }
  });
});

describe('faces naming texture coordinates or normals the file lacks', () => {
  const tri = 'v 0 0 0\nv 1 0 0\nv 0 1 0\n';

  test('normals that are never defined: positions kept, normals computed, a warning naming the line', () => {
    const mesh = load(`${tri}f 1//5 2//5 3//5\n`);
    expect(warnings()).toBe(
      'OBJ line 4: normal index 5 is out of range (the file has no normals before this line); its normals are computed from the faces instead',
    );
    expect(mesh.normals).toBeNull(); // the pipeline computes them, as for a file without any
    expect(mesh).toEqual(load(`${tri}f 1 2 3\n`));
    expect(warnings()).toBe(''); // a clean load clears them
  });

  test('a vn past the last one, on a later face: the whole mesh goes without normals', () => {
    const mesh = load(`${tri}v 1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 2//1 4//2 3//1\n`);
    expect(warnings()).toMatch(
      /^OBJ line 7: normal index 2 is out of range \(the file has 1 normals before this line: /,
    );
    expect(mesh.normals).toBeNull();
    expect(mesh.triangles).toBe(2);
  });

  test('a vt past the end: no uvs, normals kept, and the warning', () => {
    const mesh = load(`${tri}vt 0 0\nvn 0 0 1\nf 1/1/1 2/2/1 3/-3/1\n`);
    expect(warnings()).toBe(
      'OBJ line 6: texture coordinate index 2 is out of range (the file has 1 texture coordinates before this line: 1..1, or -1..-1 counting back); the model has no texture coordinates',
    );
    expect(mesh.uvs).toBeNull();
    expect(Array.from(mesh.normals!)).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1]);
  });

  test('both: one warning each, the first line of each', () => {
    load(`${tri}f 1/1/1 2/1/1 3/1/1\nf 1/9 2/9 3/9\n`);
    expect(warnings().split('\n')).toEqual([
      expect.stringMatching(/^OBJ line 4: texture coordinate index 1 is out of range .*no texture coordinates$/),
      expect.stringMatching(/^OBJ line 4: normal index 1 is out of range .*computed from the faces instead$/),
    ]);
  });

  test('still refused: positions out of range, index 0, non-numbers; the warnings of the last load stay', () => {
    load(`${tri}f 1//5 2//5 3//5\n`);
    const before = warnings();
    for (const [face, error] of [
      ['f 1//1 2//1 4//1', /^OBJ line 4: face index 4 is out of range/],
      ['f 1/0 2/1 3/1', /^OBJ line 4: texture coordinate index 0 is invalid \(OBJ counts from 1\)$/],
      ['f 1//x 2//1 3//1', /^OBJ line 4: bad face vertex '1\/\/x'/],
    ] as const) {
      const result = loadModelBytes(m, utf8(`${tri}${face}\n`));
      expect('error' in result ? result.error : 'it loaded').toMatch(error);
    }
    expect(warnings()).toBe(before);
  });
});
