// Lab 13's frame-time check gives the same grade on every run. A submission is
// made to sit near the limit (the solution's raster stage run several times a
// frame, the count chosen from a first measurement), then graded ten times: every
// verdict that is not "too close to call" must be the same.
import { beforeAll, expect, it } from 'vitest';
import { EaselCore } from '../../web/src/engine/core';
import { ALLOWED_RATIO, medianInterval } from '../../web/src/labs/13-performance/frame-time';
import { solution } from '../labs/submissions';
import { checkLab } from './lab-check-run';
import { loadModule } from './module';

let core: EaselCore;
beforeAll(async () => {
  core = new EaselCore(await loadModule());
});

/** The solution, its raster stage run `times` times a frame on average (a fraction spread evenly over frames). */
function repeated(times: number): string {
  return `${solution(13).replace('export default function raster(frame) {', 'function rasterOnce(frame) {')}
let owed = 0;
export default function raster(frame) {
  owed += ${times};
  for (; owed >= 1; owed--) rasterOnce(frame);
}
`;
}

const frameTime = async (source: string) => (await checkLab(core, 13, source, ['frame-time']))[0];

it('the median interval holds the median and narrows as samples grow', () => {
  const xs = Array.from({ length: 41 }, (_, i) => 2 + ((i * 37) % 41) / 100);
  const [lo, hi] = medianInterval(xs);
  expect(lo).toBeLessThan(2.2);
  expect(hi).toBeGreaterThan(2.2);
  const [lo4, hi4] = medianInterval([...xs, ...xs, ...xs, ...xs]);
  expect(hi4 - lo4).toBeLessThan(hi - lo);
});

it('grades a submission near the limit the same way ten times, or says it is too close to call', async () => {
  // The ratio grows by about the same step with each pass a frame: the limit lies
  // where the line through two and four passes meets it.
  const two = (await frameTime(repeated(2))).numbers.ratio,
    four = (await frameTime(repeated(4))).numbers.ratio;
  const times = 2 + (2 * (ALLOWED_RATIO - two)) / (four - two);
  const runs = [];
  for (let k = 0; k < 10; k++) runs.push(await frameTime(repeated(times)));
  const summary = runs.map(
    (r) =>
      `${r.numbers.ratio.toFixed(2)} [${r.numbers.low.toFixed(2)}, ${r.numbers.high.toFixed(2)}] ${r.numbers.uncertain ? 'too close' : r.pass ? 'pass' : 'fail'}`,
  );
  console.log(
    `lab 13 frame time, raster run ${times.toFixed(2)} times a frame, graded ten times: ${summary.join('; ')}`,
  );
  for (const r of runs) {
    expect(r.numbers.low).toBeLessThanOrEqual(r.numbers.ratio);
    expect(r.numbers.high).toBeGreaterThanOrEqual(r.numbers.ratio);
    if (r.numbers.uncertain) expect(r.detail).toMatch(/^too close to call: [\d.]+ ± [\d.]+ times/);
  }
  const verdicts = new Set(runs.filter((r) => !r.numbers.uncertain).map((r) => r.pass));
  expect(verdicts.size, summary.join('\n')).toBeLessThanOrEqual(1);
}, 120_000);
