// Stages written in JavaScript on the real module, through the StageFrame the
// render worker hands them: a student's half-space raster stage against the
// reference, and the contract check after a stage that breaks the frame.
import { beforeAll, describe, expect, it } from 'vitest';
import { EaselCore, STAGES, type StageName } from '../../web/src/engine/core';
import { StageFrame } from '../../web/src/engine/worker/stage-frame';
import raster from '../stages/raster-halfspace.js';
import { loadModule } from './module';
import { modelBytes } from './model-files';

let core: EaselCore;
let frame: StageFrame;

beforeAll(async () => {
  core = new EaselCore(await loadModule());
  frame = new StageFrame(core);
});

type Stage = (f: StageFrame) => void;

/** One frame with `own` in place of the reference for its stage; returns the pixels. */
function renderWith(stage: StageName, own: Stage, options: { shading: string; zbuffer: boolean; cull: boolean }) {
  core.beginFrame(0);
  for (const s of STAGES) {
    if (s !== stage) {
      core.runStage(s);
      continue;
    }
    frame.refresh(options);
    own(frame);
    core.module._easel_check_stage(STAGES.indexOf(s)) === 0 || (core.endFrame(), fail(core));
  }
  core.endFrame();
  return core.pixels().rgba;
}

function fail(c: EaselCore): never {
  throw new Error(c.module.UTF8ToString(c.module._easel_last_error()));
}

/** Pixels whose colour differs by more than `tolerance` in some channel. */
function differing(a: Uint8ClampedArray, b: Uint8ClampedArray, tolerance = 0): number {
  let n = 0;
  for (let i = 0; i < a.length; i += 4)
    if (
      Math.abs(a[i] - b[i]) > tolerance ||
      Math.abs(a[i + 1] - b[i + 1]) > tolerance ||
      Math.abs(a[i + 2] - b[i + 2]) > tolerance
    )
      n++;
  return n;
}

/** Pixels covered in one picture and background in the other (the background is black here). */
function coverageDiffers(a: Uint8ClampedArray, b: Uint8ClampedArray): number {
  let n = 0;
  for (let i = 0; i < a.length; i += 4)
    if (((a[i] | a[i + 1] | a[i + 2]) === 0) !== ((b[i] | b[i + 1] | b[i + 2]) === 0)) n++;
  return n;
}

describe('a JavaScript raster stage', () => {
  const scenes: [string, () => void][] = [
    ['teapot', () => core.loadShape('teapot', 6)],
    ['torus', () => core.loadShape('torus')],
    ['bunny', () => core.loadModel(modelBytes('bunny'))],
  ];
  for (const [name, load] of scenes) {
    // Coverage and depth order are exact in both, so flat colours agree to the bit.
    // Gouraud colours are blended in doubles here and in floats in C++: a channel
    // may round the other way where the blend lands on a half, never by more.
    for (const shading of ['flat', 'gouraud'] as const) {
      it(`matches the reference: ${name}, ${shading}`, () => {
        load();
        const options = { shading, zbuffer: true, cull: true };
        // Framed by the model's bounds: the loader centres it at the origin.
        const b = core.bounds();
        const r = Math.hypot(b[3] - b[0], b[4] - b[1], b[5] - b[2]) / 2;
        const eye = [0.4, 0.5, 2.6].map((x) => x * r);
        core.set({
          ...options,
          width: 320,
          height: 240,
          raster: 'halfspace',
          debug: 'none',
          background: [0, 0, 0],
          camera: { eye, target: [0, 0, 0] },
        });
        // Stage by stage, as the JavaScript stage's frame runs (drawn whole, object,
        // world and view run as one pass, which rounds differently).
        core.beginFrame(0);
        for (const stage of STAGES) core.runStage(stage);
        core.endFrame();
        const reference = core.pixels().rgba;
        const student = renderWith('raster', raster, options);
        expect(coverageDiffers(student, reference)).toBe(0);
        expect(differing(student, reference, shading === 'flat' ? 0 : 1)).toBe(0);
        expect(differing(reference, new Uint8ClampedArray(reference.length))).toBeGreaterThan(5000);
      });
    }
  }
});

describe('the contract check after a JavaScript stage', () => {
  const setup = () => {
    core.loadShape('cube');
    core.set({
      width: 64,
      height: 48,
      shading: 'flat',
      zbuffer: true,
      cull: true,
      raster: 'halfspace',
      camera: { eye: [2, 2, 3], target: [0, 0, 0] },
    });
  };
  const options = { shading: 'flat', zbuffer: true, cull: true };

  it('names the stream and the element of a NaN position', () => {
    setup();
    expect(() =>
      renderWith(
        'world',
        (f) => {
          f.positions[3 * 5 + 1] = NaN;
        },
        options,
      ),
    ).toThrow('after the world stage: position[16] is NaN (vertex 5, y); every value must be a finite number');
  });

  it('names a drawn triangle index past the last vertex', () => {
    setup();
    const screen: Stage = (f) => {
      f.setDrawCount(1);
      f.drawTris[0] = 0;
      f.drawTris[1] = 1;
      f.drawTris[2] = 1_000_000;
      f.drawIds[0] = 0;
    };
    expect(() => renderWith('screen', screen, options)).toThrow(
      /after the screen stage: drawTris\[2\] = 1000000 is past the last vertex \(the frame has \d+ vertices\)/,
    );
  });

  it('names a visible triangle past the end of the list', () => {
    setup();
    expect(() =>
      renderWith(
        'view',
        (f) => {
          f.setVisibleCount(1);
          f.visible[0] = 12;
        },
        options,
      ),
    ).toThrow('after the view stage: visible[0] = 12 is past the last triangle (the frame has 12 triangles)');
  });

  it('counts one in the singular', () => {
    core.loadMesh({ positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: new Uint32Array([0, 1, 2]) });
    const view: Stage = (f) => {
      f.setVisibleCount(1);
      f.visible[0] = 1;
    };
    expect(() => renderWith('view', view, options)).toThrow(
      'after the view stage: visible[0] = 1 is past the last triangle (the frame has 1 triangle)',
    );
  });

  it('grows the lists a stage asks for, and the frame stays usable', () => {
    setup();
    const screen: Stage = (f) => {
      const v = f.addVertices(3);
      f.setVertex(v, 0, 0, -1);
      f.setDrawCount(1);
      for (let k = 0; k < 3; k++) {
        f.screenXY[2 * (v + k)] = [10, 50, 10][k] * 256;
        f.screenXY[2 * (v + k) + 1] = [10, 10, 40][k] * 256;
        f.screenZ[v + k] = 0.5;
        f.screenInvW[v + k] = 1;
        f.drawTris[k] = v + k;
      }
      f.drawIds[0] = 0;
    };
    core.set({ background: [0, 0, 0] });
    const rgba = renderWith('screen', screen, options);
    const at = (x: number, y: number) => rgba[4 * (y * 64 + x)];
    expect(at(20, 15)).not.toBe(0); // inside the triangle the stage made
    expect(at(45, 35)).toBe(0);
  });
});

describe('the texture on the frame', () => {
  it('is the scene texture, viewed in place, with its sampler and its height map', () => {
    core.loadShape('cube');
    core.makeTexture('bricks', 64);
    core.set({ width: 32, height: 32, shading: 'bump', texture: { filter: 'nearest', wrap: 'clamp' } });
    core.beginFrame(0);
    try {
      frame.refresh({ shading: 'bump', zbuffer: true, cull: true });
      const t = frame.texture!;
      expect([t.width, t.height, t.filter, t.wrap]).toEqual([64, 64, 'nearest', 'clamp']);
      const m = core.module;
      expect(Array.from(t.texels.slice(0, 64))).toEqual(
        Array.from(new Uint32Array(m.HEAPU8.buffer, m._easel_texture_texels(), 64)),
      );
      expect(frame.heightMap.length).toBe(64 * 64);
      expect(frame.heightMap.every((h) => h >= 0 && h <= 1)).toBe(true);
      expect(new Set(frame.heightMap).size).toBeGreaterThan(1); // mortar lower than brick
      // Luminance: the brightest texel is the highest.
      const y = (c: number) => 0.2126 * (c & 0xff) + 0.7152 * ((c >>> 8) & 0xff) + 0.0722 * ((c >>> 16) & 0xff);
      const brightest = t.texels.reduce((best, c, i) => (y(c) > y(t.texels[best]) ? i : best), 0);
      expect(frame.heightMap[brightest]).toBe(Math.max(...frame.heightMap));
    } finally {
      core.endFrame();
    }
    core.set({ texture: { filter: 'bilinear', wrap: 'repeat' } });
  });
});
