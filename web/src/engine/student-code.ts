// A student's stage as the render thread loads it: two ES modules made from the
// editor's text, the stage and the helpers it may import as './helpers.js', and
// where in that text an error happened.
//
// The stage is imported exactly as written, except that its './helpers.js'
// specifier becomes the URL the helpers were given (a Blob URL in the browser):
// modules made from text have no folder for a relative specifier to resolve in.
// Lines stay where they were; on a line with the specifier, columns after it moved
// by the difference in length, and are moved back when an error is reported.
//
// Before anything is imported, both modules are parsed: a module that does not
// parse, or that imports what the site's policy refuses, goes no further (refusal).
//
// Nothing here runs per frame.
import { parse, type Node, type Program } from 'acorn';

/** The stage's own source, or the helpers module it imports. Line and column from 1. */
export interface LocatedError {
  message: string;
  line?: number;
  column?: number;
  module?: 'stage' | 'helpers';
}

/** `exports`: everything the stage's module exports, the default export among them. */
export type LoadResult<T> =
  { ok: true; value: T; modules: StageModules; exports: Record<string, unknown> } | { ok: false; error: LocatedError };

export const HELPERS_SPECIFIER = './helpers.js';

/** On `line`, columns from `after` on (in the rewritten text) are `delta` too far right. */
export interface ColumnShift {
  line: number;
  after: number;
  delta: number;
}

/** Where a loaded stage's code lives: what an error's stack frames point at. */
export interface StageModules {
  stageURL: string;
  helpersURL: string | null;
  shifts: ColumnShift[];
}

/** Replaces every './helpers.js' string literal with `url`, in quotes of the same kind. */
export function rewriteHelpers(source: string, url: string): { source: string; shifts: ColumnShift[] } {
  const shifts: ColumnShift[] = [];
  const delta = url.length - HELPERS_SPECIFIER.length;
  let line = 1;
  let lineStart = 0; // index in `source` where `line` starts
  let scanned = 0;
  let moved = 0; // shift so far on `line`
  const out = source.replace(/(['"])\.\/helpers\.js\1/g, (match, quote: string, at: number) => {
    for (let i = source.indexOf('\n', scanned); i >= 0 && i < at; i = source.indexOf('\n', i + 1)) {
      line++;
      lineStart = i + 1;
      moved = 0;
    }
    scanned = at;
    // Columns from 1; the literal's closing quote ends at this column in the new text.
    const end = at - lineStart + 1 + moved + match.length + delta;
    moved += delta;
    shifts.push({ line, after: end, delta });
    return `${quote}${url}${quote}`;
  });
  return { source: out, shifts };
}

/** A column of the rewritten text, as the student's text has it. */
export function originalColumn(shifts: ColumnShift[], line: number, column: number): number {
  let c = column;
  for (const s of shifts) if (s.line === line && column >= s.after) c -= s.delta;
  return c;
}

/** An error's message as the panel shows it: the type named unless it is a plain Error. */
export function errorMessage(error: unknown): string {
  if (error instanceof Error || (typeof error === 'object' && error !== null && 'message' in error)) {
    const e = error as Error;
    const name = typeof e.name === 'string' && e.name && e.name !== 'Error' ? `${e.name}: ` : '';
    return `${name}${text(e.message)}`;
  }
  return `uncaught ${typeof error === 'string' ? JSON.stringify(error) : text(error)}`;
}

/** A value as text, also one that String() refuses (an object with no prototype). */
function text(value: unknown): string {
  try {
    return String(value);
  } catch {
    return Object.prototype.toString.call(value);
  }
}

/**
 * Where a thrown error happened in the student's code: the innermost stack frame
 * that points into the stage's module or the helpers module (V8 writes frames as
 * "at name (url:line:column)" or "at url:line:column"). No line when no frame does.
 */
export function locateError(error: unknown, modules: StageModules): LocatedError {
  const message = errorMessage(error);
  const stack = typeof error === 'object' && error !== null ? (error as { stack?: unknown }).stack : undefined;
  if (typeof stack !== 'string') return { message };
  for (const text of stack.split('\n')) {
    for (const [url, module] of [
      [modules.stageURL, 'stage'],
      [modules.helpersURL, 'helpers'],
    ] as const) {
      if (!url) continue;
      const at = text.indexOf(`${url}:`);
      if (at < 0) continue;
      const m = /^:(\d+):(\d+)/.exec(text.slice(at + url.length));
      if (!m) continue;
      const line = Number(m[1]);
      const column = Number(m[2]);
      if (module === 'helpers') return { message, line, column, module };
      return { message, line, column: originalColumn(modules.shifts, line, column) };
    }
  }
  return { message };
}

/** Which of the two modules a text is. */
export type ModuleKind = 'stage' | 'helpers';

/** A module's text as acorn reads it: the parser of the panel's check and of the
 * render thread's, so both find the same errors. */
export type Parsed = { ok: true; program: Program } | { ok: false; error: LocatedError };

// acorn's SyntaxError carries loc { line (from 1), column (from 0) } and repeats it
// at the end of the message: "Unexpected token (3:4)".
export function parseModule(source: string): Parsed {
  try {
    return { ok: true, program: parse(source, { ecmaVersion: 'latest', sourceType: 'module', locations: true }) };
  } catch (error) {
    const e = error as { message?: string; loc?: { line: number; column: number } };
    const message = String(e.message ?? error).replace(/\s*\(\d+:\d+\)$/, '');
    return { ok: false, error: e.loc ? { message, line: e.loc.line, column: e.loc.column + 1 } : { message } };
  }
}

type AnyNode = Node & { source?: { value?: unknown } | null };

/** Every node of the tree, depth first, in source order. */
function* nodes(node: AnyNode): Generator<AnyNode> {
  yield node;
  for (const value of Object.values(node)) {
    for (const child of Array.isArray(value) ? value : [value]) {
      if (child && typeof child === 'object' && typeof (child as Node).type === 'string')
        yield* nodes(child as AnyNode);
    }
  }
}

/** What a node imports from elsewhere: the specifier, 'import()' for a dynamic
 * import (whose URL is known only when it runs), or null for no import. */
function importedBy(node: AnyNode): string | null {
  if (node.type === 'ImportExpression') return 'import()';
  const declares =
    node.type === 'ImportDeclaration' || node.type === 'ExportAllDeclaration' || node.type === 'ExportNamedDeclaration';
  return declares && node.source ? String(node.source.value) : null;
}

const MAY_IMPORT: Record<ModuleKind, string> = {
  stage: `a stage may import only from '${HELPERS_SPECIFIER}' (the helpers tab), with an import declaration`,
  helpers: 'helpers.js cannot import other modules: keep everything it needs in this file',
};

/**
 * The first import in a module that the site's policy refuses, where it is written.
 * A stage may import './helpers.js' and nothing else; the helpers module, nothing.
 * Imports are syntax, not calls, so this is where they are confined, in the panel
 * and again in the thread that loads the module (confine.ts confines the calls).
 */
export function refusedImport(program: Program, kind: ModuleKind): LocatedError | null {
  for (const node of nodes(program as AnyNode)) {
    const specifier = importedBy(node);
    if (specifier === null || (kind === 'stage' && specifier === HELPERS_SPECIFIER)) continue;
    const what = specifier === 'import()' ? 'import()' : `importing '${specifier}'`;
    const at = node.loc!.start;
    return {
      message: `${what} is blocked by the site's policy: ${MAY_IMPORT[kind]}`,
      line: at.line,
      column: at.column + 1,
    };
  }
  return null;
}

/** Why a module must not load: it does not parse (what the parser cannot read is not
 * run, even where the browser could), or it imports what the policy refuses. */
function refusal(source: string, kind: ModuleKind): LocatedError | null {
  const parsed = parseModule(source);
  return parsed.ok ? refusedImport(parsed.program, kind) : parsed.error;
}

/** How modules are made from text and imported: Blob URLs in the browser. */
export interface ModuleLoader {
  url(text: string): string;
  import(url: string): Promise<Record<string, unknown>>;
  /** Frees a URL once its module is imported (a module, once loaded, stays). */
  revoke(url: string): void;
}

export const blobLoader: ModuleLoader = {
  url: (text) => URL.createObjectURL(new Blob([text], { type: 'text/javascript' })),
  import: (url) => import(/* @vite-ignore */ url),
  revoke: (url) => URL.revokeObjectURL(url),
};

export type StudentStage = (frame: unknown) => unknown;

/**
 * Loads a stage: the helpers module first (when the stage imports it), then the
 * stage, whose default export must be a function. Each load makes fresh modules,
 * so state a module keeps starts again with each Run.
 */
export async function loadStage(
  source: string,
  helpers: string,
  loader: ModuleLoader = blobLoader,
): Promise<LoadResult<StudentStage>> {
  const refused = refusal(source, 'stage');
  if (refused) return { ok: false, error: refused };
  const usesHelpers = /(['"])\.\/helpers\.js\1/.test(source);
  if (usesHelpers) {
    const helpersRefused = refusal(helpers, 'helpers');
    if (helpersRefused) return { ok: false, error: { ...helpersRefused, module: 'helpers' } };
  }
  let helpersURL: string | null = null;
  const urls: string[] = [];
  try {
    if (usesHelpers) {
      helpersURL = loader.url(helpers);
      urls.push(helpersURL);
      try {
        await loader.import(helpersURL);
      } catch (error) {
        const modules: StageModules = { stageURL: '', helpersURL, shifts: [] };
        return { ok: false, error: loadFailure(error, modules, 'helpers') };
      }
    }
    const rewritten = helpersURL ? rewriteHelpers(source, helpersURL) : { source, shifts: [] };
    const stageURL = loader.url(rewritten.source);
    urls.push(stageURL);
    const modules: StageModules = { stageURL, helpersURL, shifts: rewritten.shifts };
    let namespace: Record<string, unknown>;
    try {
      namespace = await loader.import(stageURL);
    } catch (error) {
      return { ok: false, error: loadFailure(error, modules, 'stage') };
    }
    const stage = namespace.default;
    if (typeof stage !== 'function') {
      const message =
        stage === undefined
          ? 'the stage has no default export: write export default function stage(frame) { ... }'
          : `the default export is ${typeof stage}, not a function: write export default function stage(frame) { ... }`;
      return { ok: false, error: { message } };
    }
    return { ok: true, value: stage as StudentStage, modules, exports: namespace };
  } finally {
    for (const url of urls) loader.revoke(url);
  }
}

/** An import that failed: an error thrown by the module's top level (located by its
 * stack), or an import that could not link. Syntax errors never get here: the module
 * was parsed before it was imported (refusal). */
function loadFailure(error: unknown, modules: StageModules, module: 'stage' | 'helpers'): LocatedError {
  const located = locateError(error, modules);
  located.message = plainURLs(located.message, modules);
  return located.line === undefined && module === 'helpers' ? { ...located, module } : located;
}

/** Messages name the modules as the student knows them, not by their Blob URLs. */
function plainURLs(message: string, modules: StageModules): string {
  let m = message;
  if (modules.helpersURL) m = m.split(modules.helpersURL).join(HELPERS_SPECIFIER);
  if (modules.stageURL) m = m.split(modules.stageURL).join('the stage');
  return m;
}
