// The graders tested like code, in Node on the real module, for every lab with
// material in tests/labs/:
// - its starter, run unchanged, fails (lab 13's on its frame time only, some 12
//   times the reference's against 2.5 allowed);
// - its solution, and every other correct answer written otherwise, pass every
//   check, and the same checks run twice give the same numbers (seeded inputs);
// - its requirements.md names, for every behaviour its instructions require, the
//   checks that exercise it and the seeded bugs that break it, and every check
//   exercises some requirement;
// - each seeded bug fails every check of its requirement, in that check's
//   comparison or by the frame contract naming the wrong value; a stage that throws
//   or does not finish there is a crash, and no catch.
import { beforeAll, describe, expect, it } from 'vitest';
import { createHash } from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { EaselCore } from '../../web/src/engine/core';
import type { CheckResult } from '../../web/src/labs/lab-check';
import { LAB_CHECKS } from '../../web/src/labs/checks';
import { otherSolutions, requirements, seededBugs, solution, testedLabs, variantFiles } from '../labs/submissions';
import { checkLab } from './lab-check-run';
import { loadModule, root } from './module';

let core: EaselCore;
beforeAll(async () => {
  core = new EaselCore(await loadModule());
});

const check = (lab: number, source: string) => checkLab(core, lab, source);

/** A result with its pictures as one digest: the same bytes give the same digest, and comparing it is quick. */
function withPictureDigest(r: CheckResult): CheckResult | (Omit<CheckResult, 'picture'> & { picture: string }) {
  if (!r.picture) return r;
  const { yours, reference, diff, width, height } = r.picture;
  const hash = createHash('sha256').update(`${width}x${height}`);
  for (const bytes of [yours, reference, diff])
    hash.update(new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength));
  return { ...r, picture: hash.digest('hex') };
}

const failing = (results: CheckResult[]) => results.filter((r) => !r.pass).map((r) => r.id);

/** The starter code a student is given for the lab, as the page gives it. */
function starter(lab: number): string {
  const dir = fs
    .readdirSync(path.join(root, 'web/src/labs'))
    .find((d) => d.startsWith(`${String(lab).padStart(2, '0')}-`))!;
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
      const timed = new Set(
        LAB_CHECKS.get(lab)!
          .checks.filter((c) => c.timed)
          .map((c) => c.id),
      );
      const repeatable = (rs: CheckResult[]) =>
        rs.map((r) => (timed.has(r.id) ? { id: r.id, pass: r.pass } : withPictureDigest(r)));
      expect(repeatable(await check(lab, solution(lab)))).toEqual(repeatable(results));
    });

    const others = variantFiles(lab, 'right');
    it.skipIf(others.length === 0)(
      `passes every other correct answer on every check${others.length ? '' : ' (none written yet)'}`,
      async () => {
        const answers = await otherSolutions(lab);
        for (const other of answers) {
          for (const r of await check(lab, other.source))
            expect(r.pass, `${other.name} (${other.differs}), ${r.id}: ${r.detail}`).toBe(true);
        }
        console.log(
          `lab ${lab}: the solution and ${answers.length} other correct answers pass every check (${answers.map((a) => a.differs).join('; ')})`,
        );
      },
    );

    it('lists every requirement of its instructions with the checks that exercise it and a bug that breaks it', () => {
      const rows = requirements(lab);
      const ids = LAB_CHECKS.get(lab)!.checks.map((c) => c.id);
      const files = variantFiles(lab, 'wrong').map((f) => f.replace(/\.js$/, ''));
      for (const row of rows) {
        expect(row.checks.length, `"${row.requirement}" names a check`).toBeGreaterThan(0);
        for (const id of row.checks) expect(ids, `"${row.requirement}" names a check the lab has`).toContain(id);
        for (const bug of row.bugs) expect(files, `"${row.requirement}" names a bug in tests/labs`).toContain(bug);
      }
      for (const id of ids)
        expect(
          rows.some((r) => r.checks.includes(id)),
          `check ${id} exercises some requirement`,
        ).toBe(true);
      const unbroken = rows.filter((r) => r.bugs.length === 0).map((r) => r.requirement);
      console.log(`lab ${lab}: ${rows.length} requirements, ${unbroken.length} without a seeded bug`);
      expect(unbroken).toEqual([]);
    });

    it('catches every seeded bug with each check of its requirement, in its comparison or by the frame contract', async () => {
      const bugs = await seededBugs(lab);
      expect(bugs.length).toBeGreaterThanOrEqual(3);
      const how = { comparison: 0, contract: 0, crash: 0, missed: 0 };
      for (const bug of bugs) {
        const results = await check(lab, bug.source);
        for (const id of bug.caughtBy) {
          const named = results.find((r) => r.id === id)!;
          const caught = caughtHow(named);
          how[caught]++;
          expect(named.pass, `${bug.name} should fail ${id}; failing: ${failing(results).join(', ') || 'none'}`).toBe(
            false,
          );
          expect(caught, `${bug.name} crashed ${id}, which is no catch: ${named.detail}`).not.toBe('crash');
          if (caught === 'comparison') expect(named.compared.length).toBeGreaterThan(20);
          expect(named.detail).toMatch(/\d/); // the numbers
        }
      }
      console.log(
        `lab ${lab}: ${bugs.length} seeded bugs, each failing the checks of its requirement: ${how.comparison} failures in a check's comparison, ` +
          `${how.contract} by the frame contract (the value named), ${how.crash} only by a crash, ${how.missed} missed`,
      );
    });
  });
}

describe('messages a student can act on', () => {
  it('tells a stage that left its vertices untouched so, not that its transform is the identity', async () => {
    const nothing = (stage: string) => `export default function ${stage}(frame) {}\n`;
    const [scale] = await checkLab(core, 1, nothing('object'), ['scale']);
    expect(scale.pass).toBe(false);
    expect(scale.detail).toMatch(
      /your stage left probe \d+'s corners where they were handed to it, so it applied no transform; the reference's is \[/,
    );
    const [rotation] = await checkLab(core, 3, nothing('world'), ['rotation']);
    expect(rotation.detail).toMatch(/your stage left probe \d+'s corners where they were handed to it/);
    // A transform that is wrong is shown as the transform it is.
    const [wrong] = await checkLab(core, 1, (await seededBugs(1)).find((b) => b.name === 'wrong-degrees')!.source, [
      'rotate-x',
    ]);
    expect(wrong.detail).toMatch(/the corners show your transform \[/);
  });

  it('says whether a wireframe differs in its outline or only in its inner edges', async () => {
    const dropped = (await seededBugs(9)).find((b) => b.name === 'wrong-drops-straddling')!;
    const [outline] = await checkLab(core, 9, dropped.source, ['behind-the-eye']);
    expect(outline.detail).toMatch(/the outline differs: \d+ pixels are inside your polygons and not the reference's/);
    // The same polygons, each cut into triangles fanned from the middle of its first edge.
    const fan = 'for (let i = 1; i + 1 < n; i++) emit(polygon[0], polygon[i], polygon[i + 1], t);';
    const fromEdge = `if (n > 3) {
    const m = newVertex(polygon[0], polygon[1], 0.5);
    for (let i = 1; i + 1 < n; i++) emit(m, polygon[i], polygon[i + 1], t);
    emit(m, polygon[n - 1], polygon[0], t);
  } else ${fan}`;
    expect(solution(9)).toContain(fan);
    const [inner] = await checkLab(core, 9, solution(9).replace(fan, fromEdge), ['behind-the-eye']);
    expect(inner.pass).toBe(false);
    expect(inner.detail).toMatch(/the outline is the reference's: only the inner edges differ/);
  });
});
