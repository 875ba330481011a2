// The check thread: its own copy of the pipeline, where a lab's checks run the
// student's stages against the reference on scenes of their own, never touching
// the picture the student is looking at. Student code runs here as it does in the
// render thread (compiled from text, in its stage slot, checked after it); a
// check that runs away is the page's to stop (checker.ts): it ends this thread.
// Like the render thread, it is confined to the site first (confine.ts). It also
// runs a check again to tell a pixel's story in its picture (check-inspect.ts).
import { confineToSite } from '../engine/worker/confine';
import { EaselCore } from '../engine/core';
import type { CheckResult, LabChecks } from './lab-check';
import { InspectingRunner } from './check-inspect';
import { fetchBytes, fetchModelIndex } from '../engine/models';
import type { FromCheckThread, LabCode, ToCheckThread } from './check-protocol';
import { LAB_CHECKS } from './checks';

confineToSite();
const scope = self as unknown as {
  postMessage(m: FromCheckThread, transfer?: Transferable[]): void;
  onmessage: ((e: MessageEvent<ToCheckThread>) => void) | null;
};
const BEAT: FromCheckThread = { type: 'beat' };
let runner: InspectingRunner | null = null;
let pageBase = ''; // the site, where models/index.json lists the model files

scope.onmessage = ({ data }) => {
  if (data.type === 'init') {
    pageBase = new URL('../', data.wasmBase).href;
    EaselCore.create(data.wasmBase, false).then(
      (c) => {
        runner = new InspectingRunner(c, () => scope.postMessage(BEAT));
        scope.postMessage({ type: 'ready' });
      },
      (error) => scope.postMessage({ type: 'failed', message: error instanceof Error ? error.message : String(error) }),
    );
  } else if (data.type === 'check') void check(data);
  else void inspect(data);
};

async function check(m: Extract<ToCheckThread, { type: 'check' }>): Promise<void> {
  const ready = await prepare(m.lab, m.code);
  if (!ready) return;
  const { lab, runner } = ready;
  const results = runner.checkAll({ ...lab, checks: lab.checks.slice(m.from) }, (id) =>
    scope.postMessage({ type: 'started', check: lab.checks.findIndex((c) => c.id === id) }),
  );
  scope.postMessage({ type: 'done', results }, pictures(results));
}

/** A pixel's story in a check's picture: the check run again up to its picture's frames. */
async function inspect(m: Extract<ToCheckThread, { type: 'inspect' }>): Promise<void> {
  const ready = await prepare(m.lab, m.code);
  if (!ready) return;
  const { lab, runner } = ready;
  scope.postMessage({ type: 'started', check: m.at.check });
  try {
    scope.postMessage({ type: 'inspected', story: runner.tellPixel(lab, m.at) });
  } catch (error) {
    scope.postMessage({ type: 'inspect-failed', message: error instanceof Error ? error.message : String(error) });
  }
}

/** The lab, with the student's code loaded into the runner; null (said to the page) when it cannot be. */
async function prepare(number: number, code: LabCode): Promise<{ lab: LabChecks; runner: InspectingRunner } | null> {
  const lab = LAB_CHECKS.get(number);
  if (!lab || !runner) {
    scope.postMessage({
      type: 'failed',
      message: lab ? 'the check thread has no pipeline' : `there is no lab ${number}`,
    });
    return null;
  }
  runner.forget();
  await fetchModels(runner, lab.models ?? []);
  // The given modules are the registry's (lab.given): the page sends only the student's text.
  const failed = await runner.loadLab(lab, code, (stage) => scope.postMessage({ type: 'loading', stage }));
  if (failed) {
    scope.postMessage({ type: 'load-error', ...failed });
    return null;
  }
  return { lab, runner };
}

/** The model files a lab's checks draw, fetched once from the site (a missing one fails only the checks that draw it). */
async function fetchModels(runner: InspectingRunner, names: readonly string[]): Promise<void> {
  const wanted = names.filter((name) => !runner.models.has(name));
  if (!wanted.length) return;
  const index = await fetchModelIndex(pageBase);
  for (const name of wanted) {
    const entry = index.find((e) => e.name === name);
    const bytes = entry ? await fetchBytes(new URL(entry.url, pageBase)).catch(() => null) : null;
    if (bytes) runner.models.set(name, bytes);
  }
}

function pictures(results: CheckResult[]): Transferable[] {
  return results.flatMap((r) =>
    r.picture ? [r.picture.yours.buffer, r.picture.reference.buffer, r.picture.diff.buffer] : [],
  ) as Transferable[];
}
