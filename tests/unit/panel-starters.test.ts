// The starter code of the panel's tabs, run as the render thread runs a student's
// stage: on the real module, through the StageFrame, in place of the reference for
// its stage, with the contract check after it. Each must draw what the reference
// draws: the raster starter bit for bit in flat shading, the others within
// float-versus-double rounding (a vertex snapped one 1/256 pixel the other way).
import { beforeAll, describe, expect, it } from 'vitest';
import { EaselCore, STAGES, type StageName } from '../../web/src/engine/core';
import { StageFrame } from '../../web/src/engine/worker/stage-frame';
import { loadModule } from './module';
import { modelBytes } from './model-files';

type Stage = (f: StageFrame) => void;
type Options = { shading: 'flat' | 'gouraud'; zbuffer: boolean; cull: boolean };

let core: EaselCore;
let frame: StageFrame;
const starters = {} as Record<StageName, Stage>;
const helpers: Record<string, (...args: any[]) => any> = {};

beforeAll(async () => {
  core = new EaselCore(await loadModule());
  frame = new StageFrame(core);
  const load = (name: string) => import(`../../web/src/panel/starters/${name}.js`);
  for (const name of STAGES) starters[name] = (await load(name)).default;
  Object.assign(helpers, await load('helpers'));
});

/** One frame with the given stages in place of the reference; returns the pixels. */
function render(own: Partial<Record<StageName, Stage>>, options: Options): Uint8ClampedArray {
  core.beginFrame(0);
  for (const s of STAGES) {
    const stage = own[s];
    if (!stage) {
      core.runStage(s);
      continue;
    }
    frame.refresh(options);
    stage(frame);
    if (core.module._easel_check_stage(STAGES.indexOf(s)) !== 0) {
      core.endFrame();
      throw new Error(core.module.UTF8ToString(core.module._easel_last_error()));
    }
  }
  core.endFrame();
  return core.pixels().rgba;
}

interface Difference {
  covered: number; // pixels the reference covers
  coverage: number; // pixels covered in one picture and background in the other
  differing: number; // pixels whose colour differs at all
  meanColor: number; // mean |difference| per channel over pixels both cover, in 1/255
  maxColor: number;
}

// The background is black and every lit colour has some ambient, so black is "not covered".
function compare(student: Uint8ClampedArray, reference: Uint8ClampedArray): Difference {
  const d: Difference = { covered: 0, coverage: 0, differing: 0, meanColor: 0, maxColor: 0 };
  let both = 0;
  for (let i = 0; i < reference.length; i += 4) {
    const s = (student[i] | student[i + 1] | student[i + 2]) !== 0;
    const r = (reference[i] | reference[i + 1] | reference[i + 2]) !== 0;
    if (r) d.covered++;
    if (s !== r) d.coverage++;
    let pixel = 0;
    for (let k = 0; k < 3; k++) {
      const c = Math.abs(student[i + k] - reference[i + k]);
      if (s && r) d.meanColor += c;
      pixel = Math.max(pixel, c);
    }
    if (pixel) d.differing++;
    if (s && r) {
      both++;
      d.maxColor = Math.max(d.maxColor, pixel);
    }
  }
  d.meanColor /= 3 * Math.max(both, 1);
  return d;
}

interface Scene {
  name: string;
  load: () => void;
  /** The eye, in multiples of the scene's radius. */
  eye: number[];
  /** The near plane's distance from the eye, in the same multiples; fitted when absent. */
  near?: number;
}

const scenes: Scene[] = [
  { name: 'teapot', load: () => core.loadShape('teapot', 6), eye: [0.4, 0.5, 2.6] },
  { name: 'torus', load: () => core.loadShape('torus'), eye: [0.4, 0.5, 2.6] },
  { name: 'bunny', load: () => core.loadModel(modelBytes('bunny')), eye: [0.4, 0.5, 2.6] },
  {
    // Two teapots, one scaled unevenly and turned in object space, the other turned
    // about the scene's origin: the object and world transforms, normals included.
    name: 'two teapots',
    load: () => {
      core.loadShape('teapot', 6);
      const second = core.addObject();
      core.setObjectTransform(0, { scale: [1.6, 0.7, 1], rotate: [20, 35, 0], translate: [-1.2, 0, 0] });
      core.setObjectTransform(second, { scale: [0.8, 0.8, 0.8], translate: [1.5, 0, 0] });
      core.setWorldTransform(second, { rotate: [0, 40, 15], translate: [0, 0.3, 0] });
    },
    eye: [0.3, 0.6, 2.2],
  },
  // A near plane through the middle of the torus: it cuts triangles, and clipping
  // makes vertices.
  { name: 'torus, clipped by the near plane', load: () => core.loadShape('torus'), eye: [0.2, 0.35, 1.4], near: 1.2 },
];

function setScene(scene: Scene, options: Options): void {
  scene.load();
  const b = core.bounds();
  const r = Math.hypot(b[3] - b[0], b[4] - b[1], b[5] - b[2]) / 2;
  const c = [(b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2];
  core.set({
    ...options,
    width: 320,
    height: 240,
    raster: 'halfspace',
    debug: 'none',
    background: [0, 0, 0],
    camera: {
      eye: scene.eye.map((x, k) => c[k] + x * r),
      target: c,
      ...(scene.near ? { near: scene.near * r, far: 6 * r } : {}),
    },
  });
}

const FLAT: Options = { shading: 'flat', zbuffer: true, cull: true };
const GOURAUD: Options = { shading: 'gouraud', zbuffer: true, cull: true };

function measure(scene: Scene, own: Partial<Record<StageName, Stage>>, options: Options): Difference {
  setScene(scene, options);
  const reference = render({}, options);
  const student = render(own, options);
  const d = compare(student, reference);
  expect(d.covered, 'the reference draws something').toBeGreaterThan(3000);
  return d;
}

describe('the raster starter', () => {
  for (const scene of scenes) {
    it(`draws exactly the reference's pixels in flat shading: ${scene.name}`, () => {
      expect(measure(scene, { raster: starters.raster }, FLAT).differing).toBe(0);
    });
    it(`matches the reference in Gouraud shading to one level of a channel: ${scene.name}`, () => {
      const d = measure(scene, { raster: starters.raster }, GOURAUD);
      expect(d.coverage).toBe(0);
      expect(d.maxColor).toBeLessThanOrEqual(1);
    });
  }
  it('draws without a z-buffer in the order given', () => {
    const d = measure(scenes[0], { raster: starters.raster }, { shading: 'flat', zbuffer: false, cull: true });
    expect(d.differing).toBe(0);
  });
});

// Measured on these scenes: no pixel changes coverage, and colours differ on at most
// a few dozen pixels (of ~10,000) by one or two levels, where a lit colour computed
// in doubles here and in floats in C++ rounds to the other byte. The bounds keep
// that, with room for a few more such pixels: coverage differs on under 0.1% of
// the covered pixels, the mean colour by under 0.01 of a level, no pixel by more than 2.
const COVERAGE = 0.001,
  MEAN_COLOR = 0.01,
  MAX_COLOR = 2;

function expectClose(d: Difference): void {
  expect(d.coverage / d.covered).toBeLessThan(COVERAGE);
  expect(d.meanColor).toBeLessThan(MEAN_COLOR);
  expect(d.maxColor).toBeLessThanOrEqual(MAX_COLOR);
}

describe.each(['object', 'world', 'view', 'screen'] as const)('the %s starter', (stage) => {
  for (const scene of scenes) {
    for (const options of [FLAT, GOURAUD]) {
      it(`draws what the reference draws: ${scene.name}, ${options.shading}`, () => {
        expectClose(measure(scene, { [stage]: starters[stage] }, options));
      });
    }
  }
});

describe('the screen starter', () => {
  it('clips at the near plane: the scene with the eye inside it gains vertices', () => {
    const scene = scenes.find((s) => s.name.includes('near plane'))!;
    expect(measure(scene, { screen: starters.screen }, FLAT).differing).toBe(0);
    expect(frame.vertexCount).toBeGreaterThan(frame.listPositions.length / 3);
  });
});

describe('all five starters at once', () => {
  for (const scene of scenes) {
    it(`draw what the reference draws: ${scene.name}`, () => {
      expectClose(measure(scene, { ...starters }, GOURAUD));
    });
  }
  it('draw what the reference draws with culling and the z-buffer off (the painter sorts)', () => {
    expectClose(measure(scenes[0], { ...starters }, { shading: 'flat', zbuffer: false, cull: false }));
  });
});

describe('the helpers starter', () => {
  it('gives the inverse transpose as the normal matrix, up to a positive scale', () => {
    // Scale (2, 4, 8), then a translation: the inverse transpose diag(1/2, 1/4, 1/8),
    // times det = 64.
    const m = [2, 0, 0, 0, 0, 4, 0, 0, 0, 0, 8, 0, 5, 6, 7, 1];
    expect(helpers.normalMatrix(new Array(9), m)).toEqual([32, 0, 0, 0, 16, 0, 0, 0, 8]);
    // A shear (det 1): check N = inverse(M3) transposed through N^T M3 = I.
    const s = [1, 0, 0, 0, 0.5, 1, 0, 0, 0.25, 0.3, 1, 0, 0, 0, 0, 1];
    const n = helpers.normalMatrix(new Array(9), s);
    for (let r = 0; r < 3; r++)
      for (let c = 0; c < 3; c++) {
        let sum = 0;
        for (let k = 0; k < 3; k++) sum += n[3 * r + k] * s[4 * c + k]; // (N^T)[r][k] * M[k][c]
        expect(sum).toBeCloseTo(r === c ? 1 : 0, 12);
      }
    // A mirror keeps normals pointing out: the inverse transpose of diag(-1, 1, 1) is itself.
    expect(
      helpers.normalMatrix(new Array(9), [-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]).map((x: number) => x + 0),
    ).toEqual([-1, 0, 0, 0, 1, 0, 0, 0, 1]);
    // Flattened by a scale of 0 along y: normals all go along y, as in the reference stage.
    expect(
      helpers.normalMatrix(new Array(9), [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]).map((x: number) => x + 0),
    ).toEqual([0, 0, 0, 0, 1, 0, 0, 0, 0]);
  });
  it('lights as the reference does: ambient only from behind, a capped highlight in front', () => {
    const material = { ambient: 0.1, diffuse: 0.8, specular: 0.5, shininess: 8 };
    const lights = [{ kind: 'directional', vector: [0, 0, 1], color: [1, 1, 1] }];
    const albedo = [0.5, 0.5, 0.5];
    expect(helpers.phong([0, 0, 0], [0, 0, -1], [0, 0, -1], albedo, material, lights)).toEqual([0.05, 0.05, 0.05]);
    const lit = helpers.phong([0, 0, 0], [0, 0, -1], [0, 0, 1], albedo, material, lights);
    // Facing the light and the eye: 0.05 + 0.8 * 0.5 + 0.5 = 0.95.
    for (const c of lit) expect(c).toBeCloseTo(0.95, 12);
  });
});
