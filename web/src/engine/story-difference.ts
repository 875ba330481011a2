// Yours beside the reference: the first value in which a pixel's story in the frame
// as drawn (with the student's stages) differs from its story in the same frame all
// on the reference, in the order the pipeline makes them, with the stage that made it.
import type { StageName } from './core';
import type { Difference, PixelStory } from './pixel-story';

/** The story's values in pipeline order: each one's path (dots between keys) and its stage. */
function pipelineOrder(story: PixelStory): [string, StageName][] {
  const corners = [0, 1, 2];
  const each = (field: string, stage: StageName): [string, StageName][] =>
    corners.map((i) => [`corners.${i}.${field}`, stage]);
  const shading = Object.keys(story.shading ?? {}).filter((k) => k !== 'cornerColors' && k !== 'faceColor');
  // The stream table's column of a stage, corner by corner: the streams the corners do not show (normal, uv, …).
  const table = story.streamTable;
  const column = (stage: StageName): [string, StageName][] =>
    table
      ? table.corners.flatMap((corner, i) =>
          Object.keys(corner.rows).map((name): [string, StageName] => [
            `streamTable.corners.${i}.rows.${name}.${(table.columns as string[]).indexOf(stage)}`,
            stage,
          ]),
        )
      : [];
  return [
    ...each('object', 'object'),
    ...column('object'),
    ...each('world', 'world'),
    ...column('world'),
    ...each('view', 'view'),
    ...column('view'),
    ...corners.map((i): [string, StageName] => [`shading.cornerColors.${i}`, 'view']), // Gouraud lights per vertex
    ['shading.faceColor', 'view'],
    ...each('clip', 'screen'),
    ...each('screen.fixed', 'screen'),
    ...each('screen.depth', 'screen'),
    ...each('screen.invW', 'screen'),
    ...each('outcodes', 'screen'),
    ['clipVertices', 'screen'],
    ...column('screen'),
    ['coverage.candidates', 'raster'],
    ['edges', 'raster'],
    ...['screen', 'perspective', 'depth', 'zbuffer', 'invW'].map((k): [string, StageName] => [
      `interpolation.${k}`,
      'raster',
    ]),
    ...shading.map((k): [string, StageName] => [`shading.${k}`, 'raster']),
    ['pixel', 'raster'],
  ];
}

// A stage in JavaScript works in double and stores float; the reference's works in
// float, and composes object, world and view in one matrix. The same point worked out
// both ways may end a few float steps apart, in the steps of its largest coordinate
// (a small one loses digits when the large ones cancel), which no student wrote:
// numbers within a millionth of the largest of their vector (1e-9 near zero) are the
// same value. Integers (fixed point, edge functions, counts) must be equal: one apart
// is one subpixel.
const RELATIVE = 1e-6;
const ABSOLUTE = 1e-9;

function sameNumber(a: number, b: number, scale: number): boolean {
  if (Number.isInteger(a) && Number.isInteger(b)) return a === b;
  return Math.abs(a - b) <= RELATIVE * scale + ABSOLUTE;
}

const isNumbers = (v: unknown[]): v is number[] => v.every((x) => typeof x === 'number');

/** Whether two of a story's values are the same, numbers to float precision. */
export function sameValue(a: unknown, b: unknown): boolean {
  if (typeof a === 'number' && typeof b === 'number') return sameNumber(a, b, Math.max(Math.abs(a), Math.abs(b)));
  if (Array.isArray(a) && Array.isArray(b)) {
    if (a.length !== b.length) return false;
    if (isNumbers(a) && isNumbers(b)) {
      const scale = Math.max(...a.map(Math.abs), ...b.map(Math.abs));
      return a.every((x, i) => sameNumber(x, b[i], scale));
    }
    return a.every((x, i) => sameValue(x, b[i]));
  }
  if (a && b && typeof a === 'object' && typeof b === 'object' && !Array.isArray(a) && !Array.isArray(b)) {
    const keys = Object.keys(a);
    const other = b as Record<string, unknown>;
    return (
      keys.length === Object.keys(b).length &&
      keys.every((k) => k in other && sameValue((a as Record<string, unknown>)[k], other[k]))
    );
  }
  return a === b;
}

function at(story: PixelStory, path: string): unknown {
  return path.split('.').reduce<unknown>((v, key) => (v as Record<string, unknown> | undefined)?.[key], story);
}

/** The first value that differs, or null when none does. When the two frames' winners
 * are different triangles, their corners cannot be set side by side: the difference is
 * the winner itself, made no later than `firstStudent`, the first stage that ran student code. */
export function firstDifference(yours: PixelStory, reference: PixelStory, firstStudent: StageName): Difference | null {
  const a = yours.coverage.winner,
    b = reference.coverage.winner;
  if (
    a?.triangle !== b?.triangle ||
    JSON.stringify(yours.corners?.map((c) => c.vertex)) !== JSON.stringify(reference.corners?.map((c) => c.vertex))
  )
    return { path: 'coverage.winner', stage: firstStudent, yours: a, reference: b };
  for (const [path, stage] of pipelineOrder(yours)) {
    const mine = at(yours, path),
      theirs = at(reference, path);
    if (!sameValue(mine, theirs)) return { path, stage, yours: mine, reference: theirs };
  }
  return null;
}
