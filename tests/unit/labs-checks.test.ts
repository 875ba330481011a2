// The graders tested like code, in Node on the real module, for every lab with
// material in tests/labs/:
// - its starter, run unchanged, fails (lab 13's on its frame time only, some 12
//   times the reference's against 2.5 allowed);
// - its solution, and every other correct answer written otherwise, pass every
//   check, and the same checks run twice give the same numbers (seeded inputs);
// - each seeded bug fails the check named for it, in that check's comparison or by
//   the frame contract naming the wrong value; a stage that throws or does not
//   finish there is a crash, and no catch.
import { beforeAll, describe, expect, it } from 'vitest';
import fs from 'node:fs';
import path from 'node:path';
import { EaselCore } from '../../web/src/engine/core';
import { runChecks, type CheckResult } from '../../web/src/engine/lab-check';
import { LabRunner } from '../../web/src/engine/lab-runner';
import type { ModuleLoader } from '../../web/src/engine/student-code';
import { LAB_CHECKS } from '../../web/src/labs/checks';
import { otherSolutions, seededBugs, solution, testedLabs, variantFiles } from '../labs/submissions';
import { modelBytes } from './model-files';
import { loadModule, root } from './module';

const dataLoader: ModuleLoader = {
  url: (text) => `data:text/javascript;base64,${Buffer.from(text).toString('base64')}`,
  import: (url) => import(/* @vite-ignore */ url),
  revoke: () => {},
};
const HELPERS = fs.readFileSync(path.join(root, 'web/src/panel/starters/helpers.js'), 'utf8');

let core: EaselCore;
beforeAll(async () => {
  core = new EaselCore(await loadModule());
});


async function check(lab: number, source: string): Promise<CheckResult[]> {
  const checks = LAB_CHECKS.get(lab)!;
  const runner = new LabRunner(core);
  for (const name of checks.models ?? []) {
    runner.models.set(name, modelBytes(name));
  }
  for (const stage of checks.stages) {
    const error = await runner.load(stage, source, HELPERS, dataLoader);
    if (error) throw new Error(`${stage} did not load: ${error.message} (line ${error.line})`);
  }
  return runChecks(checks, runner);
}

const failing = (results: CheckResult[]) => results.filter((r) => !r.pass).map((r) => r.id);

/** The starter code a student is given for the lab, as the page gives it. */
function starter(lab: number): string {
  const dir = fs.readdirSync(path.join(root, 'web/src/labs')).find((d) => d.startsWith(`${String(lab).padStart(2, '0')}-`))!;
  return fs.readFileSync(path.join(root, 'web/src/labs', dir, 'starter.js'), 'utf8');
}

/**
 * How a check failed a seeded bug: in its own comparison; by the frame contract,
 * which names the value the stage got wrong (a depth outside 0..1, a 1/w of 0 from
 * behind the eye), as the lab's instructions require of it; or by a crash (the stage
 * did not load, threw, or did not finish), which proves nothing about the check.
 */
function caughtHow(r: CheckResult): 'comparison' | 'contract' | 'crash' | 'missed' {
  if (r.pass) return 'missed';
  if (!r.failure) return 'comparison';
  return r.failure === 'contract' ? 'contract' : 'crash';
}

for (const lab of testedLabs()) {
  describe(`lab ${lab}`, () => {
    it('fails its starter, run unchanged: the lab is not done before the student does it', async () => {
      const results = await check(lab, starter(lab));
      const failed = failing(results);
      console.log(`lab ${lab}: the starter fails ${failed.length} of ${results.length} checks (${failed.join(', ')})`);
      expect(failed.length).toBeGreaterThan(0);
    });

    it('passes the solution on every check, the same way twice', async () => {
      const results = await check(lab, solution(lab));
      for (const r of results) expect(r.pass, `${r.id}: ${r.detail}`).toBe(true);
      expect(results.map((r) => r.id)).toEqual(LAB_CHECKS.get(lab)!.checks.map((c) => c.id));
      // A timed check's numbers are measured: only its verdict repeats.
      const timed = new Set(LAB_CHECKS.get(lab)!.checks.filter((c) => c.timed).map((c) => c.id));
      const repeatable = (rs: CheckResult[]) => rs.map((r) => (timed.has(r.id) ? { id: r.id, pass: r.pass } : r));
      expect(repeatable(await check(lab, solution(lab)))).toEqual(repeatable(results));
    });

    const others = variantFiles(lab, 'right');
    it.skipIf(others.length === 0)(`passes every other correct answer on every check${others.length ? '' : ' (none written yet)'}`, async () => {
      for (const other of await otherSolutions(lab)) {
        for (const r of await check(lab, other.source)) expect(r.pass, `${other.name} (${other.differs}), ${r.id}: ${r.detail}`).toBe(true);
      }
    });

    it('catches every seeded bug with the check named for it, in its comparison or by the frame contract', async () => {
      const bugs = await seededBugs(lab);
      expect(bugs.length).toBeGreaterThanOrEqual(3);
      const ids = LAB_CHECKS.get(lab)!.checks.map((c) => c.id);
      const how = { comparison: 0, contract: 0, crash: 0, missed: 0 };
      for (const bug of bugs) {
        expect(ids, `${bug.name} names a check the lab has`).toContain(bug.caughtBy);
        const results = await check(lab, bug.source);
        const named = results.find((r) => r.id === bug.caughtBy)!;
        const caught = caughtHow(named);
        how[caught]++;
        expect(named.pass, `${bug.name} should fail ${bug.caughtBy}; failing: ${failing(results).join(', ') || 'none'}`).toBe(false);
        expect(caught, `${bug.name} crashed ${bug.caughtBy}, which is no catch: ${named.detail}`).not.toBe('crash');
        if (caught === 'comparison') expect(named.compared.length).toBeGreaterThan(20);
        expect(named.detail).toMatch(/\d/); // the numbers
      }
      console.log(`lab ${lab}: ${bugs.length} seeded bugs: ${how.comparison} caught in their check's comparison, ` +
                  `${how.contract} by the frame contract (the value named), ${how.crash} only by a crash, ${how.missed} missed`);
    });
  });
}
