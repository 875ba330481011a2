// The graders' own test material, per lab in tests/labs/<nn>/:
//   solution.js   a correct stage, written as a student would write it
//   wrong-*.js    a seeded bug: the solution with a passage or two changed:
//                   export const changes = [[`passage of solution.js`, `what it becomes`]];
//   right-*.js    another correct answer, written otherwise (another loop order, the
//                 other textbook form of an algorithm), which every check must pass:
//                   export const differs = 'how it is written otherwise';
//                   export const changes = [...];
//   requirements.md  every behaviour the lab's instructions require, as a table:
//                   | requirement | checks | seeded bugs |
//                 each row names (in backticks) the checks that exercise it and the
//                 seeded bugs that break it alone; every bug must fail every check
//                 of its row.
// A bug or another answer is a change to the solution rather than a second copy of
// it, so each differs from the solution by exactly what it is about.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const labsDir = path.dirname(fileURLToPath(import.meta.url));

export interface SeededBug {
  name: string;
  /** The checks of its requirement, each of which must fail it. */
  caughtBy: string[];
  source: string;
}

export interface Requirement {
  requirement: string;
  checks: string[];
  bugs: string[];
}

/** The rows of the lab's requirements.md. */
export function requirements(lab: number): Requirement[] {
  const file = path.join(labsDir, pad(lab), 'requirements.md');
  const rows = fs.readFileSync(file, 'utf8').split('\n').filter((line) => line.startsWith('|')).slice(2);
  const named = (cell: string) => [...cell.matchAll(/`([^`]+)`/g)].map((m) => m[1]);
  return rows.map((line, i) => {
    const cells = line.split('|').slice(1, -1);
    if (cells.length !== 3) throw new Error(`${file}, row ${i + 1}: a row has three cells (requirement | checks | seeded bugs)`);
    return { requirement: cells[0].trim(), checks: named(cells[1]), bugs: named(cells[2]) };
  });
}

export function solution(lab: number): string {
  return fs.readFileSync(path.join(labsDir, pad(lab), 'solution.js'), 'utf8');
}

/** Every seeded bug of a lab, applied to its solution. */
export async function seededBugs(lab: number): Promise<SeededBug[]> {
  const rows = requirements(lab);
  return (await variants(lab, 'wrong')).map(({ name, source }) => {
    const row = rows.find((r) => r.bugs.includes(name));
    if (!row) throw new Error(`tests/labs/${pad(lab)}/${name}.js is in no row of requirements.md`);
    return { name, caughtBy: row.checks, source };
  });
}

/** Every other correct answer of a lab, applied to its solution. */
export async function otherSolutions(lab: number): Promise<OtherSolution[]> {
  return (await variants(lab, 'right')).map(({ name, exports, source }) => ({ name, differs: exports.differs as string, source }));
}

export interface OtherSolution {
  name: string;
  differs: string;
  source: string;
}

/** The names of the lab's `<kind>-*.js` files: seeded bugs, or other correct answers. */
export function variantFiles(lab: number, kind: 'wrong' | 'right'): string[] {
  return fs.readdirSync(path.join(labsDir, pad(lab))).filter((f) => f.startsWith(`${kind}-`) && f.endsWith('.js')).sort();
}

/** The lab's `<kind>-*.js` files, each applied to its solution. */
async function variants(lab: number, kind: 'wrong' | 'right') {
  const dir = path.join(labsDir, pad(lab));
  const right = solution(lab);
  return Promise.all(
    variantFiles(lab, kind).map(async (file) => {
      const exports = (await import(path.join(dir, file))) as { changes: [string, string][] } & Record<string, unknown>;
      let source = right;
      for (const [from, to] of exports.changes) {
        const at = source.indexOf(from);
        if (at < 0 || source.indexOf(from, at + 1) >= 0) throw new Error(`${file}: each passage to change must occur exactly once in solution.js`);
        source = source.slice(0, at) + to + source.slice(at + from.length);
      }
      return { name: file.replace(/\.js$/, ''), exports, source };
    }),
  );
}

/** The labs the site has, by their folders in web/src/labs/ (NN-name, the name the lab's key). */
export function labFolders(): { number: number; key: string }[] {
  const dir = path.join(labsDir, '../../web/src/labs');
  return fs.readdirSync(dir).filter((d) => /^\d\d-/.test(d)).sort().map((key) => ({ number: parseInt(key, 10), key }));
}

/** The stage a lab's solution is, by the name of its default export (export default function raster). */
export function solutionStage(lab: number): string {
  const name = /export default function (\w+)/.exec(solution(lab))?.[1];
  if (!name) throw new Error(`tests/labs/${pad(lab)}/solution.js has no export default function <stage>`);
  return name;
}

/** The labs that have grader tests here. */
export function testedLabs(): number[] {
  return fs.readdirSync(labsDir).filter((d) => /^\d\d$/.test(d)).map(Number).sort((a, b) => a - b);
}

function pad(n: number): string {
  return String(n).padStart(2, '0');
}
