// The benchmark's two plots, as SVG text (svg.js draws their parts): speed against
// error, one point per renderer and model, and frame time against triangles over
// the ladders, with the fitted lines of cost against work (fit.js).
// @ts-check
import { LADDER_MODE, costFits, ladderOf } from './fit.js';
import { capitalized, count, diff, fps, ms } from './format.js';
import { SIZE, renderersOf } from './plan.js';
import { axes, escapeXML, frame, legend, logAxis, marker, svgDocument } from './svg.js';

/** @typedef {import('./measure.js').Row} Row */
/** A row measured against the exact reference. @typedef {Row & { error: import('./measure.js').PictureError }} MeasuredRow */
/** @typedef {{ left: number, right: number, top: number, bottom: number }} Box */

/** The mode of the speed-against-error plot: the one every model is measured in.
 * @type {string} */
export const SPEED_ERROR_MODE = 'gouraud';

/** Errors below this are drawn at it: a log axis has no zero. */
const ERROR_FLOOR = 1e-6;

/** @type {Partial<Record<string, string>>} */
const COLORS = {
  'easel:halfspace': '#3d8ef0',
  'easel:dda': '#12a67f',
  canvas2d: '#e8833a',
  webgl2: '#a06fe6',
  'webgl2-app': '#d9536f',
};
const SPARE_COLORS = ['#c49a1c', '#6b7a8f', '#3fb7c9'];
const MUTED = '#8a94a2';

/**
 * A colour for each renderer: fixed for the known ones, spares in order for others.
 * @param {string[]} renderers
 * @returns {Map<string, string>}
 */
export function rendererColors(renderers) {
  let spare = 0;
  return new Map(renderers.map((r) => [r, COLORS[r] ?? SPARE_COLORS[spare++ % SPARE_COLORS.length]]));
}

/**
 * Whether the speed-against-error plot shows a row: in its mode, measured against the
 * reference, and a named model.
 * @param {Row} r
 * @returns {r is MeasuredRow}
 */
const inSpeedError = (r) => r.mode === SPEED_ERROR_MODE && !!r.error && r.tessellation === undefined;

/**
 * The rows the speed-against-error plot shows: one per renderer and named model.
 * @param {Row[]} rows
 * @returns {Row[]}
 */
export function speedErrorRows(rows) {
  return rows.filter(inSpeedError);
}

/**
 * The colour of a renderer in `colors`, which holds every renderer a plot shows.
 * @param {Map<string, string>} colors
 * @param {string} renderer
 * @returns {string}
 */
const colorOf = (colors, renderer) => /** @type {string} */ (colors.get(renderer));

/**
 * A legend entry.
 * @param {string} label
 * @param {string} color
 * @param {import('./svg.js').Shape} shape
 */
const key = (label, color, shape) => ({ label, color, shape });

// Point labels: beside the point, right first, then left, above or below, and
// further out with a leader line, wherever the label stays inside the plot and
// clear of the other labels and points. Where no place is clear the point goes
// unlabelled (its tooltip still names it): a crowded plot stays legible.
const CHAR_WIDTH = 6.5; // at the small font size
const LABEL_SPOTS = [
  { dx: 7, dy: 3.5, anchor: 'start' },
  { dx: -7, dy: 3.5, anchor: 'end' },
  { dx: 6, dy: -6, anchor: 'start' },
  { dx: 6, dy: 13, anchor: 'start' },
  { dx: -6, dy: -6, anchor: 'end' },
  { dx: -6, dy: 13, anchor: 'end' },
  { dx: 14, dy: -16, anchor: 'start', leader: true },
  { dx: 14, dy: 24, anchor: 'start', leader: true },
  { dx: -14, dy: -16, anchor: 'end', leader: true },
  { dx: -14, dy: 24, anchor: 'end', leader: true },
];

/**
 * @param {number} x
 * @param {number} y
 * @param {string} anchor
 * @param {string} text
 * @returns {Box}
 */
function labelBox(x, y, anchor, text) {
  const width = CHAR_WIDTH * text.length;
  const left = anchor === 'start' ? x : anchor === 'end' ? x - width : x - width / 2;
  return { left, right: left + width, top: y - 9, bottom: y + 2 };
}

/**
 * @param {Box} a
 * @param {Box} b
 */
const overlaps = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

/**
 * @param {Array<{ cx: number, cy: number, text: string }>} points
 * @param {Box} box
 * @returns {string[]}
 */
function pointLabels(points, box) {
  const taken = points.map(({ cx, cy }) => ({ left: cx - 5, right: cx + 5, top: cy - 5, bottom: cy + 5 }));
  /** @param {Box} b */
  const inside = (b) =>
    b.left >= box.left + 2 && b.right <= box.right - 2 && b.top >= box.top && b.bottom <= box.bottom;
  return points.flatMap(({ cx, cy, text }) => {
    const spot = LABEL_SPOTS.map(({ dx, dy, anchor, leader }) => ({
      x: cx + dx,
      y: cy + dy,
      anchor,
      leader,
      box: labelBox(cx + dx, cy + dy, anchor, text),
    })).find((s) => inside(s.box) && !taken.some((t) => overlaps(t, s.box)));
    if (!spot) return [];
    taken.push(spot.box);
    const label = `<text class="bp-text bp-muted bp-small" x="${spot.x}" y="${spot.y}" text-anchor="${spot.anchor}">${escapeXML(text)}</text>`;
    if (!spot.leader) return label;
    const toY = spot.y < cy ? spot.box.bottom : spot.box.top;
    return `<line class="bp-axis" x1="${cx + Math.sign(spot.x - cx) * 4}" y1="${cy + Math.sign(toY - cy) * 4}" x2="${spot.x}" y2="${toY}"/>${label}`;
  });
}

/**
 * Frames per second against the mean colour difference from the exact reference.
 * @param {Row[]} rows
 * @returns {string}
 */
export function speedErrorPlot(rows) {
  const shown = rows.filter(inSpeedError);
  const colors = rendererColors(renderersOf(shown));
  const x = logAxis(
    shown.map((r) => r.error.meanDiff),
    ERROR_FLOOR,
  );
  const y = logAxis(shown.map((r) => r.fps));
  const at = frame(x, y);
  const placed = shown.map((r) => ({ row: r, cx: at.x(r.error.meanDiff), cy: at.y(r.fps), text: r.model }));
  const points = placed.map(({ row: r, cx, cy }) => {
    const title = `${r.renderer}, ${r.model}: ${fps(r.fps)} fps, mean difference ${diff(r.error.meanDiff)}`;
    return marker(cx, cy, colorOf(colors, r.renderer), 'circle', {
      title,
      data: { renderer: r.renderer, model: r.model },
    });
  });
  return svgDocument(
    'Speed against error',
    `${capitalized(SPEED_ERROR_MODE)}, z-buffer, ${SIZE.width} × ${SIZE.height}; one point per renderer and model; up and left is better`,
    [
      axes(x, y, {
        xTitle: 'mean colour difference from the exact reference (0–255 per channel, log)',
        yTitle: 'frames per second (log)',
      }),
      legend([...colors].map(([label, color]) => key(label, color, 'circle'))),
      ...points,
      ...pointLabels(placed, at.box),
    ],
  );
}

/**
 * The line y = intercept + slope x as a polyline over the points' span, where y > 0
 * (log axes have no room for the rest).
 * @param {import('./fit.js').CostFit} fit
 * @param {ReturnType<typeof frame>} at
 * @param {string} color
 * @returns {string}
 */
function fitPath(fit, at, color) {
  const lo = fit.points[0].triangles;
  const hi = fit.points[fit.points.length - 1].triangles;
  /** @type {string[]} */
  const coordinates = [];
  for (let i = 0; i <= 48; i++) {
    const t = lo * (hi / lo) ** (i / 48);
    const msAt = fit.interceptMs + (fit.usPerKTriangles / 1e6) * t;
    if (msAt > 0) coordinates.push(`${at.x(t)},${at.y(msAt)}`);
  }
  return `<polyline class="bp-fit" stroke="${color}" points="${coordinates.join(' ')}"><title>${escapeXML(fit.renderer)}, ${fit.ladder}: ${fit.usPerKTriangles.toFixed(1)} µs per 1,000 triangles</title></polyline>`;
}

/**
 * Median frame time against triangles over the ladders, with the fitted lines.
 * @param {Row[]} rows
 * @returns {string}
 */
export function timeTrianglesPlot(rows) {
  const shown = rows.filter((r) => r.mode === LADDER_MODE && ladderOf(r.model));
  const colors = rendererColors(renderersOf(shown));
  const x = logAxis(shown.map((r) => r.triangles));
  const y = logAxis(shown.map((r) => r.medianMs));
  const at = frame(x, y);
  /**
   * @param {string} model
   * @returns {import('./svg.js').Shape}
   */
  const shape = (model) => (ladderOf(model) === 'teapot' ? 'square' : 'circle');
  const points = shown.map((r) => {
    const title = `${r.renderer}, ${r.model}: ${count(r.triangles)} triangles, ${ms(r.medianMs)} ms`;
    return marker(at.x(r.triangles), at.y(r.medianMs), colorOf(colors, r.renderer), shape(r.model), {
      title,
      data: { renderer: r.renderer, model: r.model },
    });
  });
  const lines = costFits(shown).map((fit) => fitPath(fit, at, colorOf(colors, fit.renderer)));
  return svgDocument(
    'Frame time against triangles',
    `${capitalized(LADDER_MODE)}, z-buffer, ${SIZE.width} × ${SIZE.height}; dashed: the least-squares line of each renderer and ladder`,
    [
      axes(x, y, { xTitle: 'triangles (log)', yTitle: 'median frame time, ms (log)' }),
      legend([
        ...[...colors].map(([label, color]) => key(label, color, 'circle')),
        key('dragon ladder', MUTED, 'circle'),
        key('teapot tessellations', MUTED, 'square'),
      ]),
      ...lines,
      ...points,
    ],
  );
}
