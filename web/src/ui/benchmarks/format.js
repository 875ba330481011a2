// How the benchmark's figures are written, in latest.md and in the page alike.
// @ts-check

const counts = new Intl.NumberFormat('en-US');

/**
 * 871414 → "871,414".
 * @param {number} n
 * @returns {string}
 */
export const count = (n) => counts.format(n);

/**
 * Frames per second: three significant figures, at most one decimal.
 * @param {number} n
 * @returns {string}
 */
export const fps = (n) => (n >= 100 ? n.toFixed(0) : n.toFixed(1));

/**
 * Milliseconds: two decimals below 10, one above.
 * @param {number} n
 * @returns {string}
 */
export const ms = (n) => (n >= 10 ? n.toFixed(1) : n.toFixed(2));

/**
 * A share as a percentage, two significant figures below 1%: 0.00012 → "0.012%".
 * @param {number} share
 * @returns {string}
 */
export function percent(share) {
  const p = share * 100;
  return `${p >= 1 ? p.toFixed(1) : +p.toPrecision(2)}%`;
}

/**
 * A mean colour difference (0 to 255).
 * @param {number} n
 * @returns {string}
 */
export const diff = (n) => (n === 0 ? '0' : n >= 1 ? n.toFixed(2) : n.toPrecision(2));

/**
 * PSNR in dB; equal pictures have none (Infinity, or null from JSON).
 * @param {number | null} db
 * @returns {string}
 */
export const psnr = (db) => (db === null || db === Infinity ? '∞' : db.toFixed(1));

/**
 * Bytes in MiB.
 * @param {number} bytes
 * @returns {string}
 */
export const mib = (bytes) => `${(bytes / 2 ** 20).toFixed(0)} MiB`;

/**
 * Bytes in MiB with two decimals, for the smaller sums.
 * @param {number} bytes
 * @returns {string}
 */
export const mib2 = (bytes) => `${(bytes / 2 ** 20).toFixed(2)} MiB`;

/**
 * "gouraud" → "Gouraud".
 * @param {string} word
 * @returns {string}
 */
export const capitalized = (word) => word[0].toUpperCase() + word.slice(1);

/**
 * "Chromium 156 (headless)" from a user agent string; with the full version the
 * browser reported, that instead of 156.
 * @param {string} userAgent
 * @param {string} [version]
 * @returns {string}
 */
export function browserName(userAgent, version) {
  const chrome = /(Headless)?Chrome\/(\d+)/.exec(userAgent);
  if (chrome) return `Chromium ${version ?? chrome[2]}${chrome[1] ? ' (headless)' : ''}`;
  const firefox = /Firefox\/(\d+)/.exec(userAgent);
  if (firefox) return `Firefox ${firefox[1]}`;
  const safari = /Version\/(\d+)[\d.]* Safari/.exec(userAgent);
  return safari ? `Safari ${safari[1]}` : userAgent;
}
