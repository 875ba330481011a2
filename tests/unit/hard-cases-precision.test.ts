// Hard cases of precision (cases 7, 8, 10, 12; docs/design.md, Correctness and error): depth order and depth precision,
// far from the origin, degenerate faces in a lit mesh and extreme scales (cases 9
// and 11 are in hard-cases-texture.test.ts); each against the reference renderer,
// for both C++ raster variants, judged for each and printed in one table at the end.
// The half-space variant must keep every invariant; a case it is known to break is
// kept as `it.fails` with the finding named, so that its fix shows up here.
import { describe, expect, it } from 'vitest';
import { STAGES } from '../../web/src/engine/core';
import { OrbitControls } from '../../web/src/ui/orbit-controls';
import { brokenGrid, COPLANAR, planesApart } from '../../web/src/labs/hard-case-scenes.js';
import {
  core,
  drawScene,
  eachRaster,
  errorFigures,
  measure,
  type Measured,
  type Raster,
  show,
  useHardCases,
} from './hard-case-kit';

useHardCases('precision');

const u32 = (rgba: Uint8ClampedArray) => new Uint32Array(rgba.buffer, rgba.byteOffset, rgba.length / 4);

// ---- 7: depth order and depth precision -------------------------------------

describe('7. coplanar triangles, and two planes 1e-3 apart at distance 1,000', () => {
  it('coplanar overlapping triangles: the same picture in every run, and on one exact plane the first drawn wins', () => {
    // Depth is interpolated from vertex 0 in double (raster/interpolate.h), so every
    // triangle of an exact plane gives a pixel the same float depth.
    for (const [name, { scene, exact }] of Object.entries(COPLANAR)) {
      show(scene);
      const coverage = core.referenceCoverage(),
        ids = core.referenceIds();
      const overlap = coverage.filter((c) => c === 2).length;
      expect(overlap).toBeGreaterThan(1000);
      if (exact)
        expect(
          ids.every((id, p) => coverage[p] < 2 || id === 0),
          `${name}: the reference keeps the first`,
        ).toBe(true);
      const invariant = exact
        ? 'the same picture in every run, and the triangle drawn first keeps the overlap (no depth-order mistake)'
        : 'the same picture in every run (snapping moved the vertices off one plane: the nearer wins, as the reference decides)';
      const twice = (raster: Raster) => ({ first: measure(raster), again: measure(raster) });
      eachRaster(
        `7 coplanar, ${name}`,
        invariant,
        twice,
        (m) => ({ ...errorFigures(m.first.error), overlap }),
        (m) => {
          expect(Array.from(u32(m.again.rgba)), 'two runs').toEqual(Array.from(u32(m.first.rgba)));
          if (exact) expect(m.first.error.depthOrder).toBe(0);
        },
      );
    }
  });

  // Window depth z_w(d) = (f + n) / (2 (f - n)) - f n / ((f - n) d) + 1/2 at view distance d.
  const near = 0.01,
    far = 10000,
    d = 1000;
  const zWindow = (dist: number) => (far + near) / (2 * (far - near)) - (far * near) / ((far - near) * dist) + 0.5;
  const f32 = new Float32Array(1),
    bits = new Uint32Array(f32.buffer);
  f32[0] = zWindow(d);
  const below = f32[0];
  bits[0] += 1;
  const step = f32[0] - below; // one float32 step of window depth at distance 1,000
  const slope = (far * near) / ((far - near) * d * d); // dz_w / dd

  /** Draws the planes; returns the pixels the reference gives to the nearer one. */
  function planes(nearFirst: boolean) {
    show(planesApart(nearFirst));
    // The nearer plane's triangles: its whole footprint, whichever is drawn first.
    const nearIds = nearFirst ? [0, 1] : [2, 3];
    return core.referenceIds().filter((id) => nearIds.includes(id)).length;
  }

  it('two planes 1e-3 apart: the reference orders them, and the float32 depth step is printed', () => {
    console.log(
      `float32 window depth at distance ${d} (near ${near}, far ${far}): z_w = ${zWindow(d)}, one step ${step.toExponential(3)} ` +
        `= ${(step / slope).toFixed(2)} world units of distance; planes 1e-3 apart differ by ${(slope * 1e-3).toExponential(3)} in z_w`,
    );
    expect(step / slope).toBeGreaterThan(1); // float32 cannot tell them apart there
    const won: number[] = [];
    for (const nearFirst of [true, false]) {
      won.push(planes(nearFirst));
      // The far one drawn first is beyond the standard form (below).
      eachRaster(
        `7 planes 1e-3 apart, ${nearFirst ? 'near' : 'far'} drawn first`,
        'the nearer plane shows wherever both cover (no depth-order mistake)',
        measure,
        (m) => ({ ...errorFigures(m.error), depthStep: `${(step / slope).toFixed(2)} units` }),
        (m) => expect(m.error.depthOrder).toBe(0),
        nearFirst,
      );
    }
    expect(won[0]).toBeGreaterThan(160 * 120 * 0.4);
    expect(won[1]).toBe(won[0]);
    // The demo's form: reversed depth, whichever plane is drawn first.
    planes(false);
    core.set({ depth: 'reversed' });
    try {
      eachRaster(
        '7 planes 1e-3 apart, far drawn first, reversed depth',
        'the nearer plane shows wherever both cover (no depth-order mistake)',
        measure,
        (m) => ({ ...errorFigures(m.error), depthStep: `${reversedStep().toExponential(2)} units` }),
        (m) => expect(m.error.depthOrder).toBe(0),
      );
    } finally {
      core.set({ depth: 'standard' });
    }
  });

  /** One float32 step of reversed window depth at distance d, in world units of distance. */
  function reversedStep(): number {
    const reversed = (dist: number) => (near * far) / ((far - near) * dist) - near / (far - near);
    f32[0] = reversed(d);
    const at = f32[0];
    bits[0] += 1;
    return (f32[0] - at) / ((near * far) / ((far - near) * d * d));
  }

  /** The far plane drawn first, in depth `mode`: the pixels where the far one shows in front. */
  function farFirstMistakes(mode: 'standard' | 'reversed'): number {
    planes(false);
    core.set({ raster: 'halfspace', depth: mode });
    try {
      core.render();
      return core.error().depthOrder;
    } finally {
      core.set({ depth: 'standard' });
    }
  }

  // Standard float32 window depth steps ~6 world units at distance 1,000, so the plane
  // drawn first keeps every pixel whichever is nearer. Reversed depth, n f / ((f - n) d)
  // - n / (f - n), is near 0 there, where floats are dense.
  it('two planes 1e-3 apart, the far one drawn first: standard depth shows the far one, reversed depth the near one', () => {
    console.log(
      `reversed float32 depth at distance ${d}: one step = ${reversedStep().toExponential(2)} world units (standard: ${(step / slope).toFixed(2)})`,
    );
    expect(reversedStep()).toBeLessThan(1e-3);
    expect(farFirstMistakes('standard')).toBeGreaterThan(160 * 120 * 0.4);
    expect(farFirstMistakes('reversed')).toBe(0);
  });
});

// ---- 8: far from the origin --------------------------------------------------

describe('8. an object 10^6 units from the origin, the camera beside it', () => {
  const camera = (dz: number) => ({ eye: [1e6 + 2, 1e6 + 1.5, 2.5 + dz], target: [1e6, 1e6, 0], near: 0.5, far: 20 });
  /** Pipeline and reference screen positions of the list's vertices, for camera height dz. */
  function positions(dz: number) {
    core.set({ camera: camera(dz) });
    core.referenceRender();
    core.render();
    const xy = core.screenOutput().xy,
      ref = core.referenceScreenXY();
    return { mine: Array.from(ref, (_, i) => xy[i] / 256), ref: Array.from(ref) };
  }

  /** A sphere at (10^6, 10^6, 0) seen over 12 camera steps of ~2e-3 pixel each: the
   * worst frame-to-frame jump of a vertex beyond the reference's own motion, the
   * worst distance of a vertex from the reference's, and the reference's largest step. */
  function cameraSteps() {
    core.loadShape('sphere', 16);
    core.setWorldTransform(0, { translate: [1e6, 1e6, 0] });
    drawScene({ width: 200, height: 150, cull: true, camera: camera(0) });
    let jump = 0,
      off = 0,
      referenceStep = 0;
    let last = positions(0);
    for (let k = 1; k <= 12; k++) {
      const next = positions(k * 2e-5);
      for (let i = 0; i < next.ref.length; i++) {
        if (Number.isNaN(next.ref[i]) || Number.isNaN(last.ref[i])) continue;
        jump = Math.max(jump, Math.abs(next.mine[i] - last.mine[i] - (next.ref[i] - last.ref[i])));
        off = Math.max(off, Math.abs(next.mine[i] - next.ref[i]));
        referenceStep = Math.max(referenceStep, Math.abs(next.ref[i] - last.ref[i]));
      }
      last = next;
    }
    return { jump, off, referenceStep };
  }

  it('keeps vertex positions stable to the pixel under tiny camera moves', () => {
    const { jump, off, referenceStep } = cameraSteps();
    expect(referenceStep).toBeLessThan(0.02); // the reference moves smoothly
    // The positions come from the view stage, which both variants share.
    drawScene({ width: 200, height: 150, cull: true, camera: camera(0) });
    const positionFigures = {
      jumpPx: Number(jump.toFixed(2)),
      offPx: Number(off.toFixed(2)),
      referenceStepPx: Number(referenceStep.toFixed(4)),
    };
    eachRaster(
      '8 at 10^6',
      'no jump of a pixel between frames under tiny camera moves',
      measure,
      (m) => ({ ...errorFigures(m.error), ...positionFigures }),
      () => expect(jump).toBeLessThan(1),
    );
  });

  // Drawn whole, the frame runs object, world and view as one pass, with one
  // model-view transform per object composed in double: the world position at 10^6
  // (where a float's step is 1/16 unit) is never rounded to float, and each vertex
  // lands on the reference's to within the 1/256 pixel that snapping keeps.
  it('vertex positions within a pixel of the reference', () => {
    expect(cameraSteps().off).toBeLessThan(0.01);
  });

  // Stage by stage, as when a student's world stage must see world positions, the
  // world stage rounds them to float: up to 1/32 unit, about 1.7 pixels here.
  it('stage by stage, world positions in float put vertices up to 2 pixels off', () => {
    core.loadShape('sphere', 16);
    core.setWorldTransform(0, { translate: [1e6, 1e6, 0] });
    drawScene({ width: 200, height: 150, cull: true, camera: camera(0) });
    core.beginFrame(0);
    for (const stage of STAGES) core.runStage(stage);
    core.endFrame();
    const xy = core.screenOutput().xy;
    const ref = core.referenceScreenXY();
    const off = Math.max(...Array.from(ref, (r, i) => (Number.isNaN(r) ? 0 : Math.abs(xy[i] / 256 - r))));
    expect(off).toBeGreaterThan(0.5);
    expect(off).toBeLessThan(2);
  });
});

// ---- 10: zero-area faces in a lit mesh ------------------------------------------

describe('10. faces of zero area inside a Gouraud mesh', () => {
  it('gives no NaN normal or colour, and the reference picture', () => {
    const scene = brokenGrid();
    core.makeTexture('bricks', 64);
    for (const shading of ['gouraud', 'phong', 'flat', 'textured', 'bump'] as const) {
      show(scene, { shading, texture: { filter: 'bilinear', wrap: 'repeat' } });
      // The streams the view stage leaves for the raster stage hold numbers only.
      core.beginFrame(0);
      for (const stage of ['object', 'world', 'view'] as const) core.runStage(stage);
      const streams = ['normal', 'color'].map((s) => core.stream(s));
      for (const stage of ['screen', 'raster'] as const) core.runStage(stage);
      core.endFrame();
      for (const s of streams) expect(s.every(Number.isFinite), `${shading}: streams`).toBe(true);
      const covered = core.referenceCoverage();
      const black = (m: Measured) => u32(m.rgba).filter((c, p) => covered[p] && c === 0xff000000).length; // what a NaN turns into
      eachRaster(
        `10 broken grid, ${shading}`,
        'no NaN normal or colour (no black pixel); colours within 2 levels of the reference',
        measure,
        (m) => ({ ...errorFigures(m.error), blackPixels: black(m) }),
        (m) => {
          expect(black(m)).toBe(0);
          expect(m.error.maxDiff, shading).toBeLessThanOrEqual(2);
        },
      );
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
    const element = {
      addEventListener() {},
      getBoundingClientRect: () => ({ width: 160, height: 120 }),
    } as unknown as HTMLElement;
    const orbit = new OrbitControls(element);
    core.loadShape('sphere', 24);
    const covered: number[] = [];
    for (const scale of [1, 1e-6, 1e6]) {
      core.setObjectTransform(0, { scale: [scale, scale, scale], translate: [0, 0, 0] });
      const b = core.bounds();
      orbit.fit({ min: b.slice(0, 3), max: b.slice(3, 6) });
      drawScene({ width: 160, height: 120, shading: 'gouraud', cull: true, camera: orbit.camera() });
      let n = 0,
        sx = 0,
        sy = 0;
      core.referenceCoverage().forEach((c, p) => {
        if (!c) return;
        n++;
        sx += p % 160;
        sy += Math.floor(p / 160);
      });
      covered.push(n);
      expect(Math.hypot(sx / n - 79.5, sy / n - 59.5), `scale ${scale}: centred`).toBeLessThan(2);
      eachRaster(
        `12 scale ${scale}`,
        'drawn as the reference draws it: coverage within 1e-3, colours within 2 levels',
        measure,
        (m) => errorFigures(m.error),
        (m) => {
          expect(m.error.coverage, `scale ${scale}`).toBeLessThan(1e-3);
          expect(m.error.maxDiff, `scale ${scale}`).toBeLessThanOrEqual(2);
        },
      );
    }
    expect(covered[0]).toBeGreaterThan(3000);
    for (const n of covered) expect(Math.abs(n - covered[0])).toBeLessThan(covered[0] * 0.01);
  });
});
