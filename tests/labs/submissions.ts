// The graders' own test material, per lab in tests/labs/<nn>/:
//   solution.js   a correct stage, written as a student would write it
//   wrong-*.js    a seeded bug: the solution with a passage or two changed, and
//                 the check that must catch it:
//                   export const caughtBy = 'rotate-y';
//                   export const changes = [[`passage of solution.js`, `what it becomes`]];
// A bug is a change to the solution rather than a second copy of it, so each
// wrong submission differs from the right one by exactly the bug.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const labsDir = path.dirname(fileURLToPath(import.meta.url));

export interface SeededBug {
  name: string;
  caughtBy: string;
  source: string;
}

export function solution(lab: number): string {
  return fs.readFileSync(path.join(labsDir, pad(lab), 'solution.js'), 'utf8');
}

/** Every seeded bug of a lab, applied to its solution. */
export async function seededBugs(lab: number): Promise<SeededBug[]> {
  const dir = path.join(labsDir, pad(lab));
  const right = solution(lab);
  const files = fs.readdirSync(dir).filter((f) => /^wrong-.*\.js$/.test(f)).sort();
  return Promise.all(
    files.map(async (file) => {
      const { caughtBy, changes } = (await import(path.join(dir, file))) as { caughtBy: string; changes: [string, string][] };
      let source = right;
      for (const [from, to] of changes) {
        const at = source.indexOf(from);
        if (at < 0 || source.indexOf(from, at + 1) >= 0) throw new Error(`${file}: each passage to change must occur exactly once in solution.js`);
        source = source.slice(0, at) + to + source.slice(at + from.length);
      }
      return { name: file.replace(/\.js$/, ''), caughtBy, source };
    }),
  );
}

/** The labs that have grader tests here. */
export function testedLabs(): number[] {
  return fs.readdirSync(labsDir).filter((d) => /^\d\d$/.test(d)).map(Number).sort((a, b) => a - b);
}

function pad(n: number): string {
  return String(n).padStart(2, '0');
}
