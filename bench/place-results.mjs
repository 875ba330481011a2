#!/usr/bin/env node
// Puts the repository's benchmark results (bench/results/) where the demo's
// Benchmarks view reads them (web/public/bench/). scripts/setup.sh runs it: the copy
// is refreshed when the repository's results were measured later than it, so a
// pull that brings new results shows them, and nothing older replaces them.
//
//   node bench/place-results.mjs
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const FILES = ['latest.json', 'speed-error.svg', 'time-triangles.svg'];
const from = path.join(root, 'bench/results');
const to = path.join(root, 'web/public/bench');

/** The date latest.json in `dir` says it was measured, as a number; -Infinity if none. */
function measuredAt(dir) {
  try {
    return Date.parse(JSON.parse(fs.readFileSync(path.join(dir, 'latest.json'), 'utf8')).date) || -Infinity;
  } catch {
    return -Infinity;
  }
}

/** Copies the results when they are newer than the page's copy (or always, with force).
 * Returns whether it copied. */
export function placeResults({ force = false } = {}) {
  if (!FILES.every((f) => fs.existsSync(path.join(from, f)))) return false;
  if (!force && measuredAt(from) <= measuredAt(to)) return false;
  fs.mkdirSync(to, { recursive: true });
  for (const f of FILES) {
    const tmp = path.join(to, `${f}.tmp-${process.pid}`);
    fs.copyFileSync(path.join(from, f), tmp);
    fs.renameSync(tmp, path.join(to, f));
  }
  console.log('bench: the results of bench/results/ are in web/public/bench/ for the Benchmarks view');
  return true;
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) placeResults();
