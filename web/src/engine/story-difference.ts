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
    if (JSON.stringify(mine) !== JSON.stringify(theirs)) return { path, stage, yours: mine, reference: theirs };
  }
  return null;
}
