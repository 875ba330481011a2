// What a lab check is and what it reports, and the comparisons checks are made
// of. A check runs frames with the student's stage and with the reference
// (lab-runner.ts), on inputs drawn from a seeded generator, and compares what the
// stage left behind: the same code gets the same result every time.
//
// A result always says what was compared and the numbers: the largest difference,
// where it was, both values, and what was allowed. A picture check carries the
// two pictures and where they differ.
import type { StageName } from '../engine/core';
import { StageFailed, type Hide, type LabRunner } from './lab-runner';
import { heatMap } from '../engine/picture-diff';
import type { GivenModules } from '../engine/student-code';

export interface Picture {
  width: number;
  height: number;
  yours: Uint8ClampedArray;
  reference: Uint8ClampedArray;
  /** Differing pixels in red on the dimmed reference. */
  diff: Uint8ClampedArray;
  differing: number;
  /** Which of the check's frames drew the two pictures, for the pixel inspector
   * (check-inspect.ts); absent when the pictures are not two frames' colours. */
  frames?: PictureFrames;
}

/** The frames behind a picture, numbered from the check's first. */
export interface PictureFrames {
  yours: number;
  reference: number;
  /** Why the inspector cannot tell these frames' pixels (a wireframe, say); absent when it can. */
  refused?: string;
}

export interface CheckResult {
  id: string;
  title: string;
  pass: boolean;
  /** What was compared with what; empty when the check could compare nothing
   * (see `failure`): `detail` then says why. */
  compared: string;
  /** Why nothing was compared: the stage did not load, threw, broke the frame's
   * contract (`detail` names the value), or was stopped (it did not finish). */
  failure?: 'load' | 'threw' | 'contract' | 'stopped';
  /** The numbers: the worst case found, or that there was none. */
  detail: string;
  numbers: Record<string, number>;
  picture?: Picture;
}

/** What a check finds; the driver adds its id and title. */
export type Finding = Omit<CheckResult, 'id' | 'title'>;

export interface Check {
  id: string;
  title: string;
  run(runner: LabRunner): Finding;
  /** Measures time: its numbers change from run to run, only its pass or fail is repeatable. */
  timed?: boolean;
}

/** A lab as its checks see it: what the student writes, and how it is checked. */
export interface LabChecks {
  number: number;
  /** The stages the student writes; the others run the reference. */
  stages: readonly StageName[];
  checks: readonly Check[];
  /** What the student's stage may not read during the checks: what the lab asks it to work out. */
  hide?: Hide;
  /** Model files the checks draw, by their name in the deployment's models/index.json;
   * whoever runs the checks hands their bytes to the runner first (LabRunner.models). */
  models?: readonly string[];
  /** Modules the student's stages may import by file name, read only (given.ts):
   * the same text wherever the stage is loaded, the page, the checks, the grader. */
  given?: GivenModules;
}

// ---- seeded inputs ----------------------------------------------------------

/** A number in [lo, hi), rounded to 2 decimals so that messages show it exactly. */
export function between(random: () => number, lo: number, hi: number): number {
  return Math.round((lo + (hi - lo) * random()) * 100) / 100;
}

// ---- comparisons ------------------------------------------------------------

export interface Mismatch {
  /** Elements compared. */
  count: number;
  /** The largest difference and where it is. */
  worst: number;
  index: number;
  yours: number;
  reference: number;
  /** Elements beyond the tolerance. */
  beyond: number;
}

/**
 * Element by element, |yours - reference| <= abs + rel |reference|: float32 stages
 * in JavaScript and C++ round differently in the last bits, never by more. NaN
 * counts as beyond any tolerance.
 */
export function compareNumbers(yours: ArrayLike<number>, reference: ArrayLike<number>, abs: number, rel = 0): Mismatch {
  const n = Math.min(yours.length, reference.length);
  const m: Mismatch = { count: n, worst: 0, index: -1, yours: 0, reference: 0, beyond: 0 };
  let rank = 0; // the worst difference so far, NaN ranked above all
  for (let i = 0; i < n; i++) {
    const d = Math.abs(yours[i] - reference[i]);
    if (!(d <= abs + rel * Math.abs(reference[i]))) m.beyond++;
    const r = Number.isNaN(d) ? Infinity : d;
    if (r > rank) {
      rank = r;
      m.worst = d;
      m.index = i;
      m.yours = yours[i];
      m.reference = reference[i];
    }
  }
  return m;
}

/** A number as a message shows it: at most 4 decimals, no trailing zeros. */
export function show(x: number): string {
  if (!Number.isFinite(x)) return String(x);
  if (x !== 0 && Math.abs(x) < 1e-3) return x.toExponential(1);
  return String(Math.round(x * 1e4) / 1e4);
}

/** A stream comparison as a finding: `name(i)` says what element i is ("vertex 3, y"). */
export function numbersFinding(
  compared: string,
  m: Mismatch,
  abs: number,
  name: (i: number) => string,
  lengths?: [number, number],
): Finding {
  if (lengths && lengths[0] !== lengths[1]) {
    return {
      pass: false,
      compared,
      detail: `your stage left ${lengths[0]} numbers where the reference left ${lengths[1]}`,
      numbers: { yours: lengths[0], reference: lengths[1] },
    };
  }
  const numbers = { compared: m.count, beyond: m.beyond, worst: m.worst, tolerance: abs };
  if (m.beyond === 0) {
    return {
      pass: true,
      compared,
      detail: `all ${m.count} numbers agree: the largest difference is ${show(m.worst)} (allowed ${show(abs)})`,
      numbers,
    };
  }
  return {
    pass: false,
    compared,
    detail: `${m.beyond} of ${m.count} numbers differ; the worst is ${name(m.index)}: yours ${show(m.yours)}, the reference's ${show(m.reference)} (difference ${show(m.worst)}, allowed ${show(abs)})`,
    numbers,
  };
}

/** Two RGBA8 pictures: pass when at most `allowed` pixels differ. */
export function pictureFinding(
  compared: string,
  width: number,
  height: number,
  yours: Uint8ClampedArray,
  reference: Uint8ClampedArray,
  allowed = 0,
): Finding {
  const picture = pictureOf(width, height, yours, reference);
  const differing = picture.differing;
  const pass = differing <= allowed;
  return {
    pass,
    compared,
    detail: pictureDetail(differing, width * height, allowed),
    numbers: { differing, allowed, pixels: width * height },
    picture,
  };
}

/** Two RGBA8 pictures: a pixel differs when a channel is more than `levels` apart; pass when at most `allowed` do. */
export function closePicturesFinding(
  compared: string,
  width: number,
  height: number,
  yours: Uint8ClampedArray,
  reference: Uint8ClampedArray,
  levels: number,
  allowed: number,
): Finding {
  let worst = 0,
    total = 0;
  for (let i = 0; i < yours.length; i++) {
    if (i % 4 === 3) continue; // alpha is always opaque
    const d = Math.abs(yours[i] - reference[i]);
    worst = Math.max(worst, d);
    total += d;
  }
  const beyond = (p: number) =>
    Math.abs(yours[4 * p] - reference[4 * p]) > levels ||
    Math.abs(yours[4 * p + 1] - reference[4 * p + 1]) > levels ||
    Math.abs(yours[4 * p + 2] - reference[4 * p + 2]) > levels;
  const picture = pictureOf(width, height, yours, reference, beyond);
  const differing = picture.differing;
  const pixels = width * height;
  const mean = total / (3 * pixels);
  const numbers = { differing, allowed, pixels, worst, mean, levels };
  const spread = `the largest difference is ${worst} of 255 levels, the mean ${show(mean)}`;
  const detail = `${pictureDetail(differing, pixels, allowed, ` by more than ${levels} level${levels === 1 ? '' : 's'}`)}; ${spread}`;
  return { pass: differing <= allowed, compared, detail, numbers, picture };
}

/** Two pictures and where they differ: any channel at all, or the pixels `differs` picks. */
export function pictureOf(
  width: number,
  height: number,
  yours: Uint8ClampedArray,
  reference: Uint8ClampedArray,
  differs?: (p: number) => boolean,
): Picture {
  const { heat, differing } = heatMap(yours, reference, differs);
  return { width, height, yours, reference, diff: heat, differing };
}

/**
 * A picture comparison in words: no pixel differs, a few do within the allowance,
 * or too many, which the difference picture shows in red. `how` says what
 * differing means when it is not any change at all (" by more than 1 level").
 */
export function pictureDetail(differing: number, pixels: number, allowed: number, how = ''): string {
  if (differing === 0) return `none of the ${pixels} pixels differ${how}`;
  if (differing <= allowed) return `${differing} of ${pixels} pixels differ${how}, within the ${allowed} allowed`;
  return `${differing} of ${pixels} pixels differ${how} (allowed ${allowed}): red in the difference picture`;
}

/** Runs a lab's checks in order; each failure of the student's stage fails that check only. */
export function runChecks(lab: LabChecks, runner: LabRunner, started: (id: string) => void = () => {}): CheckResult[] {
  runner.setHide(lab.hide ?? null);
  return lab.checks.map((check) => {
    started(check.id);
    try {
      return { id: check.id, title: check.title, ...check.run(runner) };
    } catch (error) {
      const message = error instanceof Error ? error.message : String(error);
      const failure = error instanceof StageFailed && error.kind === 'contract' ? 'contract' : 'threw';
      return { id: check.id, title: check.title, pass: false, compared: '', failure, detail: message, numbers: {} };
    }
  });
}
