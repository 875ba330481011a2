// The pixel inspector in the render thread. A frame does not keep its object- and
// world-space streams (the stages transform them in place, and the reference's one
// pass never makes them), so the object and world stages run once more on their
// own, as the frame runs them, and every vertex stream is copied after each: the
// corners' object and world positions, and the stream table's object and world
// columns (the module fills the others, inspect.cpp). Then the frame is drawn again
// as it is shown (render-loop.ts, inspect), into a buffer the page does not hold,
// and the module tells the pixel's story from it (core.inspect). Where a stage runs
// a student's code, the same is done once more with every stage on the reference.
// Nothing here runs unless a pixel is inspected.
import { STAGES, STREAMS, type EaselCore, type StageName } from '../core';
import type { PixelStory, StreamTable } from '../pixel-story';
import { firstDifference } from '../story-difference';
import type { RenderLoop } from './render-loop';
import type { FrameLook, StageSlots } from './stage-slots';

const BEFORE_VIEW = [STAGES.indexOf('object'), STAGES.indexOf('world')];

/** Vertex streams by name (position, normal, color, uv, tangent); empty where the frame has none. */
export type VertexStreams = Record<string, Float32Array>;
const VERTEX_STREAMS = STREAMS.filter((name) => name !== 'depth');
const WIDTH: Record<string, number> = { position: 3, normal: 3, color: 3, uv: 2, tangent: 3 };

export interface SpacesBeforeView {
  /** The position stream after the object stage and after the world stage. */
  object: Float32Array;
  world: Float32Array;
  /** Every vertex stream after each, for the stream table; without it, its object and
   * world columns hold positions only. */
  streams?: { object: VertexStreams; world: VertexStreams };
}

/** The vertex streams after the object stage and after the world stage, each run as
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
    const [object, world] = BEFORE_VIEW.map((i): VertexStreams => {
      const failure = !reference && slots.has(i) ? slots.run(core, i, look) : core.runStage(STAGES[i]);
      if (failure) throw new Error(`inspect: your ${failure.stage} stage failed: ${failure.error.message}`);
      return Object.fromEntries(VERTEX_STREAMS.map((name) => [name, core.stream(name)]));
    });
    return { object: object.position, world: world.position, streams: { object, world } };
  } finally {
    core.endFrame();
  }
}

/** Vertex v's entry in stream `name` after `stage`; null where the copy holds none
 * (a vertex clipping made, which the copies predate). */
function entry(spaces: SpacesBeforeView, stage: 'object' | 'world', name: string, v: number): number[] | null {
  const s = name === 'position' ? spaces[stage] : spaces.streams?.[stage][name],
    w = WIDTH[name];
  return s && s.length >= w * (v + 1) ? Array.from(s.subarray(w * v, w * v + w)) : null;
}

/** The stream table's object and world columns, for every vertex stream the list gives
 * the vertex (one it does not, such as a colour not lit yet, holds nothing before the
 * stage that writes it), and its student columns. */
function fillStreamTable(table: StreamTable, spaces: SpacesBeforeView, students: StageName[]): void {
  const list = table.columns.indexOf('list');
  for (const corner of table.corners)
    for (const [name, cells] of Object.entries(corner.rows))
      if (name in WIDTH && cells[list] !== null)
        for (const stage of ['object', 'world'] as const)
          cells[table.columns.indexOf(stage)] = entry(spaces, stage, name, corner.vertex);
  table.student = students.filter((stage) => (table.columns as string[]).includes(stage));
}

/** The story with each corner's object and world position (none for a vertex clipping made),
 * and its stream table whole, the stage columns of `students` marked. */
export function withSpaces(story: PixelStory, spaces: SpacesBeforeView, students: StageName[] = []): PixelStory {
  for (const corner of story.corners ?? []) {
    const at = (stage: 'object' | 'world') =>
      corner.madeByClipping ? null : entry(spaces, stage, 'position', corner.vertex);
    corner.object = at('object');
    corner.world = at('world');
  }
  if (story.streamTable) fillStreamTable(story.streamTable, spaces, students);
  return story;
}

/** The story of pixel (x, y) in the frame shown; where a stage runs a student's code,
 * with the same pixel in the same frame all on the reference beside it, and the first
 * value that differs (story-difference.ts). */
export async function tellPixel(core: EaselCore, loop: RenderLoop, x: number, y: number): Promise<PixelStory> {
  const students = STAGES.filter((_, i) => loop.slots.has(i));
  const story = await storyOf(core, loop, x, y, false, students);
  if (!students.length) return story;
  const reference = await storyOf(core, loop, x, y, true, []);
  return { ...story, reference, firstDifference: firstDifference(story, reference, students[0]) };
}

/** One story: of the frame as it is shown, its stream table marking the stages of
 * `students`, or of the same frame all on the reference. */
function storyOf(
  core: EaselCore,
  loop: RenderLoop,
  x: number,
  y: number,
  reference: boolean,
  students: StageName[],
): Promise<PixelStory> {
  let spaces: SpacesBeforeView;
  return loop.inspect(
    (target) => {
      spaces = spacesBeforeView(core, loop.slots, loop.frameLook, target, reference);
    },
    () => withSpaces(core.inspect(x, y), spaces, students),
    reference,
  );
}
