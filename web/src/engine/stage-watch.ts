// Which stage runs a student's code right now, and since when: 16 bytes of shared
// memory the render thread writes around every student stage and the main thread
// reads when it wonders whether a stage has run away (student-host.ts). Only where
// the page is cross-origin isolated; elsewhere there is no shared memory, and the
// main thread goes by the frames that arrive (see watchdog.ts).
//
// Layout: int32 at byte 0, the stage's number + 1 (0: no student code running);
// float64 at byte 8, when it started, in milliseconds since the epoch
// (performance.timeOrigin + performance.now(), comparable across threads).

export const WATCH_BYTES = 16;

export class StageWatch {
  private readonly stage: Int32Array | null;
  private readonly since: Float64Array | null;

  constructor(buffer: SharedArrayBuffer | null) {
    this.stage = buffer ? new Int32Array(buffer, 0, 1) : null;
    this.since = buffer ? new Float64Array(buffer, 8, 1) : null;
  }

  /** A shared buffer for the watch, or null where memory cannot be shared. */
  static buffer(): SharedArrayBuffer | null {
    return globalThis.crossOriginIsolated === true && typeof SharedArrayBuffer !== 'undefined'
      ? new SharedArrayBuffer(WATCH_BYTES)
      : null;
  }

  get shared(): boolean {
    return this.stage !== null;
  }

  // ---- the render thread ---------------------------------------------------

  enter(stage: number): void {
    if (!this.stage) return;
    this.since![0] = performance.timeOrigin + performance.now();
    Atomics.store(this.stage, 0, stage + 1); // after the time: a reader that sees the stage sees its start
  }

  leave(): void {
    if (this.stage) Atomics.store(this.stage, 0, 0);
  }

  // ---- the main thread -------------------------------------------------------

  /** The stage running student code now (its number), or -1. */
  current(): number {
    return this.stage ? Atomics.load(this.stage, 0) - 1 : -1;
  }

  /** How long the current stage has run, in ms (0 when none). */
  runningMs(now = performance.timeOrigin + performance.now()): number {
    return this.current() >= 0 ? now - this.since![0] : 0;
  }
}
