// The stage slots on the real module, as the render loop drives them: a student's
// function in place of a reference stage, the contract check after it, and a stage
// that fails going back to the reference by itself; a stage that imports a lab's
// given module.
import { beforeAll, describe, expect, it } from 'vitest';
import fs from 'node:fs';
import path from 'node:path';
import { EaselCore, STAGES } from '../../web/src/engine/core';
import { StageSlots, type FrameLook, type StageFailure } from '../../web/src/engine/worker/stage-slots';
import type { ModuleLoader } from '../../web/src/engine/student-code';
import { LAB_CHECKS } from '../../web/src/labs/checks';
import { loadModule, root } from './module';

const dataLoader: ModuleLoader = {
  url: (text) => `data:text/javascript;base64,${Buffer.from(text).toString('base64')}`,
  import: (url) => import(/* @vite-ignore */ url),
  revoke: () => {},
};

let core: EaselCore;
beforeAll(async () => {
  core = new EaselCore(await loadModule());
});

const look: FrameLook = { shading: 'flat', zbuffer: true, cull: true };
const RASTER = STAGES.indexOf('raster');

/** One frame through the slots, as the render loop runs it; the failure, if any. */
function frame(slots: StageSlots, options = look): StageFailure | null {
  core.beginFrame(0);
  for (let i = 0; i < STAGES.length; i++) {
    if (!slots.has(i)) {
      core.runStage(STAGES[i]);
      continue;
    }
    const failure = slots.run(core, i, options);
    if (failure) {
      core.endFrame();
      return failure;
    }
  }
  core.endFrame();
  return null;
}

function scene() {
  core.loadShape('teapot', 6);
  // Framed by the model's bounds, as in stage-frame.test.ts.
  const b = core.bounds();
  const r = Math.hypot(b[3] - b[0], b[4] - b[1], b[5] - b[2]) / 2;
  const eye = [0.4, 0.5, 2.6].map((x) => x * r);
  core.set({
    width: 160,
    height: 120,
    shading: 'flat',
    zbuffer: true,
    cull: true,
    raster: 'halfspace',
    debug: 'none',
    background: [0, 0, 0],
    camera: { eye, target: [0, 0, 0] },
  });
}

describe('a student stage in its slot', () => {
  it('runs the half-space raster of the lab to the same pixels as the reference', async () => {
    scene();
    core.render(0);
    const reference = core.pixels().rgba;
    const slots = new StageSlots();
    const source = fs.readFileSync(path.join(root, 'tests/stages/raster-halfspace.js'), 'utf8');
    expect(await slots.load(RASTER, source, '', {}, dataLoader)).toEqual({ ok: true });
    expect(slots.mask).toBe(1 << RASTER);
    for (let n = 0; n < 3; n++) expect(frame(slots)).toBeNull();
    expect(Buffer.compare(Buffer.from(core.pixels().rgba), Buffer.from(reference))).toBe(0);
    let covered = 0;
    for (let i = 0; i < reference.length; i += 4) if (reference[i] | reference[i + 1] | reference[i + 2]) covered++;
    expect(covered).toBeGreaterThan(1000);
    expect(core.stats().allocationsLastFrame).toBe(0);
  });

  it("runs the accessor version of the same stage (the paper's Figure 6 style) to the same pixels", async () => {
    for (const shading of ['flat', 'gouraud'] as const) {
      scene();
      core.set({ shading });
      const pictures: Uint8ClampedArray[] = [];
      for (const file of ['raster-halfspace.js', 'raster-accessors.js']) {
        const slots = new StageSlots();
        await slots.load(RASTER, fs.readFileSync(path.join(root, 'tests/stages', file), 'utf8'), '', {}, dataLoader);
        expect(frame(slots, { ...look, shading })).toBeNull();
        pictures.push(core.pixels().rgba);
      }
      expect(Buffer.compare(Buffer.from(pictures[0]), Buffer.from(pictures[1]))).toBe(0);
    }
  });

  it('goes back to the reference when it throws, with the line of the throw', async () => {
    scene();
    const slots = new StageSlots();
    const source = "let n = 0;\nexport default function raster(f) {\n  if (++n === 3) throw new Error('boom');\n}\n";
    expect(await slots.load(RASTER, source, '', {}, dataLoader)).toEqual({ ok: true });
    expect(frame(slots)).toBeNull();
    expect(frame(slots)).toBeNull();
    expect(frame(slots)).toEqual({ stage: 'raster', kind: 'runtime', error: { message: 'boom', line: 3, column: 24 } });
    expect(slots.has(RASTER)).toBe(false);
    expect(frame(slots)).toBeNull(); // the next frame: all reference
  });

  it('fails the contract check on a NaN position, naming stream and element', async () => {
    scene();
    const slots = new StageSlots();
    await slots.load(
      STAGES.indexOf('world'),
      'export default (f) => { f.positions[3 * 5 + 1] = NaN; };',
      '',
      {},
      dataLoader,
    );
    expect(frame(slots)).toEqual({
      stage: 'world',
      kind: 'contract',
      error: {
        message: 'after the world stage: position[16] is NaN (vertex 5, y); every value must be a finite number',
      },
    });
    expect(slots.mask).toBe(0);
  });

  it('names a pixel written outside the framebuffer', async () => {
    scene();
    const slots = new StageSlots();
    await slots.load(
      RASTER,
      'export default (f) => { f.setPixel(3, f.height, 0xffffffff); f.setPixel(-1, 0, 0); };',
      '',
      {},
      dataLoader,
    );
    const failure = frame(slots);
    expect(failure?.kind).toBe('contract');
    expect(failure?.error.message).toBe(
      'after the raster stage: setPixel(3, 120) is outside the 160x120 framebuffer; x must be a whole number from 0 to 159 and y from 0 to 119',
    );
  });

  it('skips the check when it is off, and keeps the stage', async () => {
    scene();
    const slots = new StageSlots();
    slots.contract = false;
    await slots.load(RASTER, 'export default (f) => { f.setPixel(-1, 0, 0); };', '', {}, dataLoader);
    expect(frame(slots)).toBeNull();
    expect(slots.has(RASTER)).toBe(true);
  });

  it('keeps only the newest of two loads, and none once back on the reference', async () => {
    const slots = new StageSlots();
    const first = slots.load(RASTER, 'export default () => 1;', '', {}, dataLoader);
    const second = slots.load(RASTER, 'export default () => 2;', '', {}, dataLoader);
    slots.clear(RASTER);
    expect(await Promise.all([first, second])).toEqual([{ ok: true }, { ok: true }]);
    expect(slots.has(RASTER)).toBe(false);
    await slots.load(RASTER, 'export default () => 3;', '', {}, dataLoader);
    expect(slots.has(RASTER)).toBe(true);
  });

  it('reports a failed load and leaves the slot as it was', async () => {
    const slots = new StageSlots();
    const r = await slots.load(RASTER, 'export default function (f) {\n  let = = 1;\n}', '', {}, dataLoader);
    expect(r.ok).toBe(false);
    expect(r.ok === false && r.error.line).toBe(2);
    expect(slots.has(RASTER)).toBe(false);
  });
});

describe("a function the student's stage module exports", () => {
  const SCREEN = STAGES.indexOf('screen');
  const source = [
    'export default function screen(f) {}',
    'export function orbit(camera, dx, dy) {',
    "  if (dx < 0) throw new Error('no turning left');",
    '  return { ...camera, eye: camera.eye.map((e) => e + dx) };',
    '}',
    'export const notAFunction = 3;',
  ].join('\n');
  const camera = { eye: [0, 0, 5], target: [0, 0, 0], up: [0, 1, 0] };

  it('is called with the arguments and answers its result', async () => {
    const slots = new StageSlots();
    expect(await slots.load(SCREEN, source, '', {}, dataLoader)).toEqual({ ok: true });
    expect(slots.call(SCREEN, 'orbit', [camera, 2, 0])).toEqual({ ok: true, value: { ...camera, eye: [2, 2, 7] } });
  });

  it('answers where it threw, and the stage stays in its slot', async () => {
    const slots = new StageSlots();
    await slots.load(SCREEN, source, '', {}, dataLoader);
    expect(slots.call(SCREEN, 'orbit', [camera, -1, 0])).toMatchObject({
      ok: false,
      error: { message: 'no turning left', line: 3 },
    });
    expect(slots.has(SCREEN)).toBe(true);
  });

  it('is null for a name that is no function, a stage on the reference, or one put back on it', async () => {
    const slots = new StageSlots();
    expect(slots.call(SCREEN, 'orbit', [camera, 1, 0])).toBeNull();
    await slots.load(SCREEN, source, '', {}, dataLoader);
    expect(slots.call(SCREEN, 'notAFunction', [])).toBeNull();
    expect(slots.call(SCREEN, 'missing', [])).toBeNull();
    slots.clear(SCREEN);
    expect(slots.call(SCREEN, 'orbit', [camera, 1, 0])).toBeNull();
  });
});

describe("a stage that imports a lab's given coverage.js", () => {
  const COVERAGE = LAB_CHECKS.get(10)!.given!;
  const grey = [
    "import { drawTriangles } from './coverage.js';",
    'export default function raster(frame) {',
    '  drawTriangles(frame, () => {}, (frame, l0, l1, l2, out) => out.fill(0.5));',
    '}',
  ].join('\n');

  it("loads and draws, covering exactly the reference's pixels", async () => {
    scene();
    core.set({ background: [255, 0, 255] });
    core.render(0);
    const covered = (rgba: Uint8ClampedArray) =>
      Array.from({ length: rgba.length / 4 }, (_, p) => rgba[4 * p + 1] !== 0);
    const reference = covered(core.pixels().rgba);
    const slots = new StageSlots();
    expect(await slots.load(RASTER, grey, '', COVERAGE, dataLoader)).toEqual({ ok: true });
    expect(frame(slots)).toBeNull();
    const mine = covered(core.colorView(0));
    expect(mine.filter(Boolean).length).toBeGreaterThan(1000);
    expect(mine).toEqual(reference);
  });

  it('is refused in a page that gives none, saying what a stage may import', async () => {
    expect(await new StageSlots().load(RASTER, grey, '', {}, dataLoader)).toMatchObject({
      ok: false,
      error: {
        message: expect.stringContaining("a stage may import only from './helpers.js' (the helpers tab),"),
        line: 1,
      },
    });
  });

  it("locates an error in it at the student's call, naming the given module's line", async () => {
    scene();
    const slots = new StageSlots();
    const wrong = grey.replace('(frame, l0, l1, l2, out) => out.fill(0.5)', '5');
    await slots.load(RASTER, wrong, '', COVERAGE, dataLoader);
    const failure = frame(slots);
    expect(failure?.error).toEqual({
      message: expect.stringMatching(
        /^TypeError: .* is not a function \(in the given coverage\.js, line \d+, called from here\)$/,
      ),
      line: 3,
      column: 3,
    });
  });
});
