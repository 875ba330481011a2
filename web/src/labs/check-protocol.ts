// The messages between a lab page (checker.ts) and its check thread
// (check-worker.ts). The thread runs one lab's checks at a time and says when
// each frame ends (a beat) and which check it is on, so that the page can tell
// a slow check from one that ran away.
import type { CheckResult, PictureFrames } from './lab-check';
import type { LocatedError } from '../engine/student-code';
import type { PixelStory } from '../engine/pixel-story';

/** The student's code for a lab: the text of each stage it checks, and helpers.js.
 * The lab's given modules are not part of it: the check thread has them (LabChecks.given). */
export interface LabCode {
  stages: Record<string, string>;
  helpers: string;
}

/** Where in a check's picture the inspector looks (check number `check`, counted from the lab's first), and the picture as the page has it (to make sure it is drawn again). */
export interface PixelInCheck {
  check: number;
  frames: PictureFrames;
  x: number;
  y: number;
  yours: Uint8ClampedArray;
  reference: Uint8ClampedArray;
}

export type ToCheckThread =
  | { type: 'init'; wasmBase: string }
  /** Runs lab `lab`'s checks from check number `from` on. */
  | { type: 'check'; lab: number; code: LabCode; from: number }
  /** Runs check `at.check` of lab `lab` again, to tell a pixel's story in its picture's frames. */
  | { type: 'inspect'; lab: number; code: LabCode; at: PixelInCheck };

export type FromCheckThread =
  | { type: 'ready' }
  | { type: 'failed'; message: string }
  /** Compiling a stage's code (its top level runs now). */
  | { type: 'loading'; stage: string }
  | { type: 'started'; check: number }
  | { type: 'beat' }
  | { type: 'done'; results: CheckResult[] }
  | { type: 'inspected'; story: PixelStory }
  /** The pixel could not be inspected: `message` says why. */
  | { type: 'inspect-failed'; message: string }
  | { type: 'load-error'; stage: string; error: LocatedError };
