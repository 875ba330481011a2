// The pixel inspector in the render thread. A frame does not keep its object- and
// world-space positions (the stages transform the position stream in place, and the
// reference's one pass never makes them), so the object and world stages run once
// more on their own, as the frame runs them, and the position stream is copied
// after each. Then the frame is drawn again as it is shown (render-loop.ts,
// inspect), into a buffer the page does not hold, and the module tells the pixel's
// story from it (core.inspect). Where a stage runs a student's code, the same is done
// once more with every stage on the reference. Nothing here runs unless a pixel is
// inspected.
import { STAGES, type EaselCore } from '../core';
import type { PixelStory } from '../pixel-story';
import { firstDifference } from '../story-difference';
import type { RenderLoop } from './render-loop';
import type { FrameLook, StageSlots } from './stage-slots';

const BEFORE_VIEW = [STAGES.indexOf('object'), STAGES.indexOf('world')];

export interface SpacesBeforeView {
  object: Float32Array;
  world: Float32Array;
}

/** The position stream after the object stage and after the world stage, each run as
 * the frame runs it: a student's where a slot holds one (unless `reference`), else the reference. */
export function spacesBeforeView(
  core: EaselCore,
  slots: StageSlots,
  look: FrameLook,
  target: 0 | 1,
  reference = false,
): SpacesBeforeView {
  core.beginFrame(target);
  try {
    const [object, world] = BEFORE_VIEW.map((i) => {
      const failure = !reference && slots.has(i) ? slots.run(core, i, look) : core.runStage(STAGES[i]);
      if (failure) throw new Error(`inspect: your ${failure.stage} stage failed: ${failure.error.message}`);
      return core.stream('position');
    });
    return { object, world };
  } finally {
    core.endFrame();
  }
}

/** The story with each corner's object and world position (none for a vertex clipping made). */
export function withSpaces(story: PixelStory, spaces: SpacesBeforeView): PixelStory {
  for (const corner of story.corners ?? []) {
    const at = (positions: Float32Array) =>
      corner.madeByClipping ? null : Array.from(positions.subarray(3 * corner.vertex, 3 * corner.vertex + 3));
    corner.object = at(spaces.object);
    corner.world = at(spaces.world);
  }
  return story;
}

/** The story of pixel (x, y) in the frame shown; where a stage runs a student's code,
 * with the same pixel in the same frame all on the reference beside it, and the first
 * value that differs (story-difference.ts). */
export async function tellPixel(core: EaselCore, loop: RenderLoop, x: number, y: number): Promise<PixelStory> {
  const students = STAGES.filter((_, i) => loop.slots.has(i));
  const story = await storyOf(core, loop, x, y, false);
  if (!students.length) return story;
  const reference = await storyOf(core, loop, x, y, true);
  return { ...story, reference, firstDifference: firstDifference(story, reference, students[0]) };
}

function storyOf(core: EaselCore, loop: RenderLoop, x: number, y: number, reference: boolean): Promise<PixelStory> {
  let spaces: SpacesBeforeView;
  return loop.inspect(
    (target) => {
      spaces = spacesBeforeView(core, loop.slots, loop.frameLook, target, reference);
    },
    () => withSpaces(core.inspect(x, y), spaces),
    reference,
  );
}
