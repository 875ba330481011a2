// The messages between a lab page (checker.ts) and its check thread
// (check-worker.ts). The thread runs one lab's checks at a time and says when
// each frame ends (a beat) and which check it is on, so that the page can tell
// a slow check from one that ran away.
import type { CheckResult } from './lab-check';
import type { LocatedError } from '../engine/student-code';

/** The student's code for a lab: the text of each stage it checks, and helpers.js.
 * The lab's given modules are not part of it: the check thread has them (LabChecks.given). */
export interface LabCode {
  stages: Record<string, string>;
  helpers: string;
}

export type ToCheckThread =
  | { type: 'init'; wasmBase: string }
  /** Runs lab `lab`'s checks from check number `from` on. */
  | { type: 'check'; lab: number; code: LabCode; from: number };

export type FromCheckThread =
  | { type: 'ready' }
  | { type: 'failed'; message: string }
  /** Compiling a stage's code (its top level runs now). */
  | { type: 'loading'; stage: string }
  | { type: 'started'; check: number }
  | { type: 'beat' }
  | { type: 'done'; results: CheckResult[] }
  | { type: 'load-error'; stage: string; error: LocatedError };
