// The page's side of the checks: it hands the student's code to the check thread
// (check-worker.ts) and waits for the results, with the same watchdog the render
// thread has (engine/page/watchdog.ts). A check whose frame goes quiet for longer than
// a frame may take, or code whose top level never returns, ran away: the thread
// is stopped, that check fails saying so, and a new thread goes on with the next.
// Whatever the code does, check() resolves with one result per check. inspect()
// runs one check again, watched the same way, for a pixel's story in its picture.
import { STAGES } from '../engine/core';
import type { CheckResult } from './lab-check';
import type { PixelStory } from '../engine/pixel-story';
import { RUNAWAY_MS, Watchdog, type WatchInputs } from '../engine/page/watchdog';
import type { FromCheckThread, LabCode, PixelInCheck, ToCheckThread } from './check-protocol';
import { LAB_CHECKS } from './checks';

const WATCH_INTERVAL_MS = 50;
const START_TIMEOUT_MS = 30_000;

type Outcome =
  | { kind: 'done'; results: CheckResult[] }
  | { kind: 'inspected'; story: PixelStory }
  | { kind: 'inspect-failed'; message: string }
  // The thread was stopped in check `check` (or while loading a stage's code), for `why`.
  | { kind: 'stopped'; check: number; why: string; loading: boolean; ms: number }
  | { kind: 'load-error'; stage: string; message: string };

export class LabChecker {
  private thread: { worker: Worker; ready: Promise<void> } | null = null;
  private queue: Promise<unknown> = Promise.resolve();

  constructor(private readonly wasmBase: string) {}

  /** Runs every check of lab `lab` on `code`, one check run at a time. */
  check(lab: number, code: LabCode): Promise<CheckResult[]> {
    const run = this.queue.then(() => this.checkAll(lab, code));
    this.queue = run.catch(() => {});
    return run;
  }

  /** The story of a pixel in a check's picture, as the check drew it with `code` (the code it ran with). */
  inspect(lab: number, code: LabCode, at: PixelInCheck): Promise<PixelStory> {
    const run = this.queue.then(() => this.inspectOnce(lab, code, at));
    this.queue = run.catch(() => {});
    return run;
  }

  /** Ends the check thread (a new one starts with the next check). */
  stop(): void {
    this.thread?.worker.terminate();
    this.thread = null;
  }

  private async checkAll(lab: number, code: LabCode): Promise<CheckResult[]> {
    const checks = LAB_CHECKS.get(lab)?.checks;
    if (!checks) throw new Error(`there is no lab ${lab}`);
    const results: CheckResult[] = [];
    while (results.length < checks.length) {
      const outcome = await this.run(lab, { type: 'check', lab, code, from: results.length }, results.length);
      if (outcome.kind === 'done') {
        results.push(...outcome.results);
        break;
      }
      if (outcome.kind === 'load-error') {
        const detail = `your ${outcome.stage} stage did not load: ${outcome.message}`;
        return checks.map((c) => ({
          id: c.id,
          title: c.title,
          pass: false,
          compared: '',
          failure: 'load',
          detail,
          numbers: {},
        }));
      }
      if (outcome.kind !== 'stopped') throw new Error('the check thread answered out of turn');
      this.stop();
      // Code that never loads cannot be checked at all; otherwise the next check goes on.
      const failed = outcome.loading ? checks.slice(results.length) : [checks[outcome.check]];
      for (const c of failed) {
        results.push({
          id: c.id,
          title: c.title,
          pass: false,
          compared: '',
          failure: 'stopped',
          detail: outcome.why,
          numbers: { ms: Math.round(outcome.ms) },
        });
      }
    }
    return results;
  }

  private async inspectOnce(lab: number, code: LabCode, at: PixelInCheck): Promise<PixelStory> {
    const outcome = await this.run(lab, { type: 'inspect', lab, code, at }, at.check);
    switch (outcome.kind) {
      case 'inspected':
        return outcome.story;
      case 'inspect-failed':
        throw new Error(outcome.message);
      case 'load-error':
        throw new Error(`inspect: your ${outcome.stage} stage did not load: ${outcome.message}`);
      case 'stopped':
        this.stop();
        throw new Error(`inspect: ${outcome.why}`);
      default:
        throw new Error('inspect: the check thread answered out of turn');
    }
  }

  private start(): { worker: Worker; ready: Promise<void> } {
    const worker = new Worker(new URL('./check-worker.ts', import.meta.url), { type: 'module', name: 'checks' });
    const ready = new Promise<void>((resolve, reject) => {
      const timer = setTimeout(() => reject(new Error('the check thread did not start')), START_TIMEOUT_MS);
      worker.onmessage = ({ data }: MessageEvent<FromCheckThread>) => {
        if (data.type !== 'ready' && data.type !== 'failed') return;
        clearTimeout(timer);
        if (data.type === 'ready') resolve();
        else reject(new Error(`the check thread could not load the pipeline: ${data.message}`));
      };
      worker.onerror = (e) => reject(new Error(`the check thread failed: ${e.message}`));
    });
    worker.postMessage({ type: 'init', wasmBase: this.wasmBase } satisfies ToCheckThread);
    return { worker, ready };
  }

  /** One run of the thread (checks from check `from` on, or one inspection of check `from`), watched. */
  private async run(lab: number, message: ToCheckThread, from: number): Promise<Outcome> {
    if (!this.thread) this.thread = this.start();
    const { worker, ready } = this.thread;
    try {
      await ready;
    } catch (error) {
      this.stop();
      throw error;
    }
    const stages = LAB_CHECKS.get(lab)!.stages;
    const mask = stages.reduce((m, s) => m | (1 << STAGES.indexOf(s)), 0);
    const watchdog = new Watchdog();
    const w: WatchInputs = {
      now: performance.now(),
      active: 0,
      sharedStage: -1,
      sharedMs: 0,
      continuous: true,
      changePending: false,
      held: 0,
      lastFrameAt: performance.now(),
      lastFrameStudent: mask,
      loadSent: -1,
      setCodeStage: -1,
      setCodeSent: 0,
    };
    let current = from;
    let loading: string | null = null;
    watchdog.reset(w.now);
    return new Promise<Outcome>((resolve) => {
      const finish = (outcome: Outcome) => {
        clearInterval(timer);
        worker.onmessage = null;
        worker.onerror = null;
        resolve(outcome);
      };
      const timer = setInterval(() => {
        w.now = performance.now();
        const runaway = watchdog.check(w);
        if (!runaway) return;
        const what = loading ? `the top level of your ${loading} stage` : 'your stage';
        const why = `${what} ran for ${Math.round(runaway.ms)} ms without finishing (a frame may take ${RUNAWAY_MS} ms): an endless loop?`;
        finish({ kind: 'stopped', check: current, why, loading: loading !== null, ms: runaway.ms });
      }, WATCH_INTERVAL_MS);
      worker.onerror = (e) => {
        e.preventDefault();
        const why = `the check thread crashed while your code ran (${e.message || 'no message'}): too much memory?`;
        finish({
          kind: 'stopped',
          check: current,
          why,
          loading: loading !== null,
          ms: performance.now() - w.lastFrameAt,
        });
      };
      worker.onmessage = ({ data }: MessageEvent<FromCheckThread>) => {
        const now = performance.now();
        switch (data.type) {
          case 'loading':
            loading = data.stage;
            w.setCodeStage = STAGES.indexOf(data.stage as (typeof STAGES)[number]);
            w.setCodeSent = now;
            break;
          case 'started':
            loading = null;
            w.setCodeStage = -1;
            w.active = mask;
            w.lastFrameAt = now;
            current = data.check;
            break;
          case 'beat':
            w.lastFrameAt = now;
            break;
          case 'done':
            finish({ kind: 'done', results: data.results });
            break;
          case 'inspected':
            finish({ kind: 'inspected', story: data.story });
            break;
          case 'inspect-failed':
            finish({ kind: 'inspect-failed', message: data.message });
            break;
          case 'load-error':
            finish({ kind: 'load-error', stage: data.stage, message: locatedText(data.error) });
            break;
          case 'failed':
            finish({ kind: 'load-error', stage: stages.join(' and '), message: data.message });
            break;
        }
      };
      worker.postMessage(message);
    });
  }
}

function locatedText(e: { message: string; line?: number; column?: number; module?: string }): string {
  const file = e.module === 'helpers' ? 'helpers.js' : 'the stage';
  return e.line !== undefined
    ? `${e.message} (${file}, line ${e.line}${e.column !== undefined ? `, column ${e.column}` : ''})`
    : e.message;
}
