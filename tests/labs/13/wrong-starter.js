// The starter as handed out: right to the pixel, and slow (a point, three
// arrays and two closures per pixel, accessor calls).
import fs from 'node:fs';

const here = new URL('.', import.meta.url);
const solution = fs.readFileSync(new URL('solution.js', here), 'utf8');
const starter = fs.readFileSync(new URL('../../../web/src/labs/13-performance/starter.js', here), 'utf8');

export const changes = [[solution, starter]];
