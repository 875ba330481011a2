// The labs as the pages show them: each lab of the registry (checks.ts) with the
// text and starter code that sit in its folder (its figures are found by name
// there too, by the lab page). The check thread loads the registry, not these.
import type { StageName } from '../engine/core';
import type { Lab } from './define-lab';
import { LABS } from './checks';

export interface BuiltLab extends Lab {
  instructions: string;
  starters: Partial<Record<StageName, string>>;
}

export interface PlannedLab {
  number: number;
  title: string;
  paper?: string;
  summary: string;
}

const TEXTS = import.meta.glob<string>('./[0-9][0-9]-*/instructions.md', {
  query: '?raw',
  import: 'default',
  eager: true,
});
const STARTERS = import.meta.glob<string>('./[0-9][0-9]-*/starter.js', {
  query: '?raw',
  import: 'default',
  eager: true,
});

/** A lab with what its folder holds for the page; starter.js is the code its first stage's tab starts with. */
function withFolder(lab: Lab): BuiltLab {
  const text = TEXTS[`./${lab.key}/instructions.md`],
    starter = STARTERS[`./${lab.key}/starter.js`];
  if (text === undefined) throw new Error(`web/src/labs/${lab.key} has no instructions.md`);
  if (starter === undefined) throw new Error(`web/src/labs/${lab.key} has no starter.js`);
  return { ...lab, instructions: text, starters: { [lab.stages[0]]: starter } };
}

export const BUILT: readonly BuiltLab[] = LABS.map(withFolder);

/** The course's labs not built yet. */
export const PLANNED: readonly PlannedLab[] = [];

export function findLab(key: string): BuiltLab | undefined {
  return BUILT.find((lab) => lab.key === key || String(lab.number) === key.replace(/^0+/, ''));
}
