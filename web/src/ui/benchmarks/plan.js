// What the benchmark measures: which models, in which modes, with which renderers,
// and for how long. The same plans drive `npm run bench` (full or --quick) and the
// Benchmarks view's live run in a visitor's browser.
// @ts-check

/**
 * One model of a plan, and the modes it is measured in.
 * @typedef {object} PlanModel
 * @property {string} model
 * @property {number} [tessellation]
 * @property {string[]} modes
 */

/**
 * @typedef {object} Plan
 * @property {{ budgetMs: number, min: number, max: number, probe: number }} frames
 * @property {string[]} [renderers] Only these renderers (of those the page offers); all when absent.
 * @property {PlanModel[]} models
 */

/** The size of every row's picture.
 * @type {{ width: number, height: number }} */
export const SIZE = { width: 800, height: 600 };

/** The clear colour every row asks for, so that "covered" means "not this colour".
 * @type {number[]} */
export const BACKGROUND = [32, 36, 42];

const MODES = ['wireframe', 'flat', 'gouraud', 'phong'];

/**
 * The teapot at other tessellations (6 is the paper's 2,256 triangles): the
 * teapot's side of "cost against work".
 * @param {number[]} tessellations
 * @returns {PlanModel[]}
 */
const teapots = (tessellations) =>
  tessellations.map((n) => ({ model: `teapot-${n}`, tessellation: n, modes: ['gouraud'] }));

/** @type {Record<'full' | 'quick' | 'tiny', Plan>} */
export const PLANS = {
  // Every mode on the paper's models, Gouraud over the dragon ladder and the teapot
  // tessellations, every renderer throughout: under ten minutes on 2 cores.
  full: {
    frames: { budgetMs: 2000, min: 10, max: 300, probe: 3 },
    models: [
      { model: 'teapot', modes: MODES },
      { model: 'spot', modes: [...MODES, 'textured'] },
      { model: 'bunny', modes: MODES },
      { model: 'dragon-11k', modes: ['gouraud'] },
      { model: 'dragon-48k', modes: ['gouraud'] },
      { model: 'dragon-202k', modes: ['gouraud'] },
      { model: 'dragon', modes: MODES },
      ...teapots([3, 12, 24, 48, 96]),
    ],
  },
  // The same questions on small models, in about a minute: for CI and the page.
  quick: {
    frames: { budgetMs: 600, min: 10, max: 120, probe: 2 },
    models: [
      { model: 'teapot', modes: ['flat', 'gouraud', 'phong'] },
      { model: 'spot', modes: ['gouraud', 'textured'] },
      { model: 'bunny', modes: ['gouraud'] },
      { model: 'dragon-11k', modes: ['gouraud'] },
      { model: 'dragon-48k', modes: ['gouraud'] },
      ...teapots([3, 12, 24]),
    ],
  },
  // Two rows in seconds: enough to see that the view measures and draws.
  tiny: {
    frames: { budgetMs: 0, min: 3, max: 3, probe: 1 },
    renderers: ['easel:halfspace', 'canvas2d'],
    models: [{ model: 'teapot', modes: ['gouraud'] }],
  },
};

/**
 * The renderers outside the pipeline (the page registers them as
 * window.easelBaselines: see app-baseline.ts), and the modes each draws.
 * `webgl2-app` is WebGL2 as an application uses it: Gouraud only.
 * @type {Record<string, string[]>}
 */
export const OUTSIDE_RENDERERS = { 'webgl2-app': ['gouraud'] };

/** The exact variant pinned to one thread, beside it on every core: what the threads buy. */
export const ONE_THREAD = 'easel:halfspace@1';

/**
 * Renderer names for the raster variants: `easel:<variant>` for the pipeline's
 * own, drawn on every thread the page has, and where that is more than one the
 * exact variant on one thread (ONE_THREAD); then the browser's Canvas 2D and WebGL2
 * under their names, then the renderers outside the pipeline that the page offers.
 * @param {string[]} variants
 * @param {string[]} [outside] The names window.easelBaselines holds.
 * @param {number} [threads] How many the page can draw on (easel.availableThreads()).
 * @returns {string[]}
 */
export function rendererNames(variants, outside = [], threads = 1) {
  const browser = ['canvas2d', 'webgl2'];
  return [
    ...variants.filter((v) => !browser.includes(v)).map((v) => `easel:${v}`),
    ...(threads > 1 && variants.includes('halfspace') ? [ONE_THREAD] : []),
    ...browser.filter((v) => variants.includes(v)),
    ...outside.filter((r) => r in OUTSIDE_RENDERERS),
  ];
}

/**
 * Whether a renderer draws a mode: every pipeline renderer draws every mode.
 * @param {string} renderer
 * @param {string} mode
 */
const draws = (renderer, mode) => OUTSIDE_RENDERERS[renderer]?.includes(mode) ?? true;

/**
 * The renderers of these rows, in the order they first appear.
 * @param {Array<{ renderer: string }>} rows
 * @returns {string[]}
 */
export const renderersOf = (rows) => [...new Set(rows.map((r) => r.renderer))];

/**
 * The plan as rows to measure, in order, each loading its model when it is the
 * first of it. Models this deployment lacks are left out and named in `missing`.
 * @param {Plan} plan
 * @param {{ renderers: string[], models: string[] }} available
 * @returns {{ rows: import('./measure.js').RowSpec[], missing: string[] }}
 */
export function planRows(plan, available) {
  const only = plan.renderers;
  const renderers = only ? available.renderers.filter((r) => only.includes(r)) : available.renderers;
  const versusWebgl2 = available.renderers.includes('webgl2');
  const { budgetMs, min, max, probe } = plan.frames;
  /** @type {import('./measure.js').RowSpec[]} */
  const rows = [];
  /** @type {string[]} */
  const missing = [];
  for (const { model, tessellation, modes } of plan.models) {
    if (!available.models.includes(tessellation ? 'teapot' : model)) {
      missing.push(model);
      continue;
    }
    for (const mode of modes) {
      for (const renderer of renderers.filter((r) => draws(r, mode))) {
        rows.push({
          model,
          ...(tessellation ? { tessellation } : {}),
          load: rows.length === 0 || rows[rows.length - 1].model !== model,
          mode,
          renderer,
          ...SIZE,
          background: BACKGROUND,
          budgetMs,
          minFrames: min,
          maxFrames: max,
          probeFrames: probe,
          error: true,
          versusWebgl2,
        });
      }
    }
  }
  return { rows, missing };
}
