// Student code cannot break the page: a property-based test. fast-check writes
// stage bodies (actions on the frame, then an ending: student-bodies.ts) for every
// swappable stage. Each body is source text, loaded through the real loader
// (StageSlots.load and student-code.ts: parsed, checked for imports and imported as
// the render thread does it; in Node the modules come from data: URLs rather than
// Blob URLs) and run by the real render loop on the real module (render-thread.ts).
// confine.ts, which the render thread runs before any of that, is left out: it
// would confine this thread, Vitest's own.
// For every body:
// 1. the frame is drawn, or rejected naming the stage and, for a fault in the data,
//    the stream and the element the check must name first (contract-model.ts, on
//    what the same module wrote into copies of the streams: StandInFrame);
// 2. the pipeline keeps running: the next frames, on the reference, are the frame
//    drawn before the body, bit for bit;
// 3. no depth buffer holds NaN after any frame, drawn or rejected (the colour
//    buffer is RGBA8 integers, which cannot);
// 4. the source is unchanged: the string handed in, and the text the engine made
//    the module from (all it keeps of it; an error's line and column are found in
//    that module). The editor's own copy is the panel's, out of a unit test's reach.
// EASEL_PROPERTY_SEED=<n> runs other bodies; the seed is printed with the counts.
import fc from 'fast-check';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { EaselCore, STAGES, type StageName } from '../../web/src/engine/core';
import type { ModuleLoader } from '../../web/src/engine/student-code';
import { StageFrame } from '../../web/src/engine/worker/stage-frame';
import type { StageFailure } from '../../web/src/engine/worker/stage-slots';
import { type CheckedStreams, type Fault, firstChange, firstFault, type ListStreams, needsOf } from './contract-model';
import { loadModule } from './module';
import { type Heard, RenderThread } from './render-thread';
import {
  type Body,
  body,
  ENDINGS,
  type Field,
  type Snapshot,
  StandInFrame,
  snapshot,
  sourceOf,
  thrownByEnding,
  throwAt,
} from './student-bodies';

const SEED = Number(process.env.EASEL_PROPERTY_SEED ?? 20_261_222);
const LOOKS = ['flat', 'gouraud', 'bump'] as const;
type Look = (typeof LOOKS)[number];
const RUNS = 700; // per stage and look: 5 x 3 x 700 = 10,500 bodies

const dataURL = (text: string) => `data:text/javascript;base64,${Buffer.from(text).toString('base64')}`;
/** The loader the slots are given: data: URLs, and the text of every module made. */
const made: string[] = [];
const loader: ModuleLoader = {
  url: (text) => (made.push(text), dataURL(text)),
  import: (url) => import(/* @vite-ignore */ url),
  revoke: () => {},
};

const NOT_ASYNC = 'a stage must do all its work before it returns, so it cannot be async or await anything';
// The triangle list's fields, and its streams by the names the check gives them.
const LIST: [Field, string][] = [
  ['listPositions', 'listPosition'],
  ['listNormals', 'listNormal'],
  ['indices', 'listIndex'],
  ['listColors', 'listColor'],
  ['listUVs', 'listUV'],
];

/** What a body must come to. */
type Expected =
  { kind: 'drawn' } | { kind: 'runtime'; message: string; cause: string } | { kind: 'contract'; fault: Fault };

let core: EaselCore;
let thread: RenderThread;
const counts = {
  seed: SEED,
  bodies: Object.fromEntries(STAGES.map((s) => [s, 0])) as Record<StageName, number>,
  drawn: 0,
  rejected: 0,
  rejections: { runtime: {} as Record<string, number>, contract: {} as Record<string, number> },
};

/** The teapot at tessellation 3 (552 triangles) on 40 x 30 pixels, lit, with a texture for bump. */
function scene(): void {
  core.loadShape('teapot', 3);
  core.makeTexture('bricks', 16);
  const b = core.bounds();
  const r = Math.hypot(b[3] - b[0], b[4] - b[1], b[5] - b[2]) / 2;
  core.set({
    width: 40,
    height: 30,
    zbuffer: true,
    cull: true,
    raster: 'halfspace',
    background: [0, 0, 0],
    camera: { eye: [0.4 * r, 0.5 * r, 2.6 * r], target: [0, 0, 0] },
  });
}

beforeAll(async () => {
  core = new EaselCore(await loadModule());
  scene();
  thread = new RenderThread(core);
});

/** The streams as they will be when `stage` starts in the next frame: the stages
 * before it on the reference, the later ones' streams as the last frame left them. */
function streamsAt(stage: number, look: Look): Snapshot {
  const frame = new StageFrame(core);
  core.beginFrame(0);
  try {
    for (let i = 0; i < stage; i++) core.runStage(STAGES[i]);
    frame.refresh({ shading: look, zbuffer: true, cull: true });
    return snapshot(frame);
  } finally {
    core.endFrame();
  }
}

function checked(f: StandInFrame): CheckedStreams {
  const s = f.streams;
  return {
    position: s.positions as Float32Array,
    normal: s.normals as Float32Array,
    color: s.colors as Float32Array,
    uv: s.uvs as Float32Array,
    tangent: s.tangents as Float32Array,
    faceColor: s.faceColors as Float32Array,
    visible: s.visible as Uint32Array,
    screenXY: s.screenXY as Int32Array,
    screenZ: s.screenZ as Float32Array,
    screenInvW: s.screenInvW as Float32Array,
    drawTris: s.drawTris as Uint32Array,
    drawIds: s.drawIds as Uint32Array,
    depth: s.depth as Float32Array | null,
  };
}

/** An Error's message as the panel shows it: its type named unless it is a plain Error. */
function shown(error: Error): string {
  return `${error.name === 'Error' ? '' : `${error.name}: `}${error.message}`;
}

/** Runs the body's module on copies of the streams: what the engine must make of it. */
async function expected(stage: StageName, look: Look, b: Body, start: Snapshot): Promise<Expected> {
  const { default: run } = await import(/* @vite-ignore */ dataURL(sourceOf(b)));
  const f = new StandInFrame(start);
  let result: unknown;
  try {
    result = run(f);
  } catch (error) {
    if (!thrownByEnding(error))
      return { kind: 'runtime', message: shown(error as Error), cause: 'a frame method threw' };
    return { kind: 'runtime', message: ENDINGS[b.ending].thrown!, cause: b.ending };
  }
  if (result instanceof Promise) {
    result.catch(() => {});
    return { kind: 'runtime', message: `the ${stage} stage returned a Promise: ${NOT_ASYNC}`, cause: b.ending };
  }
  const list: ListStreams = LIST.map(([field, stream]) => [stream, start[field]!, f.streams[field]!]);
  const [V, T] = [start.listPositions.length / 3, start.indices.length / 3];
  const needs = needsOf(look, start.listColors.length > 0);
  const fault = firstChange(list) ?? firstFault(stage, checked(f), V, T, needs);
  return fault ? { kind: 'contract', fault } : { kind: 'drawn' };
}

/** Property 1: the frame as the loop reported it, against what the body must come to. */
function expectOutcome(stage: StageName, b: Body, want: Expected, first: Heard): void {
  if (first.type === 'error') throw new Error(`the render loop stopped: ${first.message}`);
  if (want.kind === 'drawn') {
    const shownAs = first.type === 'stage-error' ? first.failure : first; // a rejection, with its message
    expect(shownAs).toMatchObject({ type: 'frame', student: true });
    counts.drawn++;
    return;
  }
  expect(first.type).toBe('stage-error');
  const failure = (first as { failure: StageFailure }).failure;
  expect([failure.stage, failure.kind]).toEqual([stage, want.kind]);
  counts.rejected++;
  if (want.kind === 'runtime') {
    expect(failure.error.message).toBe(want.message);
    if (want.cause === 'throws an Error') expect(failure.error).toMatchObject(throwAt(b));
    tally('runtime', want.cause);
    return;
  }
  const { stream, index } = want.fault;
  const named = index === undefined ? `${stream} has ` : `${stream}[${index}] `;
  expect(failure.error.message.startsWith(`after the ${stage} stage: ${named}`), failure.error.message).toBe(true);
  tally('contract', index === undefined ? `${stream} (its length)` : stream);
}

function tally(kind: 'runtime' | 'contract', what: string): void {
  counts.rejections[kind][what] = (counts.rejections[kind][what] ?? 0) + 1;
}

/** Property 2: every frame after the body's, on the reference, is the reference picture. */
function expectReference(frames: Heard[], reference: Uint8ClampedArray): void {
  for (const heard of frames) {
    expect(heard).toMatchObject({ type: 'frame', student: false });
    expect(Buffer.from((heard as { pixels: Uint8ClampedArray }).pixels).equals(Buffer.from(reference))).toBe(true);
  }
}

/** One body through the four properties: loaded in its stage's slot, a frame, then
 * the slot back on the reference and another frame. */
async function trial(stage: number, look: Look, b: Body, reference: Uint8ClampedArray): Promise<void> {
  const name = STAGES[stage];
  const source = sourceOf(b);
  const handedIn = source.slice();
  made.length = 0;
  expect(await thread.slots.load(stage, source, '', {}, loader)).toEqual({ ok: true });
  const want = await expected(name, look, b, streamsAt(stage, look));
  const bad = await thread.frame();
  thread.slots.clear(stage);
  const frames = [...bad, ...(await thread.frame())];
  for (const heard of frames) expect(heard.nanAt, `NaN in the depth buffer after a ${heard.type}`).toBe(-1);
  expectOutcome(name, b, want, bad[0]);
  expectReference(frames.slice(1), reference);
  expect([source, made]).toEqual([handedIn, [handedIn]]);
}

/** The reference picture of a look, drawn with no student stage. */
async function referenceOf(look: Look): Promise<Uint8ClampedArray> {
  thread.shade(look);
  const [frame] = await thread.frame();
  return (frame as { pixels: Uint8ClampedArray }).pixels;
}

async function property(stage: number, look: Look, seed: number): Promise<void> {
  const reference = await referenceOf(look);
  const bodies = fc.asyncProperty(body(STAGES[stage]), async (b) => {
    counts.bodies[STAGES[stage]]++;
    try {
      await trial(stage, look, b, reference);
    } catch (error) {
      scene(); // a failure may have broken the scene: the next body (fast-check shrinking) starts clean
      thread.shade(look);
      throw error;
    }
  });
  await fc.assert(bodies, { seed, numRuns: RUNS });
}

describe('student code cannot break the page', () => {
  afterAll(() => console.log(`student-property: ${JSON.stringify(counts, null, 2)}`));
  STAGES.forEach((stage, i) => {
    LOOKS.forEach((look, j) => {
      it(`${stage} stage, ${look} shading`, () => property(i, look, SEED + 3 * i + j));
    });
  });
});

// Counterexamples fast-check found, each a bug fixed since; kept as they were found.
describe('bodies that broke the page once', () => {
  const STAGE = Object.fromEntries(STAGES.map((s, i) => [s, i])) as Record<StageName, number>;
  const nothing: Body = { actions: [], ending: 'falls off the end' };
  const cases: [StageName, Look, Body, string][] = [
    [
      'object',
      'flat',
      { actions: [], ending: 'throws an object with no prototype' },
      'its message was made with String(), which threw: the render loop stopped',
    ],
    [
      'world',
      'flat',
      { actions: [{ write: 'depth', index: { at: 0 }, value: NaN }], ending: 'falls off the end' },
      'only the raster stage had its depth buffer checked: the frame was drawn with NaN depths',
    ],
    [
      'screen',
      'gouraud',
      { actions: [{ write: 'indices', index: { at: 0 }, value: -442531 }], ending: 'falls off the end' },
      'the triangle list was written for good: every later frame failed, on the reference too',
    ],
    [
      'raster',
      'bump',
      { actions: [{ resize: 'setDrawCount', count: { fixed: 0.5 } }], ending: 'falls off the end' },
      'a resize to no elements threw the last error of the module, whatever it was',
    ],
    [
      'raster',
      'flat',
      { actions: [], ending: 'returns a rejected promise' },
      'the frame was drawn, and the rejection went unhandled',
    ],
    [
      'raster',
      'gouraud',
      { actions: [{ write: 'depth', index: { at: 0.5 }, value: NaN }], ending: 'falls off the end' },
      'a rejected frame kept the NaN it was rejected for in its depth buffer',
    ],
  ];
  for (const [stage, look, b, why] of cases) {
    it(`${stage}, ${look}: ${fc.stringify(b)} (${why})`, async () => {
      await trial(STAGE[stage], look, b, await referenceOf(look));
    });
  }

  it("a culled triangle's face colour, written once, does not fail a later view stage", async () => {
    const reference = await referenceOf('flat');
    const start = streamsAt(STAGE.view, 'flat');
    const visible = new Set(start.visible);
    const culled = [...Array(start.indices.length / 3).keys()].find((t) => !visible.has(t))!;
    const write: Body = {
      actions: [{ write: 'faceColors', index: { fixed: 3 * culled }, value: Infinity }],
      ending: 'falls off the end',
    };
    await trial(STAGE.view, 'flat', write, reference); // drawn: no later stage reads it
    await trial(STAGE.view, 'flat', nothing, reference); // it was rejected for the value left behind
  });

  it('a stage that puts something else in a frame field leaves the next stage a whole frame', async () => {
    const reference = await referenceOf('flat');
    const replaces =
      'export default function stage(f) {\n  f.positions = null;\n  f.indices = [];\n  f.color = null;\n}\n';
    await thread.slots.load(STAGE.world, replaces, '', {}, loader);
    await thread.frame();
    await trial(STAGE.world, 'flat', nothing, reference);
    await trial(STAGE.raster, 'flat', nothing, reference);
  });

  it('names a face colour by its triangle and channel', async () => {
    await referenceOf('flat');
    const t = streamsAt(STAGE.view, 'flat').visible[0];
    const b: Body = {
      actions: [{ write: 'faceColors', index: { fixed: 3 * t + 1 }, value: NaN }],
      ending: nothing.ending,
    };
    await thread.slots.load(STAGE.view, sourceOf(b), '', {}, loader);
    const [heard] = await thread.frame();
    expect(heard).toMatchObject({
      type: 'stage-error',
      failure: {
        error: {
          message: `after the view stage: faceColor[${3 * t + 1}] is NaN (triangle ${t}, g); every value must be a finite number`,
        },
      },
    });
  });
});
