// The pixel inspector on the real module (wasm/src/pipeline/inspect.cpp, through
// EaselCore.inspect): edge functions worked out by hand, the top-left rule's word on
// a centre that lies on an edge, a depth-test loser with both depths, a triangle cut
// by the near plane with the t of each vertex clipping made, the stream table, every
// number the frame's own, and the refusals.
import { beforeAll, describe, expect, it } from 'vitest';
import { EaselCore } from '../../web/src/engine/core';
import { loadModule } from './module';
import { H, W, core, init, loadScreenMesh, setup } from './raster-scene';

beforeAll(init);

// E(a -> b, p) = (bx - ax)(py - ay) - (by - ay)(px - ax), all in 1/256 pixel.
const edge = (a: number[], b: number[], p: number[]) => (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);

describe('coverage', () => {
  it("gives the winner's three edge functions at the pixel centre, as worked out by hand", () => {
    setup();
    loadScreenMesh(
      [
        [10, 10],
        [50, 12],
        [20, 50],
      ],
      [0, 1, 2],
    );
    core.render();
    const story = core.inspect(25, 20);
    // The corners in 24.8 fixed point, and the centre of pixel (25, 20): (25.5, 20.5) pixels.
    const [a, b, c] = [
      [2560, 2560],
      [12800, 3072],
      [5120, 12800],
    ];
    const p = [25 * 256 + 128, 20 * 256 + 128];
    // Twice the area, E of 0 -> 1 at vertex 2: 10240 * 10240 - 512 * 2560, positive
    // (clockwise on screen), so edge i runs from corner i + 1 to corner i + 2.
    expect(edge(a, b, c)).toBe(103546880);
    const byHand = [edge(b, c, p), edge(c, a, p), edge(a, b, p)];
    expect(byHand).toEqual([44302336, 33751040, 25493504]);
    expect(story.edges!.twiceArea).toBe(103546880);
    expect(story.edges!.winding).toBe('clockwise');
    expect(story.edges!.edges.map((e) => e.value)).toEqual(byHand);
    expect(story.edges!.edges.map((e) => [e.from, e.to])).toEqual([
      [1, 2],
      [2, 0],
      [0, 1],
    ]);
    expect(story.edges!.edges.every((e) => e.decision === 'inside')).toBe(true);
    expect(story.coverage.winner).toEqual({ draw: 0, triangle: 0, object: 0 });
    expect(story.corners!.map((k) => k.screen.fixed)).toEqual([a, b, c]);
    expect(story.corners![1].screen.pixels).toEqual([50, 12]);
    // The screen-space barycentrics are E_i / area, in float.
    expect(story.interpolation!.screen).toEqual(
      byHand.map((e) => Math.fround(Math.fround(e) * Math.fround(1 / 103546880))),
    );
  });

  it('on a shared edge names the top-left decision for both triangles', () => {
    setup();
    // A vertical edge x = 10.5 from y = 10 to 40, shared by a triangle on its right
    // (where it is a left edge) and one on its left (where it is a right edge).
    loadScreenMesh(
      [
        [10.5, 10],
        [40, 25],
        [10.5, 40],
        [0, 25],
      ],
      [0, 1, 2, 0, 3, 2],
    );
    core.render();
    const story = core.inspect(10, 25); // centre (10.5, 25.5): on the edge
    expect(story.coverage.winner?.triangle).toBe(0);
    const onEdge = story.edges!.edges.find((e) => e.value === 0)!;
    expect(onEdge.decision).toBe('on the edge: a left edge, covered');
    expect([onEdge.from, onEdge.to]).toEqual([2, 0]); // upwards: from (10.5, 40) to (10.5, 10)
    expect(story.coverage.candidates.map((k) => [k.triangle, k.outcome])).toEqual([
      [0, 'won'],
      [1, 'left out by the top-left rule'],
    ]);
  });

  it('names a farther triangle drawn second as failing the depth test, with both depths', () => {
    setup();
    // Two squares' worth of overlap: the near one (z = 2, 8 units from the eye) drawn
    // first, the far one (z = -2, 12 units) second. Orthographic, near 1, far 20:
    // window depth (d - 1) / 19.
    loadScreenMesh(
      [
        [5, 5, 2],
        [40, 5, 2],
        [5, 40, 2],
        [8, 8, -2],
        [50, 8, -2],
        [8, 50, -2],
      ],
      [0, 1, 2, 3, 4, 5],
    );
    core.render();
    const story = core.inspect(15, 15);
    const [near, far] = story.coverage.candidates;
    expect(near).toMatchObject({ draw: 0, triangle: 0, outcome: 'won' });
    expect(far).toMatchObject({ draw: 1, triangle: 1, outcome: 'failed the depth test', by: 0 });
    expect(near.depth).toBeCloseTo(7 / 19, 6);
    expect(far.depth).toBeCloseTo(11 / 19, 6);
    expect(far.heldDepth).toBe(near.depth);
    expect(near.heldDepth).toBe(1); // the standard form is cleared to 1
    expect(story.interpolation!.depth).toBe(near.depth);
    expect(story.interpolation!.zbuffer).toBe(core.depth()![15 * W + 15]);
    expect(story.depthForm).toBe('standard');
  });

  it('replays the reversed form too: cleared to 0, nearer is greater', () => {
    core.set({ depth: 'reversed' });
    core.render();
    const [near, far] = core.inspect(15, 15).coverage.candidates;
    expect(near.heldDepth).toBe(0);
    expect(near.depth).toBeCloseTo(12 / 19, 6);
    expect(far).toMatchObject({ outcome: 'failed the depth test', heldDepth: near.depth });
    core.set({ depth: 'standard' });
  });

  it('names a triangle drawn over by a later one when the z-buffer is off', () => {
    setup({ zbuffer: false });
    loadScreenMesh(
      [
        [5, 5, 0],
        [40, 5, 0],
        [5, 40, 0],
        [8, 8, 0],
        [50, 8, 0],
        [8, 50, 0],
      ],
      [0, 1, 2, 3, 4, 5],
    );
    core.render();
    const story = core.inspect(15, 15);
    expect(story.depthForm).toBe('off');
    expect(story.coverage.candidates.map((k) => [k.outcome, k.by])).toEqual([
      ['drawn over', story.coverage.candidates[1].draw],
      ['won', null],
    ]);
  });
});

/** One triangle, drawn from z = 5 looking down -z with the near plane 1 unit ahead. */
function drawNearCut(positions: number[]): void {
  core.set({
    width: W,
    height: H,
    shading: 'gouraud',
    cull: false,
    zbuffer: true,
    debug: 'none',
    raster: 'halfspace',
  });
  core.set({ camera: { eye: [0, 0, 5], target: [0, 0, 0], fovY: 60, near: 1, far: 100 } });
  core.loadMesh({ positions: new Float32Array(positions), indices: new Uint32Array([0, 1, 2]) });
  core.setObjectTransform(0, { translate: [0, 0, 0] });
  core.render();
}

describe('clipping and culling', () => {
  it('reports a triangle cut by the near plane as clipped, with the vertices clipping made', () => {
    // The third corner is 5 units behind the eye.
    drawNearCut([-1, -1, 0, 1, -1, 0, 0, 2, 10]);
    // (0, -0.4, 2) lies on the triangle, 3 units from the eye: pixel (31, 39).
    const story = core.inspect(31, 39);
    expect(story.coverage.winner?.triangle).toBe(0);
    expect(story.listVertices).toBe(3);
    expect(story.clipped).toBe(true);
    const made = story.corners!.filter((k) => k.madeByClipping);
    expect(made.length).toBeGreaterThan(0);
    for (const k of made) {
      expect(k.vertex).toBeGreaterThanOrEqual(3);
      expect(k.outcodes).toBeNull();
    }
    // A corner on the near plane has window depth 0 (standard form).
    expect(made.some((k) => k.screen.depth === 0)).toBe(true);
    const kept = story.corners!.filter((k) => !k.madeByClipping);
    for (const k of kept) expect(k.outcodes).toEqual([]);
  });

  it('gives each vertex clipping made its two corners, its plane and its t, as worked out by hand', () => {
    // The eye looks down -z from z = 5, so view = world - (0, 0, 5): the corners lie at
    // view z -5, -3 and +5 (behind the eye), and the near plane at view z = -1.
    drawNearCut([-1, -1, 0, 1, -1, 2, 0, 2, 10]);
    // A vertex's distance to the near plane in clip space, z + w, is -2f (z + n) / (f - n)
    // for view z (f, n the far and near distances): proportional to -(z + 1), which is
    // 4, 2 and -6 at the corners. Clipping's t is d_in / (d_in - d_out), from the inside
    // corner: 2 / (2 + 6) = 0.25 along 1 -> 2, and 4 / (4 + 6) = 0.4 along 0 -> 2.
    // Sutherland-Hodgman walks 0 -> 1 -> 2 -> 0, so it makes vertex 3 on 1 -> 2 first,
    // then vertex 4 on 2 -> 0, and the polygon 0 1 3 4 is drawn as the fan 0 1 3, 0 3 4.
    // In view space vertex 3 is (1, -1, -3) + 0.25 (-1, 3, 8) = (0.75, -0.25, -1) and
    // vertex 4 is (-1, -1, -5) + 0.4 (1, 3, 10) = (-0.6, 0.2, -1). On screen (x = 32 +
    // 32 cot 30° x/-z, y = 32 - 32 cot 30° y/-z) the second fan triangle has its corners
    // at about (20.9, 43.1), (73.6, 45.9) and (-1.2, 20.9): it holds the centre of pixel (28, 40).
    const story = core.inspect(28, 40);
    expect(story.coverage.winner).toEqual({ draw: 1, triangle: 0, object: 0 });
    expect(story.corners!.map((k) => k.vertex)).toEqual([0, 3, 4]);
    expect(story.clipped).toBe(true);
    const made = story.clipVertices!;
    expect(made.map(({ t, ...rest }) => rest)).toEqual([
      { vertex: 3, from: 1, to: 2, plane: 'near' },
      { vertex: 4, from: 0, to: 2, plane: 'near' },
    ]);
    // t in double from the float projection's entries: within a float's rounding of the exact ratio.
    expect(made[0].t).toBeCloseTo(0.25, 6);
    expect(made[1].t).toBeCloseTo(0.4, 6);
    const view = story.corners!.map((k) => k.view);
    for (const [got, want] of [
      [view[1], [0.75, -0.25, -1]],
      [view[2], [-0.6, 0.2, -1]],
    ])
      for (const k of [0, 1, 2]) expect(got[k]).toBeCloseTo(want[k], 6);
  });

  it('lists the back faces the view stage culled over the pixel', () => {
    setup({ cull: true });
    // Counter-clockwise as seen (front) and its mirror (a back face).
    loadScreenMesh(
      [
        [10, 10],
        [10, 50],
        [50, 10],
      ],
      [0, 1, 2, 0, 2, 1],
    );
    core.render();
    const story = core.inspect(20, 20);
    expect(story.coverage.candidates).toHaveLength(1);
    expect(story.coverage.culled).toHaveLength(1);
    expect(story.coverage.culled![0].triangle).toBe(story.coverage.winner!.triangle === 0 ? 1 : 0);
  });
});

describe('the numbers are the frame’s own', () => {
  it('Gouraud: the blend is the pixel, the depth is the z-buffer’s, the corners are the streams’', () => {
    core.loadShape('sphere', 24);
    core.set({ width: 160, height: 120, shading: 'gouraud', cull: true, zbuffer: true, raster: 'halfspace' });
    core.set({ camera: { eye: [0.3, 0.4, 3], target: [0, 0, 0] } });
    core.render();
    const rgba = core.pixels().rgba;
    const depth = core.depth()!;
    for (const [x, y] of [
      [80, 60],
      [70, 40],
      [101, 77],
    ]) {
      const story = core.inspect(x, y);
      const i = y * 160 + x;
      expect(story.pixel).toEqual([rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]]);
      expect(story.shading!.rgb).toEqual(story.pixel);
      expect(story.interpolation!.depth).toBe(depth[i]);
      expect(story.interpolation!.zbuffer).toBe(depth[i]);
      expect(story.shading!.cornerColors).toHaveLength(3);
      const l = story.interpolation!.perspective;
      expect(l[0] + l[1] + l[2]).toBeCloseTo(1, 6);
    }
  });

  it('Phong: each light’s terms add up to the colour the pixel holds', () => {
    core.set({ shading: 'phong' });
    core.render();
    const rgba = core.pixels().rgba;
    const story = core.inspect(80, 60);
    const i = 60 * 160 + 80;
    expect(story.shading!.rgb).toEqual([rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]]);
    const s = story.shading!;
    expect(s.lights!.length).toBeGreaterThan(0);
    const sum = [0, 1, 2].map((k) =>
      Math.min(
        1,
        s.lights!.reduce((c, l) => Math.fround(c + l.contribution[k]), s.ambient![k]),
      ),
    );
    expect(sum).toEqual(s.color);
    expect(Math.hypot(...s.normal!)).toBeCloseTo(1, 6);
  });
});

describe('the stream table', () => {
  it("gives each corner's entries in the list, after view and after screen, as worked out by hand", () => {
    // The orthographic camera of raster-scene.ts: view = world - (32, 32, 10), screen
    // (x, y) = (world x, 64 - world y), window depth (distance - near) / (far - near).
    setup({ shading: 'gouraud' });
    loadScreenMesh(
      [
        [10, 10, 2],
        [50, 12, 2],
        [20, 50, 2],
      ],
      [0, 1, 2],
    );
    core.render();
    const table = core.inspect(25, 20).streamTable!;
    expect(table.columns).toEqual(['list', 'object', 'world', 'view', 'screen']);
    const [a] = table.corners;
    expect(a.vertex).toBe(0);
    expect(Object.keys(a.rows)).toEqual([
      'position',
      'normal',
      'color',
      'screenXY',
      'screenZ',
      'screenInvW',
      'outcodes',
    ]);
    // Corner 0 at screen (10, 10), world (10, 54, 2), view (-22, 22, -8): 8 units from the eye.
    expect(a.rows.position).toEqual([[10, 54, 2], null, null, [-22, 22, -8], [-22, 22, -8]]);
    // In world x y (y up) the corners (10, 54), (50, 52), (20, 14) turn clockwise:
    // (40, -2) x (10, -40) = -1580, so the face normal is -z, in view space too (the
    // camera does not turn). Culling is off.
    expect(a.rows.normal[0]).toEqual([0, 0, -1]);
    expect(a.rows.normal[3]).toEqual([0, 0, -1]);
    // No colour before the view stage lights it.
    expect(a.rows.color.slice(0, 3)).toEqual([null, null, null]);
    expect(a.rows.color[3]).toHaveLength(3);
    expect(a.rows.screenXY).toEqual([null, null, null, null, [2560, 2560]]);
    expect(a.rows.screenZ[4]![0]).toBeCloseTo(7 / 19, 6);
    expect(a.rows.screenInvW[4]).toEqual([1]);
    expect(a.rows.outcodes[4]).toEqual([]);
  });

  it('has a vertex clipping made only after the screen stage, blended from its corners', () => {
    drawNearCut([-1, -1, 0, 1, -1, 2, 0, 2, 10]);
    const story = core.inspect(28, 40); // the scene of the clipping test above: vertex 4 is 0 + 0.4 (2 - 0)
    const made = story.streamTable!.corners[2];
    expect(made.vertex).toBe(4);
    for (const row of Object.values(made.rows)) expect(row.slice(0, 4)).toEqual([null, null, null, null]);
    expect(made.rows.position[4]).toEqual(story.corners![2].view);
    expect(made.rows.screenZ[4]).toEqual([0]); // on the near plane
    expect(made.rows.outcodes[4]).toBeNull();
  });
});

describe('texture lookup', () => {
  // A texel's channels as the sampler reads them: c * (1 / 255), in float.
  const unpacked = (rgb: number[]) => rgb.map((c) => Math.fround(c * Math.fround(1 / 255)));

  // A 4 x 4 texture, texel (i, j) coloured (60 i, 60 j, 100), on a quad that fills the
  // 64 x 64 picture with uv from (0, 0) at the top left to (1, 1): pixel (25, 40) has
  // its centre at uv (25.5 / 64, 40.5 / 64) = (0.3984, 0.6328).
  function texturedQuad(filter: 'nearest' | 'bilinear') {
    setup({ shading: 'textured', cull: false, texture: { filter, wrap: 'clamp' } });
    const texels = new Uint8Array(4 * 4 * 4);
    for (let j = 0; j < 4; j++) for (let i = 0; i < 4; i++) texels.set([60 * i, 60 * j, 100, 255], 4 * (4 * j + i));
    core.setTexture(texels, 4, 4);
    const corners = [
      [0, 0],
      [64, 0],
      [64, 64],
      [0, 64],
    ];
    loadScreenMesh(
      corners,
      [0, 1, 2, 0, 2, 3],
      corners.map(([x, y]) => [x / 64, y / 64]),
    );
    core.render();
    return core.inspect(25, 40).shading!;
  }

  it('names the texel nearest filtering reads: floor(u w), floor(v h) = (1, 2)', () => {
    const s = texturedQuad('nearest');
    expect(s.uv![0]).toBeCloseTo(25.5 / 64, 6);
    expect(s.uv![1]).toBeCloseTo(40.5 / 64, 6);
    expect(s.filter).toBe('nearest');
    expect(s.texels).toEqual([{ texel: [1, 2], weight: 1, rgb: unpacked([60, 120, 100]) }]);
  });

  it('names the four texels bilinear filtering blends, with their weights', () => {
    const s = texturedQuad('bilinear');
    // In texel units the sample sits at (u 4 - 0.5, v 4 - 0.5) = (1.09375, 2.03125).
    const [fx, fy] = [0.09375, 0.03125];
    expect(s.texels!.map((t) => t.texel)).toEqual([
      [1, 2],
      [2, 2],
      [1, 3],
      [2, 3],
    ]);
    const weights = [(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy];
    for (const [k, t] of s.texels!.entries()) expect(t.weight).toBeCloseTo(weights[k], 5);
    expect(s.texels![3].rgb).toEqual(unpacked([120, 180, 100]));
  });
});

describe('refusals', () => {
  it('names a pixel outside the picture, a coordinate that is not a whole number, and a frame not drawn yet', async () => {
    setup();
    core.render();
    expect(() => core.inspect(W, 0)).toThrow(`inspect: pixel (${W}, 0) is outside the ${W}x${H} picture`);
    expect(() => core.inspect(-1, 3)).toThrow('outside');
    expect(() => core.inspect(1.5, 3)).toThrow('inspect: x must be a whole number of pixels, not 1.5');
    expect(() => core.inspect(1, Number.NaN)).toThrow('inspect: y must be a whole number of pixels, not null');
    const fresh = new EaselCore(await loadModule());
    expect(() => fresh.inspect(0, 0)).toThrow('inspect: no frame has been drawn yet');
    core.set({ shading: 'wireframe' });
    core.render();
    expect(() => core.inspect(1, 1)).toThrow('inspect: a wireframe frame draws no triangles');
    core.set({ shading: 'flat' });
  });

  it('tells no story of a frame whose scene has changed since: the texture it read is gone', () => {
    setup();
    core.set({ shading: 'bump' });
    core.render();
    expect(() => core.inspect(W / 2, H / 2)).not.toThrow();
    core.makeTexture('checker'); // a new texture and height map, the frame's freed
    const changed =
      'inspect: the scene changed since the last frame (a model, mesh, object or texture); draw one first';
    expect(() => core.inspect(W / 2, H / 2)).toThrow(changed);
    core.render();
    expect(() => core.inspect(W / 2, H / 2)).not.toThrow();
    core.loadShape('cube');
    expect(() => core.inspect(W / 2, H / 2)).toThrow(changed);
    core.set({ shading: 'flat' });
  });
});
