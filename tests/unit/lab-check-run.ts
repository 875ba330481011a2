// Runs a lab's checks in Node on the real module, as the lab page's check thread
// does: the student's source loaded through a data: URL beside the starters'
// helpers and the lab's given modules, the model files the checks draw handed over first.
import fs from 'node:fs';
import path from 'node:path';
import type { EaselCore } from '../../web/src/engine/core';
import { runChecks, type CheckResult } from '../../web/src/labs/lab-check';
import { LabRunner } from '../../web/src/labs/lab-runner';
import type { ModuleLoader } from '../../web/src/engine/student-code';
import { LAB_CHECKS } from '../../web/src/labs/checks';
import { modelBytes } from './model-files';
import { root } from './module';

/** Loads a stage's source as the check thread does, through a data: URL. */
export const dataLoader: ModuleLoader = {
  url: (text) => `data:text/javascript;base64,${Buffer.from(text).toString('base64')}`,
  import: (url) => import(/* @vite-ignore */ url),
  revoke: () => {},
};
/** The starters' helpers module, which every stage may import. */
export const HELPERS = fs.readFileSync(path.join(root, 'web/src/panel/starters/helpers.js'), 'utf8');

/** The lab's checks (all, or those named) on the source, which must load. */
export async function checkLab(core: EaselCore, lab: number, source: string, only?: string[]): Promise<CheckResult[]> {
  const all = LAB_CHECKS.get(lab)!;
  const checks = only ? { ...all, checks: all.checks.filter((c) => only.includes(c.id)) } : all;
  const runner = new LabRunner(core);
  for (const name of checks.models ?? []) {
    runner.models.set(name, modelBytes(name));
  }
  const stages = Object.fromEntries(checks.stages.map((stage) => [stage, source]));
  const failed = await runner.loadLab(checks, { stages, helpers: HELPERS }, undefined, dataLoader);
  if (failed) throw new Error(`${failed.stage} did not load: ${failed.error.message} (line ${failed.error.line})`);
  return runChecks(checks, runner);
}
