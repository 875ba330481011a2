// The pixel inspector in the render thread (worker/inspect-frame.ts, RenderLoop.inspect)
// on the real module: the corners' object- and world-space positions, which the
// frame does not keep, come from the object and world stages run once more, and the
// frame drawn again for the story is the one shown.
import { beforeAll, expect, it } from 'vitest';
import type { PixelStory } from '../../web/src/engine/pixel-story';
import { spacesBeforeView, type SpacesBeforeView, withSpaces } from '../../web/src/engine/worker/inspect-frame';
import { RenderLoop } from '../../web/src/engine/worker/render-loop';
import { StageSlots } from '../../web/src/engine/worker/stage-slots';
import { core, init, setup } from './raster-scene';

beforeAll(init);

it("gives each corner's object and world position, as the object and world transforms make them", async () => {
  setup();
  // World (x, y) is screen (x, 64 - y). Object = 0.5 p + (10, 10, 0), world = object + (5, 0, 0).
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
  let spaces: SpacesBeforeView;
  const story: PixelStory = await loop.inspect(
    (target) => {
      spaces = spacesBeforeView(core, slots, loop.frameLook, target);
    },
    () => withSpaces(core.inspect(25, 39), spaces),
  );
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
  setup();
  core.loadMesh({
    positions: new Float32Array([10, 20, 0, 50, 20, 0, 10, 60, 0]),
    indices: new Uint32Array([0, 1, 2]),
  });
  core.setWorldTransform(0, { translate: [5, 0, 0] });
  const slots = new StageSlots();
  const loop = new RenderLoop({ postMessage: () => {} }, slots);
  loop.run(false);
  loop.start(core, 'transfer');
  // The student's object stage: 0.5 p + (11, 10, 0), one unit right of the transform above.
  const object = (frame: unknown) => {
    const f = frame as { listPositions: Float32Array; positions: Float32Array };
    for (let i = 0; i < f.positions.length; i++) f.positions[i] = 0.5 * f.listPositions[i] + [11, 10, 0][i % 3];
  };
  slots.set(0, object, { stageURL: '', helpersURL: null, givenURLs: {}, shifts: [] });
  let spaces: SpacesBeforeView;
  const story = await loop.inspect(
    (target) => {
      spaces = spacesBeforeView(core, slots, loop.frameLook, target);
    },
    () => withSpaces(core.inspect(26, 39), spaces),
  );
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
