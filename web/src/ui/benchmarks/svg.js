// The parts of a plot, as plain SVG text that a file and the page can both show:
// log axes, a frame, a legend. Colours are CSS custom properties with light
// fallbacks, so a file shows dark ink on white and the page sets the properties
// for its own theme. Class names start with "bp-": an SVG's <style> applies to
// the whole page it is put in.
// @ts-check

/**
 * A log axis: its decades, the floor values below it are drawn at, and its ticks.
 * @typedef {object} LogAxis
 * @property {number} min
 * @property {number} max
 * @property {number} floor
 * @property {boolean} clamped Some value was below the floor, and is drawn at it.
 * @property {number[]} ticks
 */

/** A marker's shape. @typedef {'circle' | 'square'} Shape */

/** @type {number} */
export const WIDTH = 640;
/** @type {number} */
export const HEIGHT = 400;
const MARGIN = { left: 66, right: 18, top: 84, bottom: 52 };

const STYLE = `
  .bp-bg { fill: var(--plot-bg, #ffffff); }
  .bp-grid { stroke: var(--plot-grid, #e4e7eb); stroke-width: 1; }
  .bp-axis { stroke: var(--plot-axis, #8a94a2); stroke-width: 1; }
  .bp-text { fill: var(--plot-ink, #1f2630); font: 12px system-ui, -apple-system, 'Segoe UI', Arial, sans-serif; }
  .bp-muted { fill: var(--plot-muted, #5d6673); }
  .bp-title { font-size: 14px; font-weight: 600; }
  .bp-small { font-size: 11px; }
  .bp-point { stroke: var(--plot-bg, #ffffff); stroke-width: 1; }
  .bp-fit { fill: none; stroke-width: 1.6; stroke-dasharray: 5 3; }`;

/** @type {Record<string, string>} */
const ENTITIES = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' };

/**
 * Text made safe for SVG content and attribute values.
 * @param {unknown} text
 * @returns {string}
 */
export function escapeXML(text) {
  return String(text).replace(/[&<>"]/g, (c) => ENTITIES[c]);
}

/** @param {number} v */
const round = (v) => Math.round(v * 10) / 10;

/** A log axis over the values, out to whole decades (with 2 and 5 between
 * decades when it spans fewer than three). Values below `floor` are drawn at it.
 * @param {number[]} values
 * @param {number} [floor]
 * @returns {LogAxis}
 */
export function logAxis(values, floor = 0) {
  const positive = values.map((v) => Math.max(v, floor)).filter((v) => v > 0);
  const clamped = values.some((v) => v < floor);
  const lo = positive.length ? Math.min(...positive) : 1;
  const hi = positive.length ? Math.max(...positive) : 10;
  const from = Math.floor(Math.log10(lo));
  const to = Math.max(from + 1, Math.ceil(Math.log10(hi)));
  /** @type {number[]} */
  const ticks = [];
  for (let e = from; e <= to; e++) {
    ticks.push(10 ** e);
    if (to - from < 3 && e < to) ticks.push(2 * 10 ** e, 5 * 10 ** e);
  }
  return { min: 10 ** from, max: 10 ** to, floor, clamped, ticks };
}

/**
 * Where a value goes along an axis, between pixel positions a and b.
 * @param {LogAxis} axis
 * @param {number} value
 * @param {number} a
 * @param {number} b
 * @returns {number}
 */
export function place(axis, value, a, b) {
  const t =
    (Math.log10(Math.max(value, axis.floor, axis.min)) - Math.log10(axis.min)) /
    (Math.log10(axis.max) - Math.log10(axis.min));
  return round(a + t * (b - a));
}

/** @type {Record<string, string>} */
const SUPERSCRIPT = { '-': '⁻', 0: '⁰', 1: '¹', 2: '²', 3: '³', 4: '⁴', 5: '⁵', 6: '⁶', 7: '⁷', 8: '⁸', 9: '⁹' };

/**
 * 1500 → "1.5k", 2e6 → "2M", 0.01 → "0.01", 1e-5 → "10⁻⁵".
 * @param {number} v
 * @returns {string}
 */
export function tickLabel(v) {
  if (v >= 1e6) return `${+(v / 1e6).toPrecision(3)}M`;
  if (v >= 1e3) return `${+(v / 1e3).toPrecision(3)}k`;
  if (v >= 1e-3) return `${+v.toPrecision(3)}`;
  const e = Math.floor(Math.log10(v) + 1e-9);
  const mantissa = +(v / 10 ** e).toPrecision(3);
  const power = `10${[...String(e)].map((c) => SUPERSCRIPT[c]).join('')}`;
  return mantissa === 1 ? power : `${mantissa}×${power}`;
}

/**
 * The plotting area in pixels, and functions from data to pixels.
 * @param {LogAxis} x
 * @param {LogAxis} y
 * @returns {{
 *   box: { left: number, right: number, top: number, bottom: number },
 *   x(v: number): number,
 *   y(v: number): number,
 * }}
 */
export function frame(x, y) {
  const box = { left: MARGIN.left, right: WIDTH - MARGIN.right, top: MARGIN.top, bottom: HEIGHT - MARGIN.bottom };
  return { box, x: (v) => place(x, v, box.left, box.right), y: (v) => place(y, v, box.bottom, box.top) };
}

/**
 * Grid, ticks and axis titles; where values were drawn at the floor, its tick reads "≤".
 * @param {LogAxis} x
 * @param {LogAxis} y
 * @param {{ xTitle: string, yTitle: string }} titles
 * @returns {string}
 */
export function axes(x, y, { xTitle, yTitle }) {
  const { box, x: px, y: py } = frame(x, y);
  /** @type {string[]} */
  const parts = [];
  for (const t of x.ticks) {
    const at = px(t);
    const label = x.clamped && t <= x.floor ? `≤${tickLabel(t)}` : tickLabel(t);
    parts.push(`<line class="bp-grid" x1="${at}" y1="${box.top}" x2="${at}" y2="${box.bottom}"/>`);
    parts.push(
      `<text class="bp-text bp-muted bp-small" x="${at}" y="${box.bottom + 16}" text-anchor="middle">${escapeXML(label)}</text>`,
    );
  }
  for (const t of y.ticks) {
    const at = py(t);
    parts.push(`<line class="bp-grid" x1="${box.left}" y1="${at}" x2="${box.right}" y2="${at}"/>`);
    parts.push(
      `<text class="bp-text bp-muted bp-small" x="${box.left - 7}" y="${at + 3.5}" text-anchor="end">${tickLabel(t)}</text>`,
    );
  }
  parts.push(
    `<rect class="bp-axis" x="${box.left}" y="${box.top}" width="${box.right - box.left}" height="${box.bottom - box.top}" fill="none"/>`,
  );
  parts.push(
    `<text class="bp-text" x="${(box.left + box.right) / 2}" y="${HEIGHT - 12}" text-anchor="middle">${escapeXML(xTitle)}</text>`,
  );
  const cy = (box.top + box.bottom) / 2;
  parts.push(
    `<text class="bp-text" x="16" y="${cy}" text-anchor="middle" transform="rotate(-90 16 ${cy})">${escapeXML(yTitle)}</text>`,
  );
  return parts.join('\n');
}

/** A marker: a circle, or a square for `shape: 'square'`, with a tooltip and
 * data-* attributes. Plotted points have the class bp-point; legend keys, bp-key.
 * @param {number} cx
 * @param {number} cy
 * @param {string} color
 * @param {Shape} shape
 * @param {{ title?: string, data?: Record<string, string>, className?: string }} [options]
 * @returns {string}
 */
export function marker(cx, cy, color, shape, { title = '', data = {}, className = 'bp-point' } = {}) {
  const attributes = Object.entries(data)
    .map(([k, v]) => ` data-${k}="${escapeXML(v)}"`)
    .join('');
  const tip = title ? `<title>${escapeXML(title)}</title>` : '';
  return shape === 'square'
    ? `<rect class="${className}"${attributes} x="${cx - 4}" y="${cy - 4}" width="8" height="8" fill="${color}">${tip}</rect>`
    : `<circle class="${className}"${attributes} cx="${cx}" cy="${cy}" r="4.5" fill="${color}">${tip}</circle>`;
}

/**
 * Legend entries under the title, left to right, in up to two lines.
 * @param {Array<{ label: string, color: string, shape: Shape }>} items
 * @returns {string}
 */
export function legend(items) {
  /** @type {string[]} */
  const parts = [];
  let x = MARGIN.left;
  let y = 56;
  for (const { label, color, shape } of items) {
    const width = 24 + 6.5 * label.length;
    if (x + width > WIDTH - MARGIN.right) {
      x = MARGIN.left;
      y += 15;
    }
    parts.push(
      marker(x + 5, y - 4, color, shape, { className: 'bp-key' }),
      `<text class="bp-text bp-small" x="${x + 18}" y="${y}">${escapeXML(label)}</text>`,
    );
    x += width + 10;
  }
  return parts.join('\n');
}

/**
 * The whole document: background, title, then the parts.
 * @param {string} title
 * @param {string} subtitle
 * @param {string[]} parts
 * @returns {string}
 */
export function svgDocument(title, subtitle, parts) {
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${WIDTH} ${HEIGHT}" width="${WIDTH}" height="${HEIGHT}" role="img" aria-label="${escapeXML(title)}">
<style>${STYLE}
</style>
<rect class="bp-bg" width="${WIDTH}" height="${HEIGHT}"/>
<text class="bp-text bp-title" x="${MARGIN.left}" y="20">${escapeXML(title)}</text>
<text class="bp-text bp-muted bp-small" x="${MARGIN.left}" y="37">${escapeXML(subtitle)}</text>
${parts.join('\n')}
</svg>
`;
}
