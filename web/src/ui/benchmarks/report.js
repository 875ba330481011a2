// latest.md: the benchmark's results as Markdown. The paper's Table 1 beside ours,
// speed against error for every renderer, cost against work, memory per scene,
// then the hard cases, raster by raster.
// @ts-check
import { LADDER_MODE, costFits, ladderOf } from './fit.js';
import * as f from './format.js';
import { ONE_THREAD, OUTSIDE_RENDERERS, renderersOf } from './plan.js';
import { SPEED_ERROR_MODE } from './plots.js';

/** @typedef {import('./measure.js').Row} Row */

/**
 * One hard case as bench/hard-cases.mjs reports it: the invariant, whether it held
 * (null: the renderer does not measure what the invariant needs), and the figures
 * behind the verdict (null where JSON could not hold one: an infinite PSNR).
 * @typedef {{
 *   case: string,
 *   raster: string,
 *   invariant: string,
 *   holds: boolean | null,
 *   [figure: string]: number | string | boolean | null,
 * }} HardCase
 */

/**
 * latest.json: the issue's fields, then extras.
 * @typedef {object} BenchResult
 * @property {string} browser The user agent string.
 * @property {string} [browserVersion] The browser's full version, where the benchmark could read it ("156.0.8078.73").
 * @property {number} cores
 * @property {string | null} [commit] The commit measured.
 * @property {boolean | null} [dirty] Whether the tree had uncommitted changes to the commit measured.
 * @property {number} width
 * @property {number} height
 * @property {Row[]} rows
 * @property {boolean} [isolated]
 * @property {string} [date]
 * @property {string} [plan]
 * @property {number} [elapsedS]
 * @property {string[]} [missing] Models the plan names that this deployment does not have.
 * @property {Array<{ what: string, message: string }>} [failures] What could not be measured ("teapot, gouraud, webgl2", "the hard cases"), and why.
 * @property {HardCase[]} [hardCases]
 */

/** The paper's Table 1 (Java on a 2.6 GHz Xeon Mac), and our model for each row.
 * @type {Array<{ name: string, triangles: number, fps: number, model: string, standIn?: string }>} */
export const PAPER_TABLE = [
  { name: 'Teapot', triangles: 2256, fps: 42.7, model: 'teapot' },
  { name: 'X-Wing', triangles: 6124, fps: 36.5, model: 'spot', standIn: 'Spot' },
  { name: 'Bunny', triangles: 69451, fps: 11.3, model: 'bunny' },
  { name: 'Dragon', triangles: 871414, fps: 1.4, model: 'dragon' },
];

/** The mode of our side of Table 1. */
const TABLE_MODE = 'gouraud';

const NONE = '—';

/** What sets some renderers apart, said beside Table 1. */
const RENDERER_NOTES = {
  [ONE_THREAD]:
    '`easel:halfspace@1` is the exact variant with its raster stage on the render thread alone, where `easel:halfspace` draws bands of rows on every core: the same picture, to the bit.',
  webgl2:
    '`webgl2` is the pipeline’s own triangle list drawn on the GPU (SwiftShader in headless Chromium) in place of its stages, its whole picture read back into the pipeline’s frame and presented as any variant’s, every frame: the renderer that slots into the pipeline.',
  'webgl2-app':
    '`webgl2-app` is WebGL2 as an application uses it, where `webgl2` is the pipeline’s triangles on the GPU: the model in static buffers uploaded once, the transforms and Gouraud lighting in the vertex shader, one `drawElements` per object on a canvas of its own, and each frame closed by a one-pixel `readPixels` rather than the whole picture read back and put on the page; Gouraud only (no rows in the other modes), and no depth order (it cannot say which triangle won a pixel).',
};

/**
 * The notes of the renderers in these rows, each on a line of its own after a paragraph's last.
 * @param {Row[]} rows
 */
const rendererNotes = (rows) =>
  renderersOf(rows)
    .flatMap((r) =>
      r in RENDERER_NOTES ? [`\n${RENDERER_NOTES[/** @type {keyof typeof RENDERER_NOTES} */ (r)]}`] : [],
    )
    .join('');
const HALFSPACE = 'easel:halfspace'; // the exact variant: its streams are what the scene needs

/**
 * A Markdown table: a header row, the alignment row, then the rows.
 * @param {string[]} header
 * @param {string[][]} rows
 * @param {Array<'left' | 'right'>} [align]
 * @returns {string}
 */
export function table(header, rows, align = header.map((_, i) => (i ? 'right' : 'left'))) {
  /** @param {string[]} cells */
  const line = (cells) => `| ${cells.map((c) => String(c).replace(/\|/g, '\\|')).join(' | ')} |`;
  return [line(header), line(align.map((a) => (a === 'right' ? '---:' : '---'))), ...rows.map(line)].join('\n');
}

/**
 * The row of a model, mode and renderer, if there is one.
 * @param {Row[]} rows
 * @param {string} model
 * @param {string} mode
 * @param {string} renderer
 */
const find = (rows, model, mode, renderer) =>
  rows.find((r) => r.model === model && r.mode === mode && r.renderer === renderer);

/** @param {BenchResult} result */
function heading(result) {
  const set =
    result.plan === 'full'
      ? 'the full set (`npm run bench`)'
      : `the ${result.plan} set (\`npm run bench -- --${result.plan}\`)`;
  const when = result.date ? `${result.date.slice(0, 10)}, ` : '';
  const took = result.elapsedS ? ` in ${Math.round(result.elapsedS)} s` : '';
  const commit = result.commit
    ? `, commit \`${result.commit.slice(0, 7)}\`${result.dirty ? ' with uncommitted changes' : ''}`
    : '';
  return `# Speed against error

Measured ${when}in ${f.browserName(result.browser, result.browserVersion)} on ${result.cores} cores at ${result.width} × ${result.height}${result.isolated ? ', cross-origin isolated' : ''}${commit}: ${set}, ${result.rows.length} rows${took}.
Frame times are medians (and 95th percentiles) over back-to-back frames after a warm-up, presenting included.
Errors are against the exact reference renderer (\`wasm/src/reference/\`) and, for information, against WebGL2's picture of the same frame:
coverage is the share of pixels covered in one picture and not in the other; colour differences are per channel, 0 to 255; PSNR is ∞ for equal pictures.
The machine is shared, so figures compare within one run.`;
}

/** @param {Row[]} rows */
function paperTable(rows) {
  const renderers = renderersOf(rows);
  const body = PAPER_TABLE.map((p) => {
    const ours = rows.find((r) => r.model === p.model && r.tessellation === undefined);
    const name = p.standIn ? `${p.name} (paper) / ${p.standIn} (here)` : p.name;
    const cells = renderers.map((renderer) => {
      const row = find(rows, p.model, TABLE_MODE, renderer);
      return row ? f.fps(row.fps) : NONE;
    });
    return [name, f.count(p.triangles), ours ? f.count(ours.triangles) : NONE, f.fps(p.fps), ...cells];
  });
  return `## Table 1: the paper's beside ours

Frames per second, and the triangles of each model: the paper's, and those of the model measured here. The paper's: Java on a 2.6 GHz Xeon Mac; ours: ${f.capitalized(TABLE_MODE)} shading with a z-buffer, in this browser (${NONE}: not in this run).${rendererNotes(rows)}

${table(['model', 'triangles (paper)', 'triangles (measured)', 'paper', ...renderers], body)}${againstApp(rows)}`;
}

/**
 * Each renderer's frame rate as a multiple of webgl2-app's, model by model, in Table 1's
 * mode: the ratio to quote. Empty without webgl2-app rows.
 * @param {Row[]} rows
 */
function againstApp(rows) {
  const app = 'webgl2-app';
  const others = renderersOf(rows).filter((r) => r !== app);
  const body = PAPER_TABLE.flatMap((p) => {
    const base = find(rows, p.model, TABLE_MODE, app);
    if (!base) return [];
    const ratio = (/** @type {string} */ renderer) => {
      const row = find(rows, p.model, TABLE_MODE, renderer);
      return row ? `${(row.fps / base.fps).toFixed(2)}×` : NONE;
    };
    return [[p.standIn ?? p.name, f.fps(base.fps), ...others.map(ratio)]];
  });
  if (body.length === 0) return '';
  return `

### Against WebGL2 as an application uses it

Each renderer's frames per second as a multiple of \`webgl2-app\`'s (above 1: faster), ${TABLE_MODE}, in this run.${threadsNote(rows)}

${table(['model', 'webgl2-app fps', ...others], body)}`;
}

/**
 * How many threads the easel rows drew on, said once (lines are drawn on one).
 * @param {Row[]} rows
 */
function threadsNote(rows) {
  const easel = rows.filter((r) => r.renderer.startsWith('easel:') && r.renderer !== ONE_THREAD);
  const counts = new Set(easel.filter((r) => r.mode !== 'wireframe').map((r) => r.threads));
  const [n] = counts;
  if (counts.size !== 1 || !n) return '';
  if (n === 1) return ' Every easel row is drawn on one thread, the render thread.';
  const alone = rows.some((r) => r.renderer === ONE_THREAD) ? `; \`${ONE_THREAD}\` on the render thread alone` : '';
  const lines = easel.some((r) => r.mode === 'wireframe') ? ' (wireframe on one: lines are drawn on one thread)' : '';
  return ` The easel rows are drawn on ${n} threads, the render thread and ${n - 1} more${lines}${alone}.`;
}

/** @param {import('./measure.js').PictureError | null} e */
function errorCells(e) {
  return e ? [f.percent(e.coverage), String(e.maxDiff), f.diff(e.meanDiff), f.psnr(e.psnr)] : [NONE, NONE, NONE, NONE];
}

const SPEED_HEADER = [
  'model',
  'triangles',
  'mode',
  'threads',
  'fps',
  'median ms',
  'p95 ms',
  'coverage',
  'max diff',
  'mean diff',
  'PSNR dB',
  'depth order',
  'vs WebGL2 coverage',
  'vs WebGL2 mean diff',
  'vs WebGL2 PSNR dB',
];

/** @param {Row[]} rows */
function speedAgainstError(rows) {
  const sections = renderersOf(rows).map((renderer) => {
    const body = rows
      .filter((r) => r.renderer === renderer && r.tessellation === undefined)
      .map((r) => [
        r.model,
        f.count(r.triangles),
        r.mode,
        r.threads ? String(r.threads) : NONE,
        f.fps(r.fps),
        f.ms(r.medianMs),
        f.ms(r.p95Ms),
        ...errorCells(r.error),
        r.depthOrder === null ? NONE : f.count(r.depthOrder),
        ...(r.versusWebgl2
          ? [f.percent(r.versusWebgl2.coverage), f.diff(r.versusWebgl2.meanDiff), f.psnr(r.versusWebgl2.psnr)]
          : [NONE, NONE, NONE]),
      ]);
    return `### ${renderer}

${table(
  SPEED_HEADER,
  body,
  SPEED_HEADER.map((_, i) => (i === 0 || i === 2 ? 'left' : 'right')),
)}`;
  });
  return `## Speed against error, renderer by renderer

![Speed against error](speed-error.svg)

The plot shows ${f.capitalized(SPEED_ERROR_MODE)}; the tables every mode. Wireframe has no reference picture: its error is against WebGL2 only.
Depth order counts the pixels where a triangle the reference hides was kept in front (${NONE} where the renderer cannot say which triangle won a pixel).

${sections.join('\n\n')}`;
}

/** @param {Row[]} rows */
function costAgainstWork(rows) {
  const fits = costFits(rows);
  if (!fits.length)
    return `## Cost against work\n\nNot in this run: it needs two or more models of a ladder in ${LADDER_MODE}.`;
  const renderers = renderersOf(fits);
  const ladders = [...new Set(fits.map((fit) => fit.ladder))];
  const slopes = renderers.map((renderer) => [
    renderer,
    ...ladders.flatMap((ladder) => {
      const fit = fits.find((x) => x.renderer === renderer && x.ladder === ladder);
      return fit ? [fit.usPerKTriangles.toFixed(1), f.ms(fit.interceptMs)] : [NONE, NONE];
    }),
  ]);
  const ladderRows = rows.filter((r) => r.mode === LADDER_MODE && ladderOf(r.model));
  /** @param {string} model */
  const rank = (model) => {
    const ladder = ladderOf(model);
    return ladder === null ? -1 : ladders.indexOf(ladder);
  };
  /**
   * By ladder, then by triangles.
   * @param {[string, number]} a
   * @param {[string, number]} b
   */
  const byLadder = (a, b) => rank(a[0]) - rank(b[0]) || a[1] - b[1];
  const models = [...new Map(ladderRows.map((r) => [r.model, r.triangles])).entries()].sort(byLadder);
  const times = models.map(([model, triangles]) => [
    model,
    f.count(triangles),
    ...renderers.map((renderer) => {
      const row = find(ladderRows, model, LADDER_MODE, renderer);
      return row ? f.ms(row.medianMs) : NONE;
    }),
  ]);
  return `## Cost against work

![Frame time against triangles](time-triangles.svg)

Median frame time against triangles, ${f.capitalized(LADDER_MODE)} with a z-buffer, over the dragon ladder (decimated to the whole) and the teapot's tessellations (teapot-N: N × N quads a patch; the teapot is 6).
The slope of the least-squares line is the cost of a thousand more triangles; the intercept, roughly, the cost of the frame itself.

${table(['renderer', ...ladders.flatMap((l) => [`${l}: µs per 1k triangles`, `${l}: intercept ms`])], slopes)}

${table(['model', 'triangles', ...renderers.map((r) => `${r} ms`)], times)}`;
}

/** @param {Row[]} all */
function memory(all) {
  const rows = all.filter((r) => !(r.renderer in OUTSIDE_RENDERERS)); // those have a module of their own
  const models = [...new Set(rows.map((r) => r.model))].map((model) => {
    const mine = rows.filter((r) => r.model === model);
    const heaps = mine.map((r) => r.heapBytes);
    return [model, f.count(mine[0].triangles), f.mib(Math.min(...heaps)), f.mib(Math.max(...heaps))];
  });
  const streams = new Map();
  for (const r of rows) {
    const key = `${r.mode}|${r.streams.join(', ')}`;
    const group = streams.get(key) ?? {
      mode: r.mode,
      streams: r.streams.join(', '),
      renderers: new Set(),
      models: new Set(),
      bytes: new Map(),
    };
    if (r.streamBytes !== undefined && r.renderer === HALFSPACE) group.bytes.set(r.model, r.streamBytes);
    group.renderers.add(r.renderer);
    group.models.add(r.model);
    streams.set(key, group);
  }
  const streamRows = [...streams.values()].map((g) => [
    g.mode,
    g.streams,
    [...g.renderers].join(', '),
    [...g.models].join(', '),
  ]);
  const sizes = [...streams.values()].flatMap((g) =>
    [...g.bytes].map(([model, bytes]) => [model, g.mode, g.streams, f.mib2(bytes)]),
  );
  return `## Memory per scene

The module's memory (\`easel.stats().heapBytes\`), which grows and never shrinks: each model is measured in a fresh page, so the first figure is the scene's own (the module starts at 64 MiB), the second what it reached with the exact reference's pictures.
The renderers outside the pipeline (${Object.keys(OUTSIDE_RENDERERS).join(', ')}) draw from a module of their own and are left out.
Then the streams the pipeline allocated, which depend on the mode and the renderer, and what they hold for the ${HALFSPACE} rows (\`stats().streamBytes\`: the triangle list, the frame's streams and the framebuffers).

${table(['model', 'triangles', 'heap, the scene', 'heap, with the reference'], models)}

${table(['mode', 'streams', 'renderers', 'models'], streamRows, ['left', 'left', 'left', 'left'])}

${table(['model', 'mode', 'streams', 'bytes'], sizes, ['left', 'left', 'left', 'right'])}`;
}

/**
 * A hard case's figures, "name value; ...". An infinite PSNR is null once through JSON.
 * @param {HardCase} hardCase
 */
function figures(hardCase) {
  /**
   * @param {string} key
   * @param {number | string | boolean | null} value
   */
  const infinite = (key, value) => value === Infinity || (value === null && key === 'psnr');
  /**
   * @param {string} key
   * @param {number | string | boolean | null} value
   */
  const written = (key, value) =>
    infinite(key, value) ? '∞' : value === null ? NONE : typeof value === 'number' ? +value.toPrecision(4) : value;
  return Object.entries(hardCase)
    .filter(([key]) => !['case', 'raster', 'invariant', 'holds'].includes(key))
    .map(([key, value]) => `${key} ${written(key, value)}`)
    .join('; ');
}

/**
 * A case's result: it holds, it fails, or the renderer does not measure what it needs.
 * @param {boolean | null} holds
 */
const verdictWord = (holds) => (holds === null ? 'not measured' : holds ? 'holds' : '**fails**');

/** @param {HardCase[] | undefined} cases */
function hardCases(cases) {
  if (!cases?.length) return '## Hard cases\n\nNot in this run.';
  const rasters = [...new Set(cases.map((c) => c.raster))];
  const sections = rasters.map((raster) => {
    const mine = cases.filter((c) => c.raster === raster);
    const held = mine.filter((c) => c.holds === true).length;
    const unmeasured = mine.filter((c) => c.holds === null).length;
    const body = mine.map((c) => [c.case, c.invariant, verdictWord(c.holds), figures(c)]);
    return `### ${raster}: ${held} of ${mine.length} hold${unmeasured ? `, ${unmeasured} not measured` : ''}

${table(['case', 'invariant', 'result', 'figures'], body, ['left', 'left', 'left', 'left'])}`;
  });
  return `## Hard cases, raster by raster

Each case is a scene with the invariant it must keep (a case that fails is a finding). A case is not measured where the renderer cannot show what its invariant needs: overdraw counts, or which triangle won a pixel.

${sections.join('\n\n')}`;
}

/** @param {BenchResult} result */
function notMeasured(result) {
  const lines = [
    ...(result.missing ?? []).map((model) => `- ${model}: not in this deployment`),
    ...(result.failures ?? []).map((x) => `- ${x.what}: ${x.message}`),
  ];
  return lines.length ? `## Not measured\n\n${lines.join('\n')}` : '';
}

/**
 * The whole report.
 * @param {BenchResult} result
 * @returns {string}
 */
export function markdownReport(result) {
  const rows = result.rows;
  return `${[
    heading(result),
    paperTable(rows),
    speedAgainstError(rows),
    costAgainstWork(rows),
    memory(rows),
    hardCases(result.hardCases),
    notMeasured(result),
  ]
    .filter(Boolean)
    .join('\n\n')}\n`;
}
