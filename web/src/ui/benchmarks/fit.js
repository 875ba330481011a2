// Cost against work: how a renderer's frame time grows with the triangles it is
// given, as the slope of a least-squares line through (triangles, frame time) over a
// ladder of one model at growing triangle counts.
// @ts-check
import { renderersOf } from './plan.js';

/**
 * The fit of one renderer over one ladder.
 * @typedef {object} CostFit
 * @property {string} renderer
 * @property {string} ladder
 * @property {number} usPerKTriangles The fitted slope: microseconds of frame time per thousand triangles.
 * @property {number} interceptMs
 * @property {Array<{ model: string, triangles: number, ms: number }>} points
 */

/** The ladders: the dragon decimated and whole, and the teapot tessellated.
 * @type {string[]} */
export const LADDERS = ['dragon', 'teapot'];

/** The mode the ladders are measured in.
 * @type {string} */
export const LADDER_MODE = 'gouraud';

/**
 * Which ladder a model is on ('dragon-48k' is the dragon's, 'teapot-12' the teapot's), or null.
 * @param {string} model
 * @returns {string | null}
 */
export function ladderOf(model) {
  return LADDERS.find((ladder) => model === ladder || model.startsWith(`${ladder}-`)) ?? null;
}

/**
 * The least-squares line y = intercept + slope x through the points; null for fewer
 * than two distinct x.
 * @param {Array<[number, number]>} points
 * @returns {{ slope: number, intercept: number } | null}
 */
export function fitLine(points) {
  const n = points.length;
  if (n < 2) return null;
  const mx = points.reduce((s, [x]) => s + x, 0) / n;
  const my = points.reduce((s, [, y]) => s + y, 0) / n;
  let sxx = 0,
    sxy = 0;
  for (const [x, y] of points) {
    sxx += (x - mx) * (x - mx);
    sxy += (x - mx) * (y - my);
  }
  if (sxx === 0) return null;
  const slope = sxy / sxx;
  return { slope, intercept: my - slope * mx };
}

/**
 * One fit per renderer and ladder, over the ladder's rows in LADDER_MODE: the
 * slope in microseconds per thousand triangles (ms per triangle × 10^6) and the
 * intercept in ms, with the points it went through.
 * @param {import('./measure.js').Row[]} rows
 * @returns {CostFit[]}
 */
export function costFits(rows) {
  /** @type {CostFit[]} */
  const fits = [];
  for (const renderer of renderersOf(rows)) {
    for (const ladder of LADDERS) {
      const points = rows
        .filter((r) => r.renderer === renderer && r.mode === LADDER_MODE && ladderOf(r.model) === ladder)
        .map((r) => ({ model: r.model, triangles: r.triangles, ms: r.medianMs }))
        .sort((a, b) => a.triangles - b.triangles);
      const line = fitLine(points.map((p) => [p.triangles, p.ms]));
      if (line) fits.push({ renderer, ladder, usPerKTriangles: line.slope * 1e6, interceptMs: line.intercept, points });
    }
  }
  return fits;
}
