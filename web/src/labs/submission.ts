// What a teacher grades: a student's exported code file (the panel's format,
// panel/code-file.ts) or one stage's .js file, read into the code a lab checks.
// helpers.js comes from the file when it has one, else it is the starter's.
import { STAGES, type StageName } from '../engine/core';
import { CODE_FORMAT, readCodeFile } from '../panel/code-file';
import { HELPERS } from '../panel/helpers-starter';
import type { LabCode } from './check-protocol';

export interface LabStages {
  stages: readonly string[];
  key: string;
}

export type Submission = { ok: true; code: LabCode; notes: string[] } | { ok: false; error: string };

export function readSubmission(text: string, lab: LabStages): Submission {
  const json = looksLikeJSON(text);
  if (!json) {
    if (lab.stages.length !== 1)
      return {
        ok: false,
        error: `a single .js file can hold one stage; lab ${lab.key} checks ${lab.stages.join(' and ')}: export a code file`,
      };
    const other = otherStageNamed(text, lab);
    if (other)
      return {
        ok: false,
        error: `the file exports a ${other} stage (export default function ${other}), and lab ${lab.key} checks the ${lab.stages[0]} stage: is it the file of another lab?`,
      };
    return { ok: true, code: { stages: { [lab.stages[0]]: text }, helpers: HELPERS }, notes: [] };
  }
  const read = readCodeFile(text, lab.key);
  if (!Object.keys(read.code).length) return { ok: false, error: read.problems.join('; ') || 'the file holds no code' };
  const missing = lab.stages.filter((s) => read.code[s as keyof typeof read.code] === undefined);
  if (missing.length) {
    const held = STAGES.filter((s) => read.code[s] !== undefined);
    const holds = held.length ? `; it holds the ${held.join(' and ')} stage${held.length > 1 ? 's' : ''}` : '';
    return {
      ok: false,
      error: `the file has no ${missing.join(' or ')} stage, which lab ${lab.key} checks${holds}${read.notes.length ? ` (${read.notes.join('; ')})` : ''}`,
    };
  }
  const stages = Object.fromEntries(lab.stages.map((s) => [s, read.code[s as keyof typeof read.code]!]));
  return {
    ok: true,
    code: { stages, helpers: read.code.helpers ?? HELPERS },
    notes: [...read.problems, ...read.notes],
  };
}

/** The stage a .js file's default export is named for (export default function raster), when it is not the lab's. */
function otherStageNamed(text: string, lab: LabStages): StageName | undefined {
  const name = /export\s+default\s+(?:async\s+)?function\s*\*?\s*([A-Za-z_$][\w$]*)/.exec(text)?.[1];
  return STAGES.find((s) => s === name && !lab.stages.includes(s));
}

/** A code file starts with {; a stage never does. */
function looksLikeJSON(text: string): boolean {
  const start = text.trimStart();
  return start.startsWith('{') && start.includes(`"${CODE_FORMAT}"`);
}
