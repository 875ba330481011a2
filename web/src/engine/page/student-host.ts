// The engine's side of the student-code panel: the StageHost (stage-host.ts) over
// the render thread. Code goes to the render thread to be compiled and run there,
// never on this thread; what comes back is a result, or an event: a stage that
// failed, a stage that ran away, the profile of the latest frames.
//
// The watchdog (watchdog.ts) runs here, on the main thread, twenty times a second
// while a student stage is in use: a runaway stage stops the render thread, a new
// one takes over the same scene with every stage on the reference, and the
// listeners hear which stage it was and how long it had run. While student code is
// in use a standby render thread waits with the scene loaded (Renderer.
// prepareStandby), so the picture is back a frame after the stuck thread is stopped.
import type { ComparePictures, HostEvent, StageHost, StageResult } from '../stage-host';
import { STAGES, type StageName } from '../core';
import { heatMap } from '../picture-diff';
import type { Presenter } from './present';
import { PROFILE_ROWS, profileOf, type FrameMessage, type StageErrorMessage } from '../protocol';
import type { Renderer } from './renderer';
import { NO_GIVEN, givenProblem } from '../student-code';
import { RUNAWAY_MS, Watchdog, slowestStudentStage, type WatchInputs } from './watchdog';

const WATCH_INTERVAL_MS = 50;
const PROFILE_INTERVAL_MS = 250;
// How long the standby render thread stays after the last student stage went back
// to the reference: Stop and Run again should not make a new one each time.
const STANDBY_KEEP_MS = 30_000;
const RESTARTED = 'the render thread was restarted';

const hosts = new WeakMap<Renderer, StudentHost>();

/** The one StageHost of a renderer: the panel and window.easel.student share it. */
export function studentHost(renderer: Renderer, presenter: Presenter): StudentHost {
  let host = hosts.get(renderer);
  if (!host) hosts.set(renderer, (host = new StudentHost(renderer, presenter)));
  return host;
}

export class StudentHost implements StageHost {
  private readonly renderer: Renderer;
  private readonly listeners = new Set<(event: HostEvent) => void>();
  private activeMask = 0;
  // Per stage: the newest setCode or useReference (a reply to an older one is void),
  // and when a setCode still on its way was sent (-1: none).
  private readonly tickets = STAGES.map(() => 0);
  private readonly setCodeSent = STAGES.map(() => -1);
  private readonly watchdog = new Watchdog();
  private readonly inputs: WatchInputs = {
    now: 0,
    active: 0,
    sharedStage: -1,
    sharedMs: 0,
    continuous: true,
    changePending: false,
    held: 0,
    lastFrameAt: 0,
    lastFrameStudent: 0,
    loadSent: -1,
    setCodeStage: -1,
    setCodeSent: 0,
  };
  private timer: ReturnType<typeof setInterval> | null = null;
  private restarting = false;
  private profileAt = -1;
  private profileFrames = 0;
  private readonly profileRow = new Float64Array(PROFILE_ROWS.length);

  constructor(renderer: Renderer, presenter: Presenter) {
    this.renderer = renderer;
    renderer.onStageError = (message) => this.stageError(message);
    presenter.onPresent((frame, presentMs, time) => this.presented(frame, presentMs, time));
  }

  async setCode(stage: StageName, source: string, helpers: string, given = NO_GIVEN): Promise<StageResult> {
    const i = STAGES.indexOf(stage);
    if (i < 0)
      return {
        ok: false,
        error: { message: `setCode: ${JSON.stringify(stage)} is not a stage; the stages are: ${STAGES.join(', ')}` },
      };
    if (typeof source !== 'string' || typeof helpers !== 'string')
      return { ok: false, error: { message: 'setCode: the source and the helpers must be strings' } };
    const problem = givenProblem(given);
    if (problem) return { ok: false, error: { message: `setCode: ${problem}` } };
    const ticket = ++this.tickets[i];
    this.setCodeSent[i] = performance.now();
    this.watch();
    let result: StageResult;
    try {
      result = await this.renderer.setCode(stage, source, helpers, given);
    } catch (error) {
      const message = error instanceof Error ? error.message : String(error);
      result = {
        ok: false,
        error: {
          message:
            message === RESTARTED ? `${RESTARTED} before your ${stage} stage started (it ran too long)` : message,
        },
      };
    }
    if (ticket === this.tickets[i]) {
      this.setCodeSent[i] = -1;
      if (result.ok) this.activeMask |= 1 << i;
      this.watch();
    }
    return result;
  }

  useReference(stage: StageName): void {
    const i = STAGES.indexOf(stage);
    if (i < 0)
      throw new Error(`useReference: ${JSON.stringify(stage)} is not a stage; the stages are: ${STAGES.join(', ')}`);
    this.tickets[i]++;
    this.setCodeSent[i] = -1;
    this.activeMask &= ~(1 << i);
    this.renderer.useReference(stage).catch(() => {}); // a restarted thread has every stage on the reference anyway
    this.watch();
  }

  active(): StageName[] {
    return STAGES.filter((_, i) => this.activeMask & (1 << i));
  }

  setContractCheck(on: boolean): void {
    if (typeof on !== 'boolean') throw new Error(`setContractCheck: ${JSON.stringify(on)} is not true or false`);
    this.renderer.setContract(on).catch(() => {});
  }

  async compare(): Promise<ComparePictures> {
    const r = await this.renderer.compare();
    const { heat, differing } = heatMap(r.student, r.reference);
    const image = (rgba: Uint8ClampedArray) => new ImageData(rgba as Uint8ClampedArray<ArrayBuffer>, r.width, r.height);
    return {
      width: r.width,
      height: r.height,
      student: image(r.student),
      reference: image(r.reference),
      heat: image(heat),
      differing,
      referenceStages: r.referenceStages,
    };
  }

  on(listener: (event: HostEvent) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  // ---- what the render thread reports ----------------------------------------

  private emit(event: HostEvent): void {
    for (const listener of [...this.listeners]) {
      try {
        listener(event);
      } catch (error) {
        console.error(error);
      }
    }
  }

  private stageError(m: StageErrorMessage): void {
    const i = STAGES.indexOf(m.stage);
    this.tickets[i]++;
    this.activeMask &= ~(1 << i);
    this.watch();
    this.emit({ type: 'stage-error', stage: m.stage, error: m.error, kind: m.kind });
  }

  private presented(frame: FrameMessage, presentMs: number, time: number): void {
    if (frame.student && frame.frameMs > RUNAWAY_MS && !this.restarting) {
      void this.runaway(slowestStudentStage(frame.student, frame.ms), frame.frameMs);
      return;
    }
    // The profile: allocates one event a quarter second, not one a frame.
    this.profileFrames++;
    if (this.profileAt < 0 || !this.listeners.size) {
      this.profileAt = time; // the frame rate counts from here
      this.profileFrames = 1;
      return;
    }
    const elapsed = time - this.profileAt;
    if (elapsed < PROFILE_INTERVAL_MS) return;
    const row = profileOf(frame, presentMs, this.profileRow);
    const stages: Record<string, number> = {};
    for (let i = 0; i < PROFILE_ROWS.length; i++) stages[PROFILE_ROWS[i]] = row[i];
    const fps = ((this.profileFrames - 1) * 1000) / elapsed; // frames between the first and this one
    this.profileAt = time;
    this.profileFrames = 1;
    this.emit({
      type: 'profile',
      stages,
      student: STAGES.filter((_, i) => frame.student & (1 << i)),
      onePass: frame.onePass,
      fps,
      threads: frame.stats.threads,
    });
  }

  // ---- the watchdog ---------------------------------------------------------------

  /** Watches while a student stage is in use or on its way, with a standby render
   * thread ready to take over; not otherwise. */
  private watch(): void {
    const needed = this.activeMask !== 0 || this.setCodeSent.some((t) => t >= 0);
    if (this.restarting) return;
    if (needed) this.renderer.prepareStandby();
    else this.renderer.dropStandby(STANDBY_KEEP_MS);
    if (needed && !this.timer) {
      this.watchdog.reset(performance.now());
      this.timer = setInterval(() => this.check(), WATCH_INTERVAL_MS);
    } else if (!needed && this.timer) {
      clearInterval(this.timer);
      this.timer = null;
    }
  }

  private check(): void {
    const r = this.renderer;
    const w = this.inputs;
    w.now = performance.now();
    w.active = this.activeMask;
    w.sharedStage = r.watch.current();
    w.sharedMs = r.watch.runningMs();
    w.continuous = r.continuous;
    w.changePending = r.version > r.lastFrameVersion;
    w.held = r.held;
    w.lastFrameAt = r.lastFrameAt;
    w.lastFrameStudent = r.lastFrameStudent;
    w.loadSent = -1;
    for (const p of r.pendingCalls())
      if (p.method.startsWith('load') && (w.loadSent < 0 || p.sent < w.loadSent)) w.loadSent = p.sent;
    w.setCodeStage = -1;
    for (let i = 0; i < STAGES.length; i++) {
      const sent = this.setCodeSent[i];
      if (sent >= 0 && (w.setCodeStage < 0 || sent < w.setCodeSent)) {
        w.setCodeStage = i;
        w.setCodeSent = sent;
      }
    }
    const runaway = this.watchdog.check(w);
    if (runaway) void this.runaway(runaway.stage, runaway.ms);
  }

  private async runaway(stage: number, ms: number): Promise<void> {
    if (this.restarting) return;
    this.restarting = true;
    if (this.timer) clearInterval(this.timer);
    this.timer = null;
    for (let i = 0; i < STAGES.length; i++) {
      this.tickets[i]++;
      this.setCodeSent[i] = -1;
    }
    this.activeMask = 0;
    const restarted = this.renderer.restart(); // stops the stuck thread at once
    this.emit({ type: 'runaway', stage: STAGES[stage], ms: Math.round(ms) });
    try {
      await restarted;
    } catch (error) {
      this.renderer.onError(
        `the render thread could not be started again: ${error instanceof Error ? error.message : String(error)}`,
      );
    } finally {
      this.restarting = false;
      this.profileAt = -1;
    }
  }
}
