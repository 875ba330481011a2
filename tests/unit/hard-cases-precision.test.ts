// Hard cases of precision (issue 4, cases 7, 8, 10, 12): depth order and depth precision,
// far from the origin, degenerate faces in a lit mesh and extreme scales (cases 9
// and 11 are in hard-cases-texture.test.ts); each against the reference renderer,
// for both C++ raster variants. The figures of every case are printed in one
// table at the end. Half-space results are asserted; the DDA's are reported. A
// case the pipeline is known to fail is kept as `it.fails` with the finding named,
// so that its fix shows up here.
import { describe, expect, it } from 'vitest';
import { OrbitControls } from '../../web/src/ui/orbit-controls';
import { core, drawScene, findings, loadView, measure, RASTERS, useHardCases } from './hard-case-kit';

useHardCases();

const u32 = (rgba: Uint8ClampedArray) => new Uint32Array(rgba.buffer, rgba.byteOffset, rgba.length / 4);

// ---- 7: depth order and depth precision -------------------------------------

describe('7. coplanar triangles, and two planes 1e-3 apart at distance 1,000', () => {
  // Under the orthographic camera (24 pixels a unit) vertices at multiples of 1/8
  // land on whole pixels and z = x/4 - y/2 is exact in float: the two triangles lie
  // in one plane exactly, on screen too, so the first drawn must keep their overlap.
  // Under perspective the snapped vertices leave the plane by up to 1/512 pixel, so
  // there the reference decides by what snapping made, and the figures are reported.
  const tri = [[-2, -1.5], [2.25, -1], [0.125, 2]], other = [[-1.75, 1.25], [1.5, -1.625], [2.375, 1.875]];
  const ortho = { eye: [0, 0, 5], target: [0, 0, 0], projection: 'orthographic' as const, orthoHeight: 5, near: 1, far: 10 };
  const coplanar = {
    'ortho, z = 0': { plane: () => 0, camera: ortho, exact: true },
    'ortho, tilted': { plane: (x: number, y: number) => x / 4 - y / 2, camera: ortho, exact: true },
    'perspective, tilted': { plane: (x: number, y: number) => -6 - x / 4 - y / 2, camera: { eye: [0, 0, 0], target: [0, 0, -1], fovY: 50, near: 0.5, far: 50 }, exact: false },
  };
  /** Draws each coplanar pair twice with each variant; returns the half-space depth-order mistakes. */
  function drawCoplanar(record: boolean): number[] {
    const mistakes: number[] = [];
    for (const [name, { plane, camera, exact }] of Object.entries(coplanar)) {
      loadView([...tri, ...other].map(([x, y]) => [x, y, plane(x, y)]), [0, 1, 2, 3, 4, 5]);
      drawScene({ width: 160, height: 120, camera });
      const coverage = core.referenceCoverage(), ids = core.referenceIds();
      const overlap = coverage.filter((c) => c === 2).length;
      expect(overlap).toBeGreaterThan(1000);
      if (exact) expect(ids.every((id, p) => coverage[p] < 2 || id === 0), `${name}: the reference keeps the first`).toBe(true);
      for (const raster of RASTERS) {
        const first = measure(raster, `7 coplanar, ${name}`, `overlap ${overlap} px`);
        const again = measure(raster, `7 coplanar again, ${name}`, `overlap ${overlap} px`);
        if (!record) findings.splice(-2, 2);
        expect(Array.from(u32(again.rgba)), `${raster}: two runs`).toEqual(Array.from(u32(first.rgba)));
        if (raster === 'halfspace' && exact) mistakes.push(first.error.depthOrder);
      }
    }
    return mistakes;
  }

  it('coplanar overlapping triangles: the same picture in every run', () => {
    drawCoplanar(true);
  });

  // Finding: interpolated depth dot(b, z) with float barycentrics that do not sum to
  // exactly 1 makes a constant depth vary by an ulp (raster/halfspace.cpp:94, dda.cpp:92),
  // so the second of two coplanar triangles wins part of their overlap.
  it.fails('coplanar overlapping triangles: the first drawn wins (known finding)', () => {
    expect(drawCoplanar(false)).toEqual([0, 0]);
  });

  // Window depth z_w(d) = (f + n) / (2 (f - n)) - f n / ((f - n) d) + 1/2 at view distance d.
  const near = 0.01, far = 10000, d = 1000;
  const zWindow = (dist: number) => (far + near) / (2 * (far - near)) - (far * near) / ((far - near) * dist) + 0.5;
  const f32 = new Float32Array(1), bits = new Uint32Array(f32.buffer);
  f32[0] = zWindow(d);
  const below = f32[0];
  bits[0] += 1;
  const step = f32[0] - below; // one float32 step of window depth at distance 1,000
  const slope = (far * near) / ((far - near) * d * d); // dz_w / dd

  function planes(nearFirst: boolean) {
    const quad = (z: number, s: number) => [[-s, -s, z], [s, -s, z], [s, s, z], [-s, s, z]];
    const a = quad(-1000.0009765625, 300), b = quad(-1000, 200); // a is 0.98e-3 beyond b (float-exact)
    const [first, second] = nearFirst ? [b, a] : [a, b];
    loadView([...first, ...second], [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7]);
    drawScene({ width: 160, height: 120, camera: { eye: [0, 0, 0], target: [0, 0, -1], fovY: 30, near, far } });
    // The pixels the reference gives to the nearer plane: its whole footprint, whichever is drawn first.
    const nearIds = nearFirst ? [0, 1] : [2, 3];
    return core.referenceIds().filter((id) => nearIds.includes(id)).length;
  }

  it('two planes 1e-3 apart: the reference orders them, and the float32 depth step is printed', () => {
    console.log(`float32 window depth at distance ${d} (near ${near}, far ${far}): z_w = ${zWindow(d)}, one step ${step.toExponential(3)} ` +
                `= ${(step / slope).toFixed(2)} world units of distance; planes 1e-3 apart differ by ${(slope * 1e-3).toExponential(3)} in z_w`);
    expect(step / slope).toBeGreaterThan(1); // float32 cannot tell them apart there
    const won: number[] = [];
    for (const nearFirst of [true, false]) {
      won.push(planes(nearFirst));
      for (const raster of RASTERS) measure(raster, `7 planes 1e-3 apart, ${nearFirst ? 'near' : 'far'} drawn first`, `depth step ${(step / slope).toFixed(2)} units`);
    }
    expect(won[0]).toBeGreaterThan(160 * 120 * 0.4);
    expect(won[1]).toBe(won[0]);
  });

  // Finding: with float32 window depth the step at distance 1,000 is ~6 world units,
  // so the plane drawn first keeps every pixel whichever is nearer.
  it.fails('two planes 1e-3 apart, the far one drawn first: the pipeline shows the near one (known finding)', () => {
    planes(false);
    core.set({ raster: 'halfspace' });
    core.render();
    expect(core.error().depthOrder).toBe(0);
  });
});

// ---- 8: far from the origin --------------------------------------------------

describe('8. an object 10^6 units from the origin, the camera beside it', () => {
  let far8 = { jump: Infinity, error: Infinity };
  /** Pipeline and reference screen positions of the list's vertices, for camera height dz. */
  function positions(dz: number) {
    core.set({ camera: { eye: [1e6 + 2, 1e6 + 1.5, 2.5 + dz], target: [1e6, 1e6, 0], near: 0.5, far: 20 } });
    core.referenceRender();
    core.render();
    const xy = core.screenOutput().xy, ref = core.referenceScreenXY();
    return { mine: Array.from(ref, (_, i) => xy[i] / 256), ref: Array.from(ref) };
  }

  it('keeps vertex positions stable to the pixel under tiny camera moves', () => {
    core.loadShape('sphere', 16);
    core.setWorldTransform(0, { translate: [1e6, 1e6, 0] });
    drawScene({ width: 200, height: 150, cull: true, camera: { eye: [1e6 + 2, 1e6 + 1.5, 2.5], target: [1e6, 1e6, 0], near: 0.5, far: 20 } });
    for (const raster of RASTERS) measure(raster, '8 at 10^6');
    let worstJump = 0, worstError = 0, refMotion = 0;
    let last = positions(0);
    for (let k = 1; k <= 12; k++) {
      const next = positions(k * 2e-5); // each step moves the picture by ~2e-3 pixel
      for (let i = 0; i < next.ref.length; i++) {
        if (Number.isNaN(next.ref[i]) || Number.isNaN(last.ref[i])) continue;
        worstJump = Math.max(worstJump, Math.abs(next.mine[i] - last.mine[i] - (next.ref[i] - last.ref[i])));
        worstError = Math.max(worstError, Math.abs(next.mine[i] - next.ref[i]));
        refMotion = Math.max(refMotion, Math.abs(next.ref[i] - last.ref[i]));
      }
      last = next;
    }
    far8 = { jump: worstJump, error: worstError };
    findings.push({ case: '8 at 10^6: vertex positions', raster: 'any (view stage)',
                    notes: `jump ${worstJump.toFixed(2)} px between frames, ${worstError.toFixed(2)} px off; the reference steps ${refMotion.toFixed(4)} px` });
    expect(refMotion).toBeLessThan(0.02); // the reference moves smoothly
    // Asserted in the case below once the pipeline keeps it; reported here.
  });

  // Finding: the view stage works in float at world coordinates ~1e6, where a
  // float's step is 1/16 of a unit: each vertex lands up to ~1/32 unit off (about
  // 1.5 pixels here) and jumps by as much between frames whose camera barely moved.
  it.fails('vertex positions within a pixel of the reference, and no jump between frames (known finding)', () => {
    expect(far8.jump).toBeLessThan(1);
    expect(far8.error).toBeLessThan(1);
  });
});

// ---- 10: zero-area faces in a lit mesh ------------------------------------------

describe('10. faces of zero area inside a Gouraud mesh', () => {
  /** A 12 x 12 height field with collapsed vertices, repeated indices and a vertex no face has area around. */
  function brokenGrid() {
    const n = 12, points: number[][] = [], indices: number[] = [];
    for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) points.push([i / 4 - 1.5, j / 4 - 1.5, 0.3 * Math.sin(i * 0.7) * Math.cos(j * 0.5)]);
    const v = (i: number, j: number) => j * (n + 1) + i;
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) indices.push(v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j), v(i + 1, j + 1), v(i, j + 1));
    points[v(3, 3)] = [...points[v(4, 3)]];                    // two vertices at one point: their faces have no area
    points[v(7, 8)] = [...points[v(7, 9)]];
    indices.push(v(5, 5), v(5, 5), v(6, 6), v(2, 9), v(2, 9), v(2, 9)); // repeated vertices
    points.push([0.1, 0.2, 0.3]);                              // a vertex used only by zero-area faces
    indices.push(points.length - 1, points.length - 1, v(1, 1), points.length - 1, v(4, 3), v(4, 3));
    return { points, indices };
  }

  it('gives no NaN normal or colour, and the reference picture', () => {
    const { points, indices } = brokenGrid();
    loadView(points, indices);
    core.makeTexture('bricks', 64);
    for (const shading of ['gouraud', 'phong', 'flat', 'textured', 'bump'] as const) {
      drawScene({ width: 160, height: 120, shading, texture: { filter: 'bilinear', wrap: 'repeat' }, camera: { eye: [0.4, -2.2, 2.6], target: [0, 0, 0] } });
      // The streams the view stage leaves for the raster stage hold numbers only.
      core.beginFrame(0);
      for (const stage of ['object', 'world', 'view'] as const) core.runStage(stage);
      const streams = ['normal', 'color'].map((s) => core.stream(s));
      for (const stage of ['screen', 'raster'] as const) core.runStage(stage);
      core.endFrame();
      for (const s of streams) expect(s.every(Number.isFinite), `${shading}: streams`).toBe(true);
      const covered = core.referenceCoverage();
      for (const raster of RASTERS) {
        const { rgba, error } = measure(raster, `10 broken grid, ${shading}`);
        const black = u32(rgba).filter((c, p) => covered[p] && c === 0xff000000).length; // what a NaN turns into
        findings.at(-1)!.notes = `${black} black pixels`;
        if (raster === 'halfspace') {
          expect(black).toBe(0);
          expect(error.maxDiff, shading).toBeLessThanOrEqual(2);
        }
      }
    }
  });
});

// ---- 12: extreme scales ----------------------------------------------------------

describe('12. models scaled by 10^-6 and 10^6', () => {
  it('the page camera fitted to the bounds frames them, and they draw as at scale 1', () => {
    // The demo's orbit camera, off the page: its element is a 160 x 120 box.
    const g = globalThis as Record<string, unknown>;
    g.window ??= { addEventListener() {} };
    g.requestAnimationFrame ??= () => 0;
    const element = { addEventListener() {}, getBoundingClientRect: () => ({ width: 160, height: 120 }) } as unknown as HTMLElement;
    const orbit = new OrbitControls(element);
    core.loadShape('sphere', 24);
    const covered: number[] = [];
    for (const scale of [1, 1e-6, 1e6]) {
      core.setObjectTransform(0, { scale: [scale, scale, scale], translate: [0, 0, 0] });
      const b = core.bounds();
      orbit.fit({ min: b.slice(0, 3), max: b.slice(3, 6) });
      drawScene({ width: 160, height: 120, shading: 'gouraud', cull: true, camera: orbit.camera() });
      for (const raster of RASTERS) {
        const { error } = measure(raster, `12 scale ${scale}`);
        if (raster !== 'halfspace') continue;
        const counts = core.referenceCoverage();
        let n = 0, sx = 0, sy = 0;
        counts.forEach((c, p) => c && (n++, (sx += p % 160), (sy += Math.floor(p / 160))));
        covered.push(n);
        expect(Math.hypot(sx / n - 79.5, sy / n - 59.5), `scale ${scale}: centred`).toBeLessThan(2);
        expect(error.coverage, `scale ${scale}`).toBeLessThan(1e-3);
        expect(error.maxDiff, `scale ${scale}`).toBeLessThanOrEqual(2);
      }
    }
    expect(covered[0]).toBeGreaterThan(3000);
    for (const n of covered) expect(Math.abs(n - covered[0])).toBeLessThan(covered[0] * 0.01);
  });
});
