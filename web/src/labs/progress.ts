// Which checks pass, per lab: saved next to the student's code for the lab (the
// panel saves it under the same lab name, storage.ts), as the last check run left
// it, and read by the lab index.
import type { CheckResult } from './lab-check';
import type { KeyValueStore } from '../panel/storage';

export interface Progress {
  /** Check id to whether it passed, in the lab's order. */
  checks: Record<string, boolean>;
  passed: number;
  total: number;
  /** When the checks last ran (ISO 8601). */
  at: string;
}

export function progressKey(lab: string): string {
  return `easel.progress.${lab}`;
}

export function progressOf(results: readonly CheckResult[], now = new Date()): Progress {
  const checks = Object.fromEntries(results.map((r) => [r.id, r.pass]));
  return { checks, passed: results.filter((r) => r.pass).length, total: results.length, at: now.toISOString() };
}

export function saveProgress(store: KeyValueStore, lab: string, progress: Progress): void {
  try {
    store.setItem(progressKey(lab), JSON.stringify(progress));
  } catch {
    // storage full or off: the results still show on the page
  }
}

/** The saved progress of a lab, or null when its checks never ran here (or the record is unreadable). */
export function loadProgress(store: KeyValueStore, lab: string): Progress | null {
  try {
    const p = JSON.parse(store.getItem(progressKey(lab)) ?? 'null');
    const valid =
      p &&
      typeof p === 'object' &&
      typeof p.checks === 'object' &&
      Number.isInteger(p.passed) &&
      Number.isInteger(p.total);
    return valid ? (p as Progress) : null;
  } catch {
    return null;
  }
}
