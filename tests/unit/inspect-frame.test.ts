// The pixel inspector in the render thread (worker/inspect-frame.ts, RenderLoop.inspect)
// on the real module and render loop: the corners' object- and world-space positions,
// which the frame does not keep, come from the object and world stages run once more;
// and where a stage runs student code, the story carries the same pixel all on the
// reference, and the first value that differs, in pipeline order, with the stage that
// made it (story-difference.ts).
import { beforeAll, describe, expect, it } from 'vitest';
import { tellPixel } from '../../web/src/engine/worker/inspect-frame';
import { RenderLoop } from '../../web/src/engine/worker/render-loop';
import { StageSlots } from '../../web/src/engine/worker/stage-slots';
import { core, init, setup } from './raster-scene';

beforeAll(init);

const MODULES = { stageURL: '', helpersURL: null, givenURLs: {}, shifts: [] };

/** A render loop on the core, with a triangle whose world corners are (20, 20), (40, 20), (20, 40):
 * object = 0.5 p + (10, 10, 0), world = object + (5, 0, 0), and world (x, y) is screen (x, 64 - y). */
function scene(): { loop: RenderLoop; slots: StageSlots } {
  setup({ depth: 'standard' }); // the core's default, which a new loop takes it to have
  core.loadMesh({
    positions: new Float32Array([10, 20, 0, 50, 20, 0, 10, 60, 0]),
    indices: new Uint32Array([0, 1, 2]),
  });
  core.setObjectTransform(0, { scale: [0.5, 0.5, 0.5], translate: [10, 10, 0] });
  core.setWorldTransform(0, { translate: [5, 0, 0] });
  const slots = new StageSlots();
  const loop = new RenderLoop({ postMessage: () => {} }, slots);
  loop.run(false);
  loop.start(core, 'transfer');
  return { loop, slots };
}

/** The student's object stage: 0.5 p + (11, 10, 0), one unit right of the scene's transform. */
const oneUnitRight = (frame: unknown) => {
  const f = frame as { listPositions: Float32Array; positions: Float32Array };
  for (let i = 0; i < f.positions.length; i++) f.positions[i] = 0.5 * f.listPositions[i] + [11, 10, 0][i % 3];
};

describe('the corners before the view stage', () => {
  it("gives each corner's object and world position, as the object and world transforms make them", async () => {
    const { loop } = scene();
    const story = await tellPixel(core, loop, 25, 39);
    expect(story.coverage.winner?.triangle).toBe(0);
    expect(story.corners!.map((c) => c.object)).toEqual([
      [15, 20, 0],
      [35, 20, 0],
      [15, 40, 0],
    ]);
    expect(story.corners!.map((c) => c.world)).toEqual([
      [20, 20, 0],
      [40, 20, 0],
      [20, 40, 0],
    ]);
    // Screen (x, 64 - y) in 24.8 fixed point.
    expect(story.corners!.map((c) => c.screen.fixed)).toEqual([
      [20 * 256, 44 * 256],
      [40 * 256, 44 * 256],
      [20 * 256, 24 * 256],
    ]);
  });

  it("tells a student stage's numbers where one runs: a student's object stage moves the object-space corners", async () => {
    const { loop, slots } = scene();
    slots.set(0, oneUnitRight, MODULES);
    const story = await tellPixel(core, loop, 26, 39);
    expect(story.corners!.map((c) => c.object)).toEqual([
      [16, 20, 0],
      [36, 20, 0],
      [16, 40, 0],
    ]);
    expect(story.corners!.map((c) => c.world)).toEqual([
      [21, 20, 0],
      [41, 20, 0],
      [21, 40, 0],
    ]);
    expect(story.corners![0].screen.fixed).toEqual([21 * 256, 44 * 256]);
  });
});

describe('the stream table', () => {
  it("fills each corner's object and world columns from the stages run once more, as worked out by hand", async () => {
    const { loop } = scene();
    const story = await tellPixel(core, loop, 25, 39);
    const table = story.streamTable!;
    expect(table.student).toEqual([]);
    const [a, b] = table.corners;
    // List (10, 20, 0); object 0.5 p + (10, 10, 0); world + (5, 0, 0); view world - the eye (32, 32, 10).
    expect(a.rows.position).toEqual([
      [10, 20, 0],
      [15, 20, 0],
      [20, 20, 0],
      [-12, -12, -10],
      [-12, -12, -10],
    ]);
    expect(b.rows.position.slice(0, 4)).toEqual([
      [50, 20, 0],
      [35, 20, 0],
      [40, 20, 0],
      [8, -12, -10],
    ]);
    expect(a.rows.screenXY[4]).toEqual([20 * 256, 44 * 256]);
  });

  it("marks the student's stage column, whose entries are the student's", async () => {
    const { loop, slots } = scene();
    slots.set(0, oneUnitRight, MODULES);
    const story = await tellPixel(core, loop, 26, 39);
    expect(story.streamTable!.student).toEqual(['object']);
    expect(story.streamTable!.corners[0].rows.position.slice(1, 3)).toEqual([
      [16, 20, 0],
      [21, 20, 0],
    ]);
    expect(story.reference!.streamTable!.student).toEqual([]);
    expect(story.reference!.streamTable!.corners[0].rows.position[1]).toEqual([15, 20, 0]);
  });
});

describe('yours beside the reference', () => {
  it('tells the reference frame alone when every stage is the reference', async () => {
    const { loop } = scene();
    const story = await tellPixel(core, loop, 26, 39);
    expect(story.reference).toBeUndefined();
    expect(story.firstDifference).toBeUndefined();
  });

  it("names the object stage for a student's object stage one unit off", async () => {
    const { loop, slots } = scene();
    slots.set(0, oneUnitRight, MODULES);
    const story = await tellPixel(core, loop, 26, 39);
    expect(story.reference!.corners![0].object).toEqual([15, 20, 0]);
    expect(story.firstDifference).toEqual({
      path: 'corners.0.object',
      stage: 'object',
      yours: [16, 20, 0],
      reference: [15, 20, 0],
    });
  });

  it("names the raster stage for a student's raster stage that draws nothing: the z-buffer differs first", async () => {
    const { loop, slots } = scene();
    slots.set(4, () => {}, MODULES);
    const story = await tellPixel(core, loop, 26, 39);
    expect(story.depthForm).toBe('standard'); // a student raster stage draws with the standard form, and so does its reference
    expect(story.interpolation!.zbuffer).toBe(1); // cleared, never written
    expect(story.reference!.interpolation!.zbuffer).toBe(story.interpolation!.depth);
    expect(story.firstDifference).toMatchObject({ path: 'interpolation.zbuffer', stage: 'raster', yours: 1 });
  });
});
