// Lab 13's timed check: how many times the reference's frame time a frame with
// the student's raster stage takes, with its uncertainty, so that the same
// submission gets the same grade on every run.
//
// Three things make one frame's time a poor measure: the timer's step (0.1 ms
// in a page that is not cross-origin isolated, 11-17% of a 0.5-0.9 ms frame),
// a change in the machine's speed during the check, and the odd frame that a
// garbage collection or another process lengthens. So frames are timed in
// batches long enough for the timer's step to vanish, the student's batch and
// the reference's in turns (ABBA, so that a steady drift falls on both alike),
// and the ratio is the median of the pairs' ratios, which a few slow batches do
// not move. Its 95% confidence interval comes from the order statistics of those
// ratios, which assume nothing about their distribution. Pairs are added until
// the interval lies on one side of the limit, clear of it by the run-to-run
// margin, or the time budget is spent; a ratio whose interval does not is too
// close to call, and counts as a pass: the machine cannot tell it from the limit.
import { show, type Finding } from '../lab-check';
import type { LabRunner } from '../lab-runner';

export const ALLOWED_RATIO = 2.5;
// Frames of each before timing, the JIT compiling the stage in the first few; a
// stage so slow that one frame outlasts WARM_UP_MS is warmed by that frame alone.
const WARM_UP = 3,
  WARM_UP_MS = 300;
// A reference batch lasts at least this long: a thousand timer steps of 5 us, or
// fifty of 0.1 ms, so a step is at most 2% of a batch.
const BATCH_MS = 5;
// Nine pairs at least, so that the interval is not decided by the fastest and the
// slowest pair alone; five suffice for a ratio whose whole interval lies beyond
// twice the limit or under half of it (the interval of five is their least and
// greatest ratio, which holds the median 94% of the time). A very slow stage's
// batch is cut to fewer frames, down to one, so that five pairs fit in the budget.
const MIN_PAIRS = 9,
  FEW_PAIRS = 5,
  FAR = 2,
  MAX_PAIRS = 80,
  BUDGET_MS = 2500;
// The interval is this run's; another run on the same machine may find the ratio
// some percent off (another process, another JIT decision), the more so the
// busier the machine. A verdict is given only when the interval clears the limit
// by that margin either way: 5%, or the pairs' own interquartile spread, relative
// to their median, where that is wider.
export const RUN_TO_RUN = 0.05;

/** One frame's stages, object to raster, timed: not the copy of the frame the runner makes after them. */
function timeFrame(runner: LabRunner, student: boolean): number {
  const start = performance.now();
  let end = start;
  runner.run(student, 'raster', { after: 'raster', edit: () => (end = performance.now()) });
  return end - start;
}

function timeBatch(runner: LabRunner, student: boolean, frames: number): number {
  let total = 0;
  for (let k = 0; k < frames; k++) total += timeFrame(runner, student);
  return total / frames;
}

function sorted(xs: number[]): number[] {
  return [...xs].sort((a, b) => a - b);
}

function median(xs: number[]): number {
  const s = sorted(xs),
    m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/**
 * A 95% confidence interval for the median of n samples from any continuous
 * distribution: the order statistics of ranks n/2 -+ 1.96 sqrt(n)/2 (the normal
 * approximation to the binomial count of samples below the median).
 */
export function medianInterval(xs: number[]): [number, number] {
  const s = sorted(xs),
    n = s.length,
    half = 0.98 * Math.sqrt(n);
  const lo = Math.max(0, Math.floor(n / 2 - half)),
    hi = Math.min(n - 1, Math.ceil(n / 2 + half) - 1);
  return [s[lo], s[hi]];
}

export interface Timing {
  /** Median frame times, in ms. */
  yours: number;
  reference: number;
  /** The median of the pairs' ratios and its 95% interval. */
  ratio: number;
  interval: [number, number];
  /** How far from the limit the interval must lie for a verdict (a fraction of it). */
  margin: number;
  pairs: number;
  framesPerBatch: number;
}

/** Frames of each until warm, or WARM_UP_MS spent; the student's last frame time. */
function warmUp(runner: LabRunner): number {
  const started = performance.now();
  let yours = 0;
  for (let k = 0; k < WARM_UP && performance.now() - started < WARM_UP_MS; k++) {
    yours = timeFrame(runner, true);
    timeFrame(runner, false);
  }
  return yours;
}

/** Frames a batch: enough for BATCH_MS of the reference's, few enough for MIN_PAIRS of the student's in the budget. */
function batchSize(yours: number, reference: number): number {
  const forTimer = Math.ceil(BATCH_MS / Math.max(reference, 1e-3));
  const forBudget = Math.floor(BUDGET_MS / (FEW_PAIRS * Math.max(yours + reference, 1e-3)));
  return Math.max(1, Math.min(forTimer, forBudget));
}

/** Batches of the student's frames and the reference's, in turns, until the ratio is decided or the budget spent. */
export function timeFrames(runner: LabRunner, allowed: number): Timing {
  const framesPerBatch = batchSize(warmUp(runner), timeBatch(runner, false, 2));
  const yours: number[] = [],
    reference: number[] = [],
    ratios: number[] = [];
  const started = performance.now();
  const decided = () => {
    const [lo, hi] = medianInterval(ratios);
    if (ratios.length >= FEW_PAIRS && (lo > FAR * allowed || hi < allowed / FAR)) return true;
    return ratios.length >= MIN_PAIRS && verdict([lo, hi], allowed, margin(ratios)) !== 'too close';
  };
  while (
    ratios.length < MAX_PAIRS &&
    !decided() &&
    (ratios.length < FEW_PAIRS || performance.now() - started < BUDGET_MS)
  ) {
    const studentFirst = ratios.length % 2 === 0;
    const first = timeBatch(runner, studentFirst, framesPerBatch),
      second = timeBatch(runner, !studentFirst, framesPerBatch);
    const [mine, theirs] = studentFirst ? [first, second] : [second, first];
    yours.push(mine);
    reference.push(theirs);
    ratios.push(mine / theirs);
  }
  return {
    yours: median(yours),
    reference: median(reference),
    ratio: median(ratios),
    interval: medianInterval(ratios),
    margin: margin(ratios),
    pairs: ratios.length,
    framesPerBatch,
  };
}

/** How far from the limit a run's interval must be for a verdict: RUN_TO_RUN, or the ratios' interquartile spread relative to their median. */
export function margin(ratios: number[]): number {
  const s = sorted(ratios),
    q = (f: number) => s[Math.min(s.length - 1, Math.floor(f * s.length))];
  return Math.max(RUN_TO_RUN, (q(0.75) - q(0.25)) / median(ratios));
}

/** Pass when the interval lies wholly below the limit by the margin, fail when wholly above it; else too close to call. */
export function verdict([lo, hi]: [number, number], allowed: number, by: number): 'pass' | 'fail' | 'too close' {
  if (hi <= allowed * (1 - by)) return 'pass';
  if (lo > allowed * (1 + by)) return 'fail';
  return 'too close';
}

/** The timing as a check's finding: a pass, a fail, or too close to call (a pass). */
export function frameTimeFinding(t: Timing, allowed: number, scene: string): Finding {
  const [lo, hi] = t.interval;
  const uncertain = verdict(t.interval, allowed, t.margin) === 'too close';
  const spread = Math.max(t.ratio - lo, hi - t.ratio);
  const compared = `the time of a frame of ${scene} with your raster stage against the reference's: ${t.pairs} pairs of ${t.framesPerBatch}-frame batches, yours and the reference's in turns, the median of the pairs' ratios with its 95% interval`;
  const times = `your frame ${show(t.yours)} ms, the reference's ${show(t.reference)} ms`;
  const ratio = `${show(t.ratio)} times as long (95% interval ${show(lo)}\u2013${show(hi)}, allowed ${allowed})`;
  const detail = uncertain
    ? `too close to call: ${show(t.ratio)} \u00b1 ${show(spread)} times the reference's, against ${allowed} allowed, within ${Math.round(100 * t.margin)}% of it, this run's margin (${times}); counted as a pass, since this machine's timing cannot tell it from the limit`
    : `${times}: ${ratio}`;
  return {
    pass: uncertain || hi <= allowed,
    compared,
    detail,
    numbers: {
      yours: t.yours,
      reference: t.reference,
      ratio: t.ratio,
      low: lo,
      high: hi,
      uncertain: uncertain ? 1 : 0,
      allowed,
      margin: t.margin,
      pairs: t.pairs,
      framesPerBatch: t.framesPerBatch,
    },
  };
}
