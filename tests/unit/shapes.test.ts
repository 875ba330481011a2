// The generated shapes, checked through the real WebAssembly module: closed,
// wound outward, with unit normals, uvs and no zero-area triangles; the teapot
// with the paper's triangle count.
import { beforeAll, describe, expect, it } from 'vitest';
import { currentMesh, loadModule, loadShape, type EaselModule, type MeshView } from './module';

type Vec = [number, number, number];

const SHAPES = ['tetrahedron', 'cube', 'cylinder', 'cone', 'sphere', 'torus', 'teapot'];
const CLOSED = SHAPES.filter((s) => s !== 'teapot'); // Newell's teapot has gaps at the lid, spout and handle
const CONVEX = ['tetrahedron', 'cube', 'cylinder', 'cone', 'sphere'];

const sub = (a: Vec, b: Vec): Vec => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: Vec, b: Vec) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec, b: Vec): Vec => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const len = (a: Vec) => Math.sqrt(dot(a, a));
const at = (a: Float32Array, i: number): Vec => [a[3 * i], a[3 * i + 1], a[3 * i + 2]];

function triangles(mesh: MeshView): [number, number, number][] {
  const out: [number, number, number][] = [];
  const i = mesh.indices;
  for (let t = 0; t < mesh.triangles; t++) out.push([i[3 * t], i[3 * t + 1], i[3 * t + 2]]);
  return out;
}

/** Twice the triangle's area, as a vector along its normal: (b - a) x (c - a). */
function faceCross(mesh: MeshView, [a, b, c]: number[]): Vec {
  const pa = at(mesh.positions, a);
  return cross(sub(at(mesh.positions, b), pa), sub(at(mesh.positions, c), pa));
}

/** Each vertex's representative: the first vertex within `tol` of it (a hash grid of cells of size tol). */
function weld(positions: Float32Array, tol = 1e-5): Uint32Array {
  const cells = new Map<string, number[]>();
  const id = new Uint32Array(positions.length / 3);
  for (let v = 0; v < id.length; v++) {
    const p = at(positions, v);
    const c = p.map((x) => Math.floor(x / tol));
    id[v] = v;
    search: for (let dx = -1; dx <= 1; dx++)
      for (let dy = -1; dy <= 1; dy++)
        for (let dz = -1; dz <= 1; dz++)
          for (const w of cells.get(`${c[0] + dx},${c[1] + dy},${c[2] + dz}`) ?? [])
            if (len(sub(at(positions, w), p)) <= tol) {
              id[v] = id[w];
              break search;
            }
    const key = c.join(',');
    cells.set(key, [...(cells.get(key) ?? []), v]);
  }
  return id;
}

/** How often each directed edge a->b occurs, after welding. */
function directedEdges(mesh: MeshView): Map<string, number> {
  const id = weld(mesh.positions);
  const edges = new Map<string, number>();
  for (const tri of triangles(mesh))
    for (let k = 0; k < 3; k++) {
      const key = `${id[tri[k]]}>${id[tri[(k + 1) % 3]]}`;
      edges.set(key, (edges.get(key) ?? 0) + 1);
    }
  return edges;
}

/** The volume enclosed, by the divergence theorem: the sum over triangles of a . (b x c) / 6. */
function signedVolume(mesh: MeshView): number {
  let v = 0;
  const p = (i: number) => at(mesh.positions, i);
  for (const [a, b, c] of triangles(mesh)) v += dot(p(a), cross(p(b), p(c))) / 6;
  return v;
}

function boxCentre(mesh: MeshView): Vec {
  const lo: Vec = [Infinity, Infinity, Infinity],
    hi: Vec = [-Infinity, -Infinity, -Infinity];
  for (let v = 0; v < mesh.vertices; v++)
    for (let k = 0; k < 3; k++) {
      lo[k] = Math.min(lo[k], mesh.positions[3 * v + k]);
      hi[k] = Math.max(hi[k], mesh.positions[3 * v + k]);
    }
  return [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
}

let m: EaselModule;
const meshes = new Map<string, MeshView>();
beforeAll(async () => {
  m = await loadModule();
  for (const name of SHAPES) meshes.set(name, loadShape(m, name));
});

describe.each(SHAPES)('%s', (name) => {
  const mesh = () => meshes.get(name)!;

  it('has normals and finite uvs for every vertex, and valid indices', () => {
    const s = mesh();
    expect(s.triangles).toBeGreaterThan(0);
    expect(s.normals).not.toBeNull();
    expect(s.uvs).not.toBeNull();
    expect(s.uvs!.length).toBe(2 * s.vertices);
    expect(s.uvs!.every(Number.isFinite)).toBe(true);
    expect(s.positions.every(Number.isFinite)).toBe(true);
    expect(s.indices.every((i) => i < s.vertices)).toBe(true);
  });

  it('has unit normals', () => {
    const s = mesh();
    for (let v = 0; v < s.vertices; v++) expect(Math.abs(len(at(s.normals!, v)) - 1)).toBeLessThan(1e-4);
  });

  it('has no zero-area triangles', () => {
    const s = mesh();
    const smallest = Math.min(...triangles(s).map((t) => len(faceCross(s, t)) / 2));
    expect(smallest).toBeGreaterThan(1e-7);
  });

  it('winds each triangle the way its vertex normals point', () => {
    const s = mesh();
    const wrong = triangles(s).filter((t) => {
      const n = t.map((v) => at(s.normals!, v));
      const mean: Vec = [n[0][0] + n[1][0] + n[2][0], n[0][1] + n[1][1] + n[2][1], n[0][2] + n[1][2] + n[2][2]];
      return dot(faceCross(s, t), mean) <= 0;
    });
    expect(wrong.length).toBe(0);
  });

  it('fits in [-1, 1] on every axis, about unit size', () => {
    const s = mesh();
    const extent = Math.max(...s.positions.map(Math.abs));
    expect(extent).toBeLessThanOrEqual(1 + 1e-5);
    expect(extent).toBeGreaterThan(0.9);
  });
});

describe.each(CLOSED)('%s (closed)', (name) => {
  it('is closed and consistently wound: each edge is crossed once in each direction', () => {
    const edges = directedEdges(meshes.get(name)!);
    const bad = [...edges].filter(([key, count]) => {
      const [a, b] = key.split('>');
      return count !== 1 || edges.get(`${b}>${a}`) !== 1;
    });
    expect(bad).toEqual([]);
  });

  it('encloses a positive volume', () => {
    expect(signedVolume(meshes.get(name)!)).toBeGreaterThan(0);
  });
});

describe.each(CONVEX)('%s (convex)', (name) => {
  it('has normals pointing away from its centre', () => {
    const s = meshes.get(name)!;
    const c = boxCentre(s);
    for (let v = 0; v < s.vertices; v++) expect(dot(at(s.normals!, v), sub(at(s.positions, v), c))).toBeGreaterThan(0);
  });
});

describe('volumes near the analytic ones', () => {
  const cases: [string, number, number][] = [
    ['cube', 8, 1e-5], // side 2
    ['tetrahedron', (8 * Math.sqrt(3)) / 27, 1e-5], // regular, inscribed in the unit sphere
    ['sphere', (4 / 3) * Math.PI, 0.03], // radius 1, 32 segments
    ['cylinder', 2 * Math.PI, 0.01], // radius 1, height 2
    ['cone', (2 / 3) * Math.PI, 0.01], // radius 1, height 2
    ['torus', 2 * Math.PI ** 2 * 0.7 * 0.3 ** 2, 0.04], // R = 0.7, r = 0.3; its 16-sided tube loses 2.5%
  ];
  it.each(cases)('%s', (name, exact, tolerance) => {
    const v = signedVolume(meshes.get(name)!);
    expect(Math.abs(v - exact) / exact).toBeLessThan(tolerance);
  });

  it('the sphere converges on 4/3 pi as it is tessellated more finely', () => {
    const error = (n: number) => Math.abs(signedVolume(loadShape(m, 'sphere', n)) - (4 / 3) * Math.PI);
    expect(error(64)).toBeLessThan(error(16) / 3);
  });
});

describe('sharp edges', () => {
  it('the cube has 24 vertices and 12 triangles; the tetrahedron 12 and 4', () => {
    expect([meshes.get('cube')!.vertices, meshes.get('cube')!.triangles]).toEqual([24, 12]);
    expect([meshes.get('tetrahedron')!.vertices, meshes.get('tetrahedron')!.triangles]).toEqual([12, 4]);
  });

  const FLAT = ['tetrahedron', 'cube', 'cylinder', 'cone'];
  it.each(FLAT)('flat faces of the %s carry the face normal at every corner', (name) => {
    const s = meshes.get(name)!;
    const flat = name === 'tetrahedron' || name === 'cube';
    for (const t of triangles(s)) {
      const f = faceCross(s, t);
      const n = f.map((x) => x / len(f)) as Vec;
      if (!flat && Math.abs(n[1]) < 0.9999) continue; // the curved side; caps face straight up or down
      for (const v of t) expect(dot(at(s.normals!, v), n)).toBeGreaterThan(0.9999);
    }
  });
});

describe('tessellation', () => {
  it('0 picks the default: 32 segments around', () => {
    expect(loadShape(m, 'sphere', 0).triangles).toBe(loadShape(m, 'sphere', 32).triangles);
    expect(loadShape(m, 'sphere', 32).triangles).toBe(2 * 32 * 15); // 16 rings, one triangle per quad at each pole
    expect(loadShape(m, 'cylinder', 0).triangles).toBe(4 * 32); // side, and a fan per cap
    expect(loadShape(m, 'cone', 0).triangles).toBe(2 * 32);
    expect(loadShape(m, 'torus', 0).triangles).toBe(2 * 32 * 16);
  });

  it('sets the number of segments', () => {
    expect(loadShape(m, 'sphere', 8).triangles).toBe(2 * 8 * 3);
    expect(loadShape(m, 'cylinder', 5).triangles).toBe(20);
  });

  const CURVED = ['sphere', 'torus', 'cylinder', 'cone'];
  it.each(CURVED)('the coarsest %s is still closed and has no zero-area triangle', (name) => {
    const s = loadShape(m, name, 1);
    expect([...directedEdges(s).values()].every((c) => c === 1)).toBe(true);
    expect(Math.min(...triangles(s).map((t) => len(faceCross(s, t))))).toBeGreaterThan(1e-6);
    expect(signedVolume(s)).toBeGreaterThan(0);
  });
});

describe('teapot', () => {
  it('has the 2,256 triangles of the paper at 6 x 6 quads per patch (the default)', () => {
    expect(meshes.get('teapot')!.triangles).toBe(2256);
    expect(loadShape(m, 'teapot', 6).triangles).toBe(2256);
  });

  it.each([1, 2, 3, 4, 8, 10])('has 32 n^2 2 - 8 n triangles at n = %i', (n) => {
    const s = loadShape(m, 'teapot', n);
    expect(s.triangles).toBe(32 * n * n * 2 - 8 * n);
    expect(s.normals!.every(Number.isFinite)).toBe(true);
  });

  it.each([2, 3, 4, 8, 10])('has no zero-area triangle at n = %i', (n) => {
    const s = loadShape(m, 'teapot', n);
    expect(Math.min(...triangles(s).map((t) => len(faceCross(s, t))))).toBeGreaterThan(0);
  });

  it('at n = 1 is flat only where the four corners of the spout lip lie on one line', () => {
    // The two patches at the spout's end have all four corners on the line y = 0,
    // z = 2.4 (Newell's coordinates): one quad each, so their four triangles have no
    // area. From n = 2 on, the grid leaves that line.
    const s = loadShape(m, 'teapot', 1);
    const flat = triangles(s).filter((t) => len(faceCross(s, t)) < 1e-9);
    expect(flat.length).toBe(4);
    for (const t of flat) for (const v of t) expect(s.positions[3 * v]).toBeGreaterThan(0.7);
  });

  it('stands upright, y up, spout towards +x and handle towards -x, normals outward', () => {
    const s = meshes.get('teapot')!;
    const extreme = (axis: number, sign: number) => {
      const p = (v: number) => sign * s.positions[3 * v + axis];
      let best = 0;
      for (let v = 1; v < s.vertices; v++) if (p(v) > p(best)) best = v;
      return best;
    };
    const top = extreme(1, 1),
      bottom = extreme(1, -1),
      handle = extreme(0, -1);
    expect(s.normals![3 * top + 1]).toBeGreaterThan(0.99); // the knob's top
    expect(s.normals![3 * bottom + 1]).toBeLessThan(-0.99); // the base
    expect(s.normals![3 * handle]).toBeLessThan(-0.9); // the back of the handle
    expect(s.positions[3 * extreme(0, 1)]).toBeGreaterThan(0.9); // the spout
    const c = boxCentre(s);
    expect(s.positions[3 * top + 1] - c[1]).toBeLessThan(0.6); // wider than tall
  });

  it('has uvs that are the patch parameters, in [0, 1]', () => {
    const uvs = meshes.get('teapot')!.uvs!;
    expect(uvs.every((x) => x >= 0 && x <= 1)).toBe(true);
  });

  it('encloses a positive volume (it is nearly closed)', () => {
    expect(signedVolume(meshes.get('teapot')!)).toBeGreaterThan(0);
  });
});

describe('unknown shapes', () => {
  it('throws with a message that names the shape, and keeps the current mesh', () => {
    const cube = loadShape(m, 'cube');
    expect(() => loadShape(m, 'dodecahedron')).toThrow(/dodecahedron/);
    expect(currentMesh(m).vertices).toBe(cube.vertices);
  });
});
