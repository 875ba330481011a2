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
// Nothing here runs per frame.

/** The stage's own source, or the helpers module it imports. Line and column from 1. */
export interface LocatedError {
  message: string;
  line?: number;
  column?: number;
  module?: 'stage' | 'helpers';
}

/** `exports`: everything the stage's module exports, the default export among them. */
export type LoadResult<T> = { ok: true; value: T; modules: StageModules; exports: Record<string, unknown> } | { ok: false; error: LocatedError };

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
    return `${name}${String(e.message)}`;
  }
  return `uncaught ${typeof error === 'string' ? JSON.stringify(error) : String(error)}`;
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
    for (const [url, module] of [[modules.stageURL, 'stage'], [modules.helpersURL, 'helpers']] as const) {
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

/**
 * Where a module fails to parse. V8 rejects an import with a bare SyntaxError (no
 * position for a module made from text), so the text is parsed again with acorn,
 * the parser the panel checks with. Null when acorn accepts it.
 */
export async function syntaxErrorAt(source: string): Promise<{ line: number; column: number; message: string } | null> {
  const { parse } = await import('acorn');
  try {
    parse(source, { ecmaVersion: 'latest', sourceType: 'module' });
    return null;
  } catch (error) {
    const e = error as { message?: string; loc?: { line: number; column: number } };
    if (!e.loc) return null;
    return { line: e.loc.line, column: e.loc.column + 1, message: String(e.message ?? '').replace(/\s*\(\d+:\d+\)$/, '') };
  }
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
export async function loadStage(source: string, helpers: string, loader: ModuleLoader = blobLoader): Promise<LoadResult<StudentStage>> {
  const usesHelpers = /(['"])\.\/helpers\.js\1/.test(source);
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
        return { ok: false, error: await loadFailure(error, helpers, modules, 'helpers') };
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
      return { ok: false, error: await loadFailure(error, source, modules, 'stage') };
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
 * stack), a syntax error (located by parsing), or an import that could not link. */
async function loadFailure(error: unknown, text: string, modules: StageModules, module: 'stage' | 'helpers'): Promise<LocatedError> {
  const located = locateError(error, modules);
  located.message = plainURLs(located.message, modules);
  if (located.line !== undefined) return located;
  const where = module === 'helpers' ? { module } : {};
  if (error instanceof SyntaxError || (error as Error)?.name === 'SyntaxError') {
    const at = await syntaxErrorAt(text).catch(() => null);
    if (at) return { message: located.message, line: at.line, column: at.column, ...where };
  }
  return { ...located, ...where };
}

/** Messages name the modules as the student knows them, not by their Blob URLs. */
function plainURLs(message: string, modules: StageModules): string {
  let m = message;
  if (modules.helpersURL) m = m.split(modules.helpersURL).join(HELPERS_SPECIFIER);
  if (modules.stageURL) m = m.split(modules.stageURL).join('the stage');
  return m;
}
