// The object, world, view and screen stages against hand-computed values, the C
// API's checks, stream planning and the allocation count, on the real module.
import { beforeAll, describe, expect, it } from 'vitest';
import { EaselCore } from '../../web/src/engine/core';
import { FRAME_STREAM_NUMBERS } from '../../web/src/engine/worker/stage-frame';
import { loadModule } from './module';

let core: EaselCore;

beforeAll(async () => {
  core = new EaselCore(await loadModule());
});

const rad = (d: number) => (d * Math.PI) / 180;

// Rotation about one axis, applied to a point: the textbook matrices.
function rotate(p: number[], axis: 0 | 1 | 2, degrees: number): number[] {
  const c = Math.cos(rad(degrees)),
    s = Math.sin(rad(degrees));
  const [x, y, z] = p;
  if (axis === 0) return [x, c * y - s * z, s * y + c * z];
  if (axis === 1) return [c * x + s * z, y, -s * x + c * z];
  return [c * x - s * y, s * x + c * y, z];
}

/** A single triangle scene, so vertex i of the streams is vertex i given here. */
function loadTriangle(positions: number[], extra: { uvs?: number[] } = {}) {
  core.loadMesh({
    positions: new Float32Array(positions),
    indices: new Uint32Array([0, 1, 2]),
    uvs: extra.uvs ? new Float32Array(extra.uvs) : undefined,
  });
}

/** Runs the stages up to and including `last`, then ends the frame; returns the positions. */
function positionsAfter(last: 'object' | 'world' | 'view'): Float32Array {
  core.beginFrame(0);
  for (const s of ['object', 'world', 'view'] as const) {
    core.runStage(s);
    if (s === last) break;
  }
  const p = core.stream('position');
  core.endFrame();
  return p;
}

function expectClose(actual: ArrayLike<number>, expected: number[], digits = 4) {
  expect(actual.length).toBe(expected.length);
  expected.forEach((e, i) => {
    expect(actual[i]).toBeCloseTo(e, digits);
  });
}

const tri = [1, 0, 0, 0, 2, 0, 0, 0, 3];

/** Applies f to each vertex of a flat xyz array. */
const eachVertex = (a: number[], f: (p: number[]) => number[]) =>
  [0, 1, 2].flatMap((v) => f(a.slice(3 * v, 3 * v + 3)));
const add = (p: number[], q: number[]) => p.map((x, k) => x + q[k]);

describe('object stage', () => {
  it('centres a new mesh on its bounds', () => {
    loadTriangle(tri); // bounds centre (0.5, 1, 1.5)
    expectClose(positionsAfter('object'), [0.5, -1, -1.5, -0.5, 1, -1.5, -0.5, -1, 1.5]);
  });

  it('scales, then rotates about x, y, z, then translates', () => {
    loadTriangle(tri);
    const scale = [2, 3, 0.5],
      rot = [30, -45, 60],
      move = [5, -2, 7];
    core.setObjectTransform(0, { scale, rotate: rot, translate: move });
    // The given translation replaces the centring: it is the object's position.
    const expected = eachVertex(tri, (p) => {
      const scaled = p.map((x, k) => x * scale[k]);
      return add(rotate(rotate(rotate(scaled, 0, rot[0]), 1, rot[1]), 2, rot[2]), move);
    });
    expectClose(positionsAfter('object'), expected);
  });

  it('keeps normals perpendicular to the surface under non-uniform scale', () => {
    // A plane x + y = 1 (normal (1,1,0)/sqrt2), stretched by 4 along x: the surface
    // becomes x/4 + y = 1, normal along (1/4, 1, 0), not the stretched (4, 1, 0).
    core.loadMesh({
      positions: new Float32Array([1, 0, 0, 0, 1, 0, 1, 0, 1]),
      indices: new Uint32Array([0, 1, 2]),
      normals: new Float32Array([1, 1, 0, 1, 1, 0, 1, 1, 0].map((x) => x / Math.SQRT2)),
    });
    core.set({ shading: 'gouraud' });
    core.setObjectTransform(0, { scale: [4, 1, 1] });
    core.beginFrame(0);
    core.runStage('object');
    const n = core.stream('normal');
    core.endFrame();
    const len = Math.hypot(0.25, 1);
    expectClose(n.slice(0, 3), [0.25 / len, 1 / len, 0]);
  });
});

describe('world stage', () => {
  it('rotates about the scene origin, where object rotation turns about the object', () => {
    loadTriangle(tri);
    core.setObjectTransform(0, { translate: [3, 0, 0] });
    core.setWorldTransform(0, { rotate: [0, 90, 0], translate: [0, 1, 0] });
    const expected = eachVertex(tri, (p) => add(rotate(add(p, [3, 0, 0]), 1, 90), [0, 1, 0]));
    expectClose(positionsAfter('world'), expected);
    // The same rotation in object space turns the object about its own origin and
    // leaves it where it was put.
    core.setWorldTransform(0, {});
    core.setObjectTransform(0, { rotate: [0, 90, 0], translate: [3, 0, 0] });
    expectClose(
      positionsAfter('world'),
      eachVertex(tri, (p) => add(rotate(p, 1, 90), [3, 0, 0])),
    );
  });
});

describe('view stage', () => {
  it('looks at the target: the eye at the origin, looking down -z', () => {
    loadTriangle([1, 2, 3, 0, 0, 0, -1, 2, 3]);
    core.setObjectTransform(0, {}); // no centring: positions as given
    core.set({ camera: { eye: [0, 0, 5], target: [0, 0, 0] } });
    expectClose(positionsAfter('view'), [1, 2, -2, 0, 0, -5, -1, 2, -2]);
    // Looking from +x towards the origin, the camera's right is world -z: x_view = -z_world.
    core.set({ camera: { eye: [5, 0, 0], target: [0, 0, 0] } });
    expectClose(positionsAfter('view'), [-3, 2, -4, 0, 0, -5, -3, 2, -6]);
  });
});

describe('screen stage', () => {
  it('projects, divides and snaps to 1/256 pixel', () => {
    // fovY 90 at aspect 1: a point at view (x, y, -d) lands at ndc (x/d, y/d).
    loadTriangle([0.5, 0, -1, 0, 0.25, -1, -0.3, -0.3, -2]);
    core.setObjectTransform(0, {});
    core.set({
      width: 200,
      height: 200,
      cull: false,
      shading: 'flat',
      debug: 'none',
      camera: { eye: [0, 0, 0], target: [0, 0, -1], fovY: 90, near: 0.1, far: 10 },
    });
    core.beginFrame(0);
    for (const s of ['object', 'world', 'view', 'screen'] as const) core.runStage(s);
    const out = core.screenOutput();
    const xy = Array.from(out.xy.slice(0, 6));
    core.endFrame();
    const screen = (x: number, y: number, d: number) => [
      Math.round((x / d / 2 + 0.5) * 200 * 256),
      Math.round((0.5 - y / d / 2) * 200 * 256),
    ];
    expect(xy).toEqual([...screen(0.5, 0, 1), ...screen(0, 0.25, 1), ...screen(-0.3, -0.3, 2)]);
  });
});

/** Renders one frame on black and returns the pixels something was drawn on. */
function litPixels(): { lit: Set<number>; width: number } {
  core.set({ background: [0, 0, 0] });
  core.render(0);
  const { width, height, rgba } = core.pixels();
  const lit = new Set<number>();
  for (let i = 0; i < width * height; i++) if (rgba[4 * i] || rgba[4 * i + 1] || rgba[4 * i + 2]) lit.add(i);
  return { lit, width };
}

// Point in a convex polygon (either winding), by the sign of every edge function.
function inside(poly: number[][], x: number, y: number): boolean {
  let pos = false,
    neg = false;
  for (let i = 0; i < poly.length; i++) {
    const [ax, ay] = poly[i],
      [bx, by] = poly[(i + 1) % poly.length];
    const e = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
    if (e > 1e-9) pos = true;
    if (e < -1e-9) neg = true;
  }
  return !(pos && neg);
}

describe('clipping', () => {
  const W = 120,
    H = 90,
    near = 0.5;
  const camera = { eye: [0, 0, 0], target: [0, 0, -1], fovY: 60, near, far: 50 };
  const f = 1 / Math.tan(rad(30));
  const project = ([x, y, z]: number[]) => [((f * x * H) / W / -z / 2 + 0.5) * W, (0.5 - (f * y) / -z / 2) * H];

  it('draws the part of a triangle in front of the near plane, and nothing outside its true projection', () => {
    const a = [-1, -0.5, -3],
      b = [1.2, -0.6, -2],
      c = [0.2, 0.8, 1]; // c is behind the eye
    loadTriangle([...a, ...b, ...c]);
    core.setObjectTransform(0, {});
    core.set({
      width: W,
      height: H,
      shading: 'flat',
      cull: false,
      zbuffer: true,
      debug: 'none',
      raster: 'halfspace',
      camera,
    });
    const { lit } = litPixels();
    // The true visible part: the triangle cut by z = -near, then projected.
    const cut = (p: number[], q: number[]) => {
      const t = (-near - p[2]) / (q[2] - p[2]);
      return p.map((x, k) => x + t * (q[k] - x));
    };
    const poly = [a, b, cut(b, c), cut(a, c)].map(project);
    let inCount = 0;
    for (let y = 0; y < H; y++)
      for (let x = 0; x < W; x++) {
        const isIn = inside(poly, x + 0.5, y + 0.5);
        // Pixel centres well inside must be lit; none outside may be (half a pixel of slack for snapping).
        const nearEdge = [
          [-0.5, -0.5],
          [0.5, -0.5],
          [-0.5, 0.5],
          [0.5, 0.5],
        ].some(([dx, dy]) => inside(poly, x + 0.5 + dx, y + 0.5 + dy) !== isIn);
        if (nearEdge) continue;
        expect(lit.has(y * W + x), `pixel ${x},${y}`).toBe(isIn);
        if (isIn) inCount++;
      }
    expect(inCount).toBeGreaterThan(500);
    expect(core.stats().trianglesDrawn).toBe(2); // a quad after clipping: two triangles
  });

  it('draws nothing of a triangle wholly behind the eye', () => {
    loadTriangle([-1, -1, 2, 1, -1, 2, 0, 1, 0.2]);
    core.setObjectTransform(0, {});
    core.set({ width: W, height: H, shading: 'flat', cull: false, camera });
    expect(litPixels().lit.size).toBe(0);
    expect(core.stats().trianglesDrawn).toBe(0);
  });

  it('keeps a triangle with a vertex at w = 0 (in the eye plane) finite and inside its projection', () => {
    const a = [-1, -1, -2],
      b = [1, -1, -2],
      c = [0, 1, 0]; // c at view z = 0: w = 0
    loadTriangle([...a, ...b, ...c]);
    core.setObjectTransform(0, {});
    core.set({ width: W, height: H, shading: 'gouraud', cull: false, camera });
    const { lit } = litPixels();
    expect(lit.size).toBeGreaterThan(100);
    const cut = (p: number[], q: number[]) => {
      const t = (-near - p[2]) / (q[2] - p[2]);
      return p.map((x, k) => x + t * (q[k] - x));
    };
    const poly = [a, b, cut(b, c), cut(a, c)].map(project);
    for (const i of lit) {
      const x = (i % W) + 0.5,
        y = Math.floor(i / W) + 0.5;
      const close = [
        [-1, -1],
        [1, -1],
        [-1, 1],
        [1, 1],
      ].some(([dx, dy]) => inside(poly, x + dx, y + dy));
      expect(close, `pixel ${x},${y} outside the projection`).toBe(true);
    }
    const depth = core.depth()!;
    expect(depth.every((d) => Number.isFinite(d))).toBe(true);
  });
});

describe('streams', () => {
  it('allocates only what the shading needs', () => {
    core.loadShape('sphere');
    core.set({
      width: 64,
      height: 48,
      shading: 'flat',
      debug: 'none',
      zbuffer: true,
      camera: { eye: [0, 0, 4], target: [0, 0, 0] },
    });
    core.render();
    expect(core.stats().streams).not.toContain('normal');
    expect(core.stats().streams).not.toContain('uv');
    expect(core.stats().streams).toContain('depth');

    core.set({ shading: 'gouraud' });
    core.render();
    expect(core.stats().streams).toEqual(expect.arrayContaining(['position', 'normal', 'color', 'depth']));
    expect(core.stats().streams).not.toContain('uv');

    core.set({ shading: 'textured' });
    core.render();
    expect(core.stats().streams).toContain('uv');
    expect(core.stats().streams).not.toContain('tangent');

    core.set({ shading: 'bump' });
    core.render();
    expect(core.stats().streams).toEqual(expect.arrayContaining(['uv', 'tangent', 'normal']));

    core.set({ shading: 'wireframe' });
    core.render();
    expect(core.stats().streams).toEqual(['position']);
    expect(core.depth()).toBeNull();
  });

  it('says what the streams and buffers hold, in bytes', () => {
    core.loadShape('sphere');
    const V = core.module._easel_mesh_vertex_count(),
      pixels = 64 * 48;
    core.set({ width: 64, height: 48, shading: 'flat', zbuffer: true, camera: { eye: [0, 0, 4], target: [0, 0, 0] } });
    core.render();
    const flat = core.stats().streamBytes;
    expect(flat).toBeGreaterThanOrEqual(3 * 4 * pixels + 2 * 12 * V); // two colour buffers, depth; positions in list and frame
    core.set({ shading: 'gouraud' });
    core.render();
    const gouraud = core.stats().streamBytes;
    expect(gouraud).toBeGreaterThan(flat); // normals and vertex colours
    core.set({ debug: 'overdraw' });
    core.render();
    expect(gouraud - core.stats().streamBytes).toBe((4 - 2) * pixels); // no float depth, a 16-bit count a pixel
    core.set({ debug: 'none' });
  });

  it('allocates nothing per frame once a scene is steady', () => {
    core.loadShape('teapot', 6);
    for (const shading of ['flat', 'gouraud', 'phong', 'textured', 'bump', 'wireframe'] as const) {
      for (const zbuffer of [true, false]) {
        core.set({
          width: 160,
          height: 120,
          shading,
          zbuffer,
          cull: false,
          camera: { eye: [0.3, 1, 4], target: [0, 0, 0] },
        });
        for (let i = 0; i < 3; i++) core.render((i % 2) as 0 | 1);
        expect(core.stats().allocationsLastFrame, `${shading}, zbuffer ${zbuffer}`).toBe(0);
      }
    }
    // Clipping adds vertices: the streams keep the capacity they grew to.
    core.set({ shading: 'gouraud', camera: { eye: [0, 0.5, 0.2], target: [0, 0, -1], near: 0.1, far: 10 } });
    for (let i = 0; i < 3; i++) core.render();
    expect(core.stats().trianglesDrawn).toBeGreaterThan(0);
    expect(core.stats().allocationsLastFrame).toBe(0);
  });

  it('fits near and far to the scene when the camera leaves them out', () => {
    core.loadShape('cube');
    core.set({ width: 64, height: 64, shading: 'flat', camera: { eye: [0, 0, 1000], target: [0, 0, 0], fovY: 0.2 } });
    expect(litPixels().lit.size).toBeGreaterThan(100);
  });

  it('fits them again when an object moves, not to where it was', () => {
    core.loadShape('cube');
    core.set({ width: 64, height: 64, shading: 'flat', camera: { eye: [0, 0, 1000], target: [0, 0, 0], fovY: 0.2 } });
    expect(litPixels().lit.size).toBeGreaterThan(100);
    // 500 units nearer the eye: in front of the near plane fitted to the cube at the origin.
    core.setObjectTransform(0, { translate: [0, 0, 500] });
    expect(litPixels().lit.size).toBeGreaterThan(100);
    core.setObjectTransform(0, { translate: [0, 0, 0] });
  });

  it("hands a stage that reads the streams first the list's object-space vertices, after a frame drawn in one pass", () => {
    core.loadShape('sphere');
    core.set({ width: 64, height: 48, shading: 'gouraud', camera: { eye: [0, 0, 4], target: [0, 0, 0] } });
    core.render(); // the one pass: it writes view space into the frame's streams, from the list
    const m = core.module;
    const list = (id: number) =>
      new Float32Array(m.HEAPU8.buffer, m._easel_frame_stream(id), m._easel_frame_stream_length(id)).slice();
    core.beginFrame(0);
    const position = core.stream('position'),
      normal = core.stream('normal');
    expect(position.length).toBeGreaterThan(0);
    expect(position).toEqual(list(FRAME_STREAM_NUMBERS.listPosition));
    expect(normal).toEqual(list(FRAME_STREAM_NUMBERS.listNormal));
    core.endFrame();
  });
});

describe('the frame clear', () => {
  it('is timed on its own, apart from the setup: a framebuffer 100 times larger takes longer to clear', () => {
    core.loadShape('cube');
    const clear = (width: number, height: number) => {
      core.set({ width, height, shading: 'flat', zbuffer: true });
      let least = Infinity; // the least of a few frames: another process may hold the core in one
      for (let k = 0; k < 5; k++) {
        core.beginFrame(0);
        least = Math.min(least, core.clearMs());
        core.endFrame();
      }
      return least;
    };
    const small = clear(160, 120),
      large = clear(1600, 1200);
    expect(small).toBeGreaterThanOrEqual(0);
    expect(large).toBeGreaterThan(4 * small);
  });
});

describe('C API checks', () => {
  it('refuses bad options with a message naming the value', () => {
    expect(() => core.set({ shading: 'shiny' as never })).toThrow(/shading: 'shiny' is not one of/);
    expect(() => core.set({ width: 0 })).toThrow(/size 0x/);
    expect(() => core.set({ camera: { eye: [1, 1, 1], target: [1, 1, 1] } })).toThrow(/same point/);
    expect(() => core.set({ camera: { eye: [0, 0, 1], target: [0, 0, 0], up: [0, 0, 2] } })).toThrow(/parallel/);
    expect(() => core.set({ camera: { eye: [0, 0, 1], target: [0, 0, 0], near: 5, far: 1 } })).toThrow(
      /0 < near < far/,
    );
    expect(() => core.set({ camera: { eye: [0, NaN, 1], target: [0, 0, 0] } })).toThrow(/finite/);
    // A long value is shown cut short, saying how much was left out.
    const long = Array.from({ length: 12 }, (_, i) => i);
    expect(() => core.set({ camera: { eye: long as never, target: [0, 0, 0] } })).toThrow(
      'camera.eye: [0, 1, 2, 3, 4, 5, 6, 7, … (4 more)] is not',
    );
  });

  it('refuses a bad mesh, names the element, and keeps the scene', () => {
    core.loadShape('cube');
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect(() => core.loadMesh({ positions, indices: new Uint32Array([0, 1, 3]) })).toThrow(
      /indices\[2\] = 3 is past the last vertex/,
    );
    const nan = positions.slice();
    nan[4] = NaN;
    expect(() => core.loadMesh({ positions: nan, indices: new Uint32Array([0, 1, 2]) })).toThrow(
      /positions\[4\] is NaN \(vertex 1, y\)/,
    );
    expect(() =>
      core.loadMesh({ positions, indices: new Uint32Array([0, 1, 2]), colors: new Float32Array(9).fill(2) }),
    ).toThrow(/outside 0\.\.1/);
    expect(() => core.loadMesh({ positions, indices: new Uint32Array([0, 1]) })).toThrow(/multiple of 3/);
    const uvs = new Float32Array([0, 0, 3e38, 0, 0, 1]);
    expect(() => core.loadMesh({ positions, indices: new Uint32Array([0, 1, 2]), uvs })).toThrow(
      /uvs\[2\] = .* is beyond \+-1e6/,
    );
    expect(core.loadShape('cube').triangles).toBe(12);
    expect(core.module._easel_mesh_triangle_count()).toBe(12);
  });

  it('runs stages only in order, inside a frame', () => {
    expect(() => core.runStage('view')).toThrow(/no frame begun/);
    core.beginFrame(0);
    core.runStage('view');
    expect(() => core.runStage('object')).toThrow(/already run/);
    expect(() => core.set({ shading: 'flat' })).toThrow(/while a frame is being drawn/);
    core.endFrame();
  });
});

describe('lighting', () => {
  const full = () => {
    core.loadShape('cube');
    core.set({
      width: 32,
      height: 32,
      shading: 'flat',
      debug: 'none',
      cull: true,
      zbuffer: true,
      background: [0, 0, 0],
      camera: { eye: [0, 0, 5], target: [0, 0, 0], fovY: 20 },
    });
  };
  const centre = () => {
    core.render();
    const { rgba, width, height } = core.pixels();
    const i = 4 * ((height / 2) * width + width / 2);
    return [rgba[i], rgba[i + 1], rgba[i + 2]];
  };

  it('lights with the material and lights it is given', () => {
    full();
    // Ambient only: the albedo times the ambient weight, whatever the lights.
    core.set({ material: { albedo: [1, 0.5, 0.25], ambient: 1, diffuse: 0, specular: 0 }, lights: [] });
    expect(centre()).toEqual([255, 128, 64]);
    // One white light straight at the front face: ambient + diffuse * N.L = 0.2 + 0.5.
    core.set({
      material: { albedo: [1, 1, 1], ambient: 0.2, diffuse: 0.5, specular: 0 },
      lights: [{ kind: 'directional', direction: [0, 0, 1] }],
    });
    expect(centre()).toEqual([179, 179, 179]);
  });

  it('refuses bad lights and materials by name', () => {
    expect(() => core.set({ material: { albedo: [2, 0, 0] } })).toThrow(/albedo must be three numbers from 0 to 1/);
    expect(() => core.set({ lights: [{ kind: 'directional', direction: [0, 0, 0] }] })).toThrow(
      /lights\[0\]: a directional light needs a nonzero direction/,
    );
    expect(() => core.set({ lights: Array(5).fill({ kind: 'point', position: [0, 0, 1] }) })).toThrow(
      /from 0 to 4 lights/,
    );
    expect(() => core.set({ lights: [{ kind: 'spot', position: [0, 0, 1] } as never] })).toThrow(
      /lights\[0\]\.kind: 'spot'/,
    );
  });
});
