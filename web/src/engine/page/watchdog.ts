// Whether a student's stage has run away (an endless loop, or a frame over 2 s).
// The render thread cannot say so itself while it is stuck, so the main thread
// asks this a few times a second (student-host.ts) and restarts the thread when
// the answer is yes. Pure: it is given what the main thread can see, and decides.
//
// What the main thread can see:
// - Cross-origin isolated (shared memory): the render thread notes which stage runs
//   student code and since when (stage-watch.ts). A stage in there for more than
//   2 s has run away, whatever else is going on.
// - Always: when frames arrive. While a student stage is in use and a frame is
//   expected (rendering continuously, or a change not yet shown; a free buffer to
//   render into; no model load on its way) and none has come for 2 s, the frame
//   has run away. Without shared memory this is the only sign, and the stage to
//   blame is read off the frame messages, which list the stages that ran student
//   code: a stage in use that did not run in the last frame came since, and is the
//   likeliest; otherwise the first one in use.
// - A setCode not answered within 2 s (and no load ahead of it): the module's own
//   top level is stuck.
// A load excuses silence only for a while: a load sent during a hang is never
// answered, and the page must not wait on it for ever.

export const RUNAWAY_MS = 2000;
/** How long a model load on its way may keep frames from arriving. */
export const LOAD_GRACE_MS = 20_000;

export interface WatchInputs {
  now: number;
  /** Bit i: stage i runs student code (as far as the main thread knows). */
  active: number;
  /** From the shared watch: the stage in student code now (-1: none) and for how long. */
  sharedStage: number;
  sharedMs: number;
  continuous: boolean;
  /** A change was sent that no frame has shown yet. */
  changePending: boolean;
  /** Frames the main thread holds; at 2 the render thread has no buffer to render into. */
  held: number;
  lastFrameAt: number;
  /** Bit i: stage i ran student code in the last frame that arrived. */
  lastFrameStudent: number;
  /** When the oldest model load still on its way was sent, or -1. */
  loadSent: number;
  /** The oldest setCode still on its way: its stage (-1: none) and when it was sent. */
  setCodeStage: number;
  setCodeSent: number;
}

export interface Runaway {
  stage: number;
  ms: number;
}

export class Watchdog {
  private quietSince = 0; // since when a frame has been expected

  check(w: WatchInputs): Runaway | null {
    const loading = w.loadSent >= 0 && w.now - w.loadSent < LOAD_GRACE_MS;
    // A setCode waits behind a load the render thread is busy with: no sign of a hang then.
    if (w.setCodeStage >= 0 && !loading && w.now - w.setCodeSent > RUNAWAY_MS)
      return { stage: w.setCodeStage, ms: w.now - w.setCodeSent };
    if (w.active === 0) {
      this.quietSince = w.now;
      return null;
    }
    if (w.sharedStage >= 0 && w.sharedMs > RUNAWAY_MS) return { stage: w.sharedStage, ms: w.sharedMs };
    const expected = (w.continuous || w.changePending) && w.held < 2 && !loading;
    if (!expected) {
      this.quietSince = w.now;
      return null;
    }
    const quiet = w.now - Math.max(this.quietSince, w.lastFrameAt);
    if (quiet <= RUNAWAY_MS) return null;
    return { stage: w.sharedStage >= 0 ? w.sharedStage : blame(w.active, w.lastFrameStudent), ms: quiet };
  }

  /** Starts counting again (after a restart). */
  reset(now: number): void {
    this.quietSince = now;
  }
}

/** The stage most likely stuck, of those in use: one that did not run in the last
 * frame (it came since), else the first in pipeline order. */
export function blame(active: number, lastFrame: number): number {
  const fresh = active & ~lastFrame;
  const pick = fresh || active || lastFrame;
  for (let i = 0; i < 31; i++) if (pick & (1 << i)) return i;
  return 0;
}

/** The student stage that took longest in a frame's stage times. */
export function slowestStudentStage(mask: number, ms: ArrayLike<number>): number {
  let best = -1;
  for (let i = 0; i < ms.length; i++) if (mask & (1 << i) && (best < 0 || ms[i] > ms[best])) best = i;
  return Math.max(best, 0);
}
