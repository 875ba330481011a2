// All of a student's code for a lab as one JSON file, and reading one back:
//
//   { "format": "easel-code", "version": 1, "lab": "demo", "savedAt": "2025-...Z",
//     "stages": { "object": "...", "raster": "...", "helpers": "..." } }
//
// Reading checks the file and every field, takes what it can, and says exactly
// what it could not read. Nothing read from a file ever runs by itself.
import { TABS, type TabName } from './tabs';

export const CODE_FORMAT = 'easel-code';
export const CODE_VERSION = 1;
/** A stage's text longer than this is not code a student typed. */
export const MAX_SOURCE_CHARS = 1_000_000;
/** A code file bigger than this is not one: six stages of MAX_SOURCE_CHARS each
 * take 6 MB (12 MB in two-byte characters). Refused before it is read. */
export const MAX_CODE_FILE_BYTES = 16 * 2 ** 20;

export type CodeByTab = Partial<Record<TabName, string>>;

export interface CodeFile {
  format: typeof CODE_FORMAT;
  version: typeof CODE_VERSION;
  lab: string;
  savedAt: string;
  stages: CodeByTab;
}

export function writeCodeFile(lab: string, code: CodeByTab, now = new Date()): string {
  const stages: CodeByTab = {};
  for (const tab of TABS) if (typeof code[tab] === 'string') stages[tab] = code[tab];
  const file: CodeFile = { format: CODE_FORMAT, version: CODE_VERSION, lab, savedAt: now.toISOString(), stages };
  return `${JSON.stringify(file, null, 2)}\n`;
}

export function codeFileName(lab: string, now = new Date()): string {
  const day = now.toISOString().slice(0, 10);
  return `easel-${lab}-code-${day}.json`;
}

export interface ReadResult {
  /** The tabs read from the file. */
  code: CodeByTab;
  /** Each thing that could not be read, and what was kept instead. */
  problems: string[];
  /** Things worth knowing that did not stop the import (another lab, an old date). */
  notes: string[];
}

export function readCodeFile(text: string, lab: string): ReadResult {
  const result: ReadResult = { code: {}, problems: [], notes: [] };
  const refuse = (why: string) => {
    result.problems.push(`${why}; kept all your current code`);
    return result;
  };
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (error) {
    return refuse(`The file is not JSON (${error instanceof Error ? error.message : String(error)})`);
  }
  if (!isRecord(data)) return refuse('The file is not an Easel code file (its top level is not an object)');
  if (data.format !== CODE_FORMAT) {
    return refuse(`The file is not an Easel code file (format is ${describe(data.format)}, expected "${CODE_FORMAT}")`);
  }
  if (data.version !== CODE_VERSION) {
    if (typeof data.version === 'number' && data.version > CODE_VERSION) {
      result.notes.push(
        `The file is version ${data.version}, newer than this page reads (${CODE_VERSION}); read what matched version ${CODE_VERSION}`,
      );
    } else {
      return refuse(`version is ${describe(data.version)}, expected ${CODE_VERSION}`);
    }
  }
  if (typeof data.lab !== 'string')
    result.notes.push(`lab is ${describe(data.lab)}, not text; read it as this lab (${lab})`);
  else if (data.lab !== lab)
    result.notes.push(`The file was saved from lab "${data.lab}"; its code goes into this lab ("${lab}")`);
  if (data.savedAt !== undefined && (typeof data.savedAt !== 'string' || Number.isNaN(Date.parse(data.savedAt)))) {
    result.notes.push(`savedAt is ${describe(data.savedAt)}, not a date; ignored`);
  }
  if (!isRecord(data.stages)) return refuse(`stages is ${describe(data.stages)}, not an object of texts`);

  for (const [key, value] of Object.entries(data.stages)) {
    if (!(TABS as readonly string[]).includes(key)) {
      result.problems.push(`stages.${key} is not a stage of this lab (${TABS.join(', ')}); ignored`);
      continue;
    }
    const tab = key as TabName;
    if (typeof value !== 'string') {
      result.problems.push(`stages.${tab} is not text (it is ${describe(value)}); kept your current ${tab} code`);
    } else if (value.length > MAX_SOURCE_CHARS) {
      result.problems.push(
        `stages.${tab} is ${value.length.toLocaleString('en-US')} characters, more than the ${MAX_SOURCE_CHARS.toLocaleString('en-US')} a stage may have; kept your current ${tab} code`,
      );
    } else {
      result.code[tab] = value;
    }
  }
  return result;
}

/** One sentence for the panel about an import. */
export function importSummary(result: ReadResult, fileName: string): string {
  const read = TABS.filter((t) => result.code[t] !== undefined);
  const parts: string[] = [];
  parts.push(
    read.length
      ? `Imported ${read.join(', ')} from ${fileName}; press Run to use it.`
      : `Nothing imported from ${fileName}.`,
  );
  for (const p of result.problems) parts.push(`${p}.`);
  for (const n of result.notes) parts.push(`${n}.`);
  return parts.join(' ');
}

function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function describe(v: unknown): string {
  if (v === undefined) return 'missing';
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'a list';
  if (typeof v === 'string') return JSON.stringify(v.length > 40 ? `${v.slice(0, 40)}…` : v);
  if (typeof v === 'object') return 'an object';
  return typeof v === 'number' ? `the number ${v}` : String(v);
}
