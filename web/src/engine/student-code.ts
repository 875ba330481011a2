// A student's stage as the render thread loads it: ES modules made from text (the
// stage, the helpers it may import as './helpers.js', and the read-only modules its
// lab gives it, such as './coverage.js'), and where in the student's text an error
// happened.
//
// The stage is imported exactly as written, except that each './helpers.js' or
// given module's specifier becomes the URL that module was given (a Blob URL in the
// browser): modules made from text have no folder for a relative specifier to
// resolve in. Lines stay where they were; on a line with a specifier, columns after
// it moved by the difference in length, and are moved back when an error is
// reported.
//
// Before anything is imported, every module is parsed: a module that does not
// parse, or that imports what the site's policy refuses, goes no further (refusal).
//
// Nothing here runs per frame.
import { parse, type Node, type Program } from 'acorn';

/** Where in the student's text: the stage's own source, or the helpers module it
 * imports (a given module is not theirs to edit: an error there is located at the
 * student's call into it, and the message names the given module's line). Line and
 * column from 1. */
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

/** The modules a lab gives its stages, read only, by file name ('coverage.js'):
 * the text of each. A stage imports one as './coverage.js'; none imports anything. */
export type GivenModules = Readonly<Record<string, string>>;

/** A page that gives no modules: the demo, and the labs whose stages are all the student's. */
export const NO_GIVEN: GivenModules = Object.freeze({});

/** How a stage imports a given module: its file name, from the stage's own folder. */
export function givenSpecifier(name: string): string {
  return `./${name}`;
}

/** Why `given` is not a set of given modules (names such as 'coverage.js', each with
 * its text), or null: checked where it enters a thread (house rule 4). */
export function givenProblem(given: unknown): string | null {
  if (typeof given !== 'object' || given === null || Array.isArray(given))
    return 'the given modules must be an object of file names and texts';
  for (const [name, text] of Object.entries(given)) {
    if (!/^[a-z][a-z0-9-]*\.js$/.test(name) || givenSpecifier(name) === HELPERS_SPECIFIER)
      return `${JSON.stringify(name)} cannot name a given module: write a file name such as 'coverage.js', not helpers.js`;
    if (typeof text !== 'string') return `the given module ${name} must be text`;
  }
  return null;
}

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
  /** The given modules the stage imports, URL by file name. */
  givenURLs: Readonly<Record<string, string>>;
  shifts: ColumnShift[];
}

/** Whether `source` holds `specifier` as a string literal, in either quotes. */
function mentions(source: string, specifier: string): boolean {
  return source.includes(`'${specifier}'`) || source.includes(`"${specifier}"`);
}

/** Replaces every string literal that is one of `urls`' specifiers with its URL, in
 * quotes of the same kind. */
export function rewriteImports(
  source: string,
  urls: Readonly<Record<string, string>>,
): { source: string; shifts: ColumnShift[] } {
  const specifiers = Object.keys(urls);
  if (!specifiers.length) return { source, shifts: [] };
  // Specifiers are './helpers.js' and './name.js' (givenProblem): only the dots need escaping.
  const literal = new RegExp(`(['"])(${specifiers.map((s) => s.replaceAll('.', '\\.')).join('|')})\\1`, 'g');
  const shifts: ColumnShift[] = [];
  let line = 1;
  let lineStart = 0; // index in `source` where `line` starts
  let scanned = 0;
  let moved = 0; // shift so far on `line`
  const out = source.replace(literal, (match, quote: string, specifier: string, at: number) => {
    for (let i = source.indexOf('\n', scanned); i >= 0 && i < at; i = source.indexOf('\n', i + 1)) {
      line++;
      lineStart = i + 1;
      moved = 0;
    }
    scanned = at;
    const url = urls[specifier];
    const delta = url.length - specifier.length;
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

/** A stack frame's place in one of the loaded modules. */
interface FramePlace {
  module: 'stage' | 'helpers' | 'given';
  /** The given module's file name ('' for the student's own modules). */
  name: string;
  line: number;
  column: number;
}

/** Which loaded module a stack frame's text points into (V8 writes frames as
 * "at name (url:line:column)" or "at url:line:column"), or null for none. */
function placeOf(frame: string, modules: StageModules): FramePlace | null {
  const candidates: [string | null, FramePlace['module'], string][] = [
    [modules.stageURL, 'stage', ''],
    [modules.helpersURL, 'helpers', ''],
    ...Object.entries(modules.givenURLs).map(([name, url]): [string, 'given', string] => [url, 'given', name]),
  ];
  for (const [url, module, name] of candidates) {
    if (!url) continue;
    const at = frame.indexOf(`${url}:`);
    if (at < 0) continue;
    const m = /^:(\d+):(\d+)/.exec(frame.slice(at + url.length));
    if (m) return { module, name, line: Number(m[1]), column: Number(m[2]) };
  }
  return null;
}

/**
 * Where a thrown error happened in the student's code: the innermost stack frame
 * that points into the stage's module or the helpers module. A frame in a given
 * module is passed over, and named in the message: the fault is in what the
 * student's code handed it. No line when no frame points into their code.
 */
export function locateError(error: unknown, modules: StageModules): LocatedError {
  const message = errorMessage(error);
  const stack = typeof error === 'object' && error !== null ? (error as { stack?: unknown }).stack : undefined;
  if (typeof stack !== 'string') return { message };
  let given: FramePlace | null = null;
  for (const text of stack.split('\n')) {
    const place = placeOf(text, modules);
    if (!place) continue;
    if (place.module === 'given') {
      given ??= place;
      continue;
    }
    const said = given ? `${message} (${inGiven(given)}, called from here)` : message;
    if (place.module === 'helpers') return { message: said, line: place.line, column: place.column, module: 'helpers' };
    return { message: said, line: place.line, column: originalColumn(modules.shifts, place.line, place.column) };
  }
  return given ? { message: `${message} (${inGiven(given)})` } : { message };
}

function inGiven(place: FramePlace): string {
  return `in the given ${place.name}, line ${place.line}`;
}

/** Which kind of module a text is: the student's stage or helpers, or a lab's given module. */
export type ModuleKind = 'stage' | 'helpers' | 'given';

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

/** What a module of this kind may import, as the refusal says it. */
function mayImport(kind: ModuleKind, given: readonly string[]): string {
  if (kind === 'helpers') return 'helpers.js cannot import other modules: keep everything it needs in this file';
  if (kind === 'given') return 'a given module imports nothing';
  const named = given.map((name) => ` or from '${givenSpecifier(name)}' (given by the lab, read only)`).join('');
  return `a stage may import only from '${HELPERS_SPECIFIER}' (the helpers tab)${named}, with an import declaration`;
}

/**
 * The first import in a module that the site's policy refuses, where it is written.
 * A stage may import './helpers.js' and the modules its page gives (`given`, file
 * names), and nothing else; the helpers module and a given module, nothing.
 * Imports are syntax, not calls, so this is where they are confined, in the panel
 * and again in the thread that loads the module (confine.ts confines the calls).
 */
export function refusedImport(program: Program, kind: ModuleKind, given: readonly string[] = []): LocatedError | null {
  const allowed = kind === 'stage' ? [HELPERS_SPECIFIER, ...given.map(givenSpecifier)] : [];
  for (const node of nodes(program as AnyNode)) {
    const specifier = importedBy(node);
    if (specifier === null || allowed.includes(specifier)) continue;
    const what = specifier === 'import()' ? 'import()' : `importing '${specifier}'`;
    const at = node.loc!.start;
    return {
      message: `${what} is blocked by the site's policy: ${mayImport(kind, given)}`,
      line: at.line,
      column: at.column + 1,
    };
  }
  return null;
}

/** Why a module must not load: it does not parse (what the parser cannot read is not
 * run, even where the browser could), or it imports what the policy refuses. */
function refusal(source: string, kind: ModuleKind, given: readonly string[] = []): LocatedError | null {
  const parsed = parseModule(source);
  return parsed.ok ? refusedImport(parsed.program, kind, given) : parsed.error;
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
 * Loads a stage: the helpers module and the given modules it imports first, then
 * the stage, whose default export must be a function. `given` is the page's (a
 * lab's definition), never the student's text. Each load makes fresh modules, so
 * state a module keeps starts again with each Run.
 */
export async function loadStage(
  source: string,
  helpers: string,
  given: GivenModules,
  loader: ModuleLoader = blobLoader,
): Promise<LoadResult<StudentStage>> {
  const refused = refusal(source, 'stage', Object.keys(given));
  if (refused) return { ok: false, error: refused };
  const usesHelpers = mentions(source, HELPERS_SPECIFIER);
  if (usesHelpers) {
    const helpersRefused = refusal(helpers, 'helpers');
    if (helpersRefused) return { ok: false, error: { ...helpersRefused, module: 'helpers' } };
  }
  const imported = Object.keys(given).filter((name) => mentions(source, givenSpecifier(name)));
  for (const name of imported) {
    const givenRefused = refusal(given[name], 'given');
    if (givenRefused) return { ok: false, error: { message: `the given ${name}: ${givenRefused.message}` } };
  }
  const modules: StageModules = { stageURL: '', helpersURL: null, givenURLs: {}, shifts: [] };
  const urls: string[] = [];
  /** Makes and imports a module the stage imports; an error when it would not load. */
  const importFirst = async (text: string, module: 'helpers' | 'given'): Promise<[string, LocatedError | null]> => {
    const url = loader.url(text);
    urls.push(url);
    try {
      await loader.import(url);
      return [url, null];
    } catch (error) {
      return [url, loadFailure(error, modules, module)];
    }
  };
  try {
    if (usesHelpers) {
      const [url, failed] = await importFirst(helpers, 'helpers');
      modules.helpersURL = url;
      if (failed) return { ok: false, error: failed };
    }
    const givenURLs: Record<string, string> = {};
    modules.givenURLs = givenURLs;
    for (const name of imported) {
      const [url, failed] = await importFirst(given[name], 'given');
      givenURLs[name] = url;
      if (failed) return { ok: false, error: failed };
    }
    const specifiers: Record<string, string> = Object.fromEntries(
      imported.map((name) => [givenSpecifier(name), givenURLs[name]]),
    );
    if (modules.helpersURL) specifiers[HELPERS_SPECIFIER] = modules.helpersURL;
    const rewritten = rewriteImports(source, specifiers);
    modules.stageURL = loader.url(rewritten.source);
    modules.shifts = rewritten.shifts;
    urls.push(modules.stageURL);
    let namespace: Record<string, unknown>;
    try {
      namespace = await loader.import(modules.stageURL);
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
function loadFailure(error: unknown, modules: StageModules, module: ModuleKind): LocatedError {
  const located = locateError(error, modules);
  located.message = plainURLs(located.message, modules);
  return located.line === undefined && module === 'helpers' ? { ...located, module } : located;
}

/** Messages name the modules as the student knows them, not by their Blob URLs. */
function plainURLs(message: string, modules: StageModules): string {
  let m = message;
  if (modules.helpersURL) m = m.split(modules.helpersURL).join(HELPERS_SPECIFIER);
  for (const [name, url] of Object.entries(modules.givenURLs)) m = m.split(url).join(givenSpecifier(name));
  if (modules.stageURL) m = m.split(modules.stageURL).join('the stage');
  return m;
}
