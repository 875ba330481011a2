// Loading a student's stage from text and saying where an error is: the helpers'
// and the given modules' specifiers rewritten without moving lines, errors located
// by their stack frames, syntax errors by parsing. In Node, modules are made from data: URLs instead of
// the browser's Blob URLs; the code under test is the same.
import { describe, expect, it } from 'vitest';
import {
  errorMessage,
  givenProblem,
  loadStage,
  locateError,
  originalColumn,
  rewriteImports,
  type ModuleLoader,
} from '../../web/src/engine/student-code';

const dataLoader: ModuleLoader = {
  url: (text) => `data:text/javascript;base64,${Buffer.from(text).toString('base64')}`,
  import: (url) => import(/* @vite-ignore */ url),
  revoke: () => {},
};

describe('rewriting the helpers import', () => {
  it('replaces the specifier in either quotes and keeps every line', () => {
    const source = 'import { a } from \'./helpers.js\';\nimport * as h from "./helpers.js";\nexport default () => a;\n';
    const { source: out, shifts } = rewriteImports(source, { './helpers.js': 'blob:x/1234' });
    expect(out).toBe(
      'import { a } from \'blob:x/1234\';\nimport * as h from "blob:x/1234";\nexport default () => a;\n',
    );
    expect(out.split('\n').length).toBe(source.split('\n').length);
    expect(shifts).toEqual([
      { line: 1, after: 19 + 13, delta: -1 },
      { line: 2, after: 20 + 13, delta: -1 },
    ]);
  });

  it('maps columns after a rewritten specifier back to the text as written', () => {
    const source = "import { f } from './helpers.js'; f(undefinedName);";
    const url = 'blob:http://127.0.0.1:5173/0b0e4a8c-2c2b-4f7e-9b59-3b7d0a8c1e2f';
    const { source: out, shifts } = rewriteImports(source, { './helpers.js': url });
    const wrong = out.indexOf('undefinedName') + 1;
    expect(originalColumn(shifts, 1, wrong)).toBe(source.indexOf('undefinedName') + 1);
    expect(originalColumn(shifts, 2, wrong)).toBe(wrong); // other lines did not move
    // Two on one line: each shift counts from where it ends.
    const two = rewriteImports("import './helpers.js'; import './helpers.js'; x", { './helpers.js': url });
    expect(originalColumn(two.shifts, 1, two.source.indexOf('x') + 1)).toBe(
      "import './helpers.js'; import './helpers.js'; x".indexOf('x') + 1,
    );
  });
});

describe('where an error is', () => {
  const modules = {
    stageURL: 'blob:http://127.0.0.1:5173/aaaa-1111',
    helpersURL: 'blob:http://127.0.0.1:5173/bbbb-2222',
    givenURLs: { 'coverage.js': 'blob:http://127.0.0.1:5173/cccc-3333' },
    shifts: [],
  };

  it("takes the innermost frame in the student's code, named or not", () => {
    const error = new TypeError("Cannot read properties of undefined (reading '0')");
    error.stack = [
      `TypeError: ${error.message}`,
      '    at StageFrame.getVertex (http://127.0.0.1:5173/src/engine/stage-frame.ts:155:20)',
      `    at drawTriangle (${modules.stageURL}:41:13)`,
      `    at raster (${modules.stageURL}:12:5)`,
      '    at StageSlots.run (http://127.0.0.1:5173/src/engine/stage-slots.ts:90:7)',
    ].join('\n');
    expect(locateError(error, modules)).toEqual({ message: `TypeError: ${error.message}`, line: 41, column: 13 });
    const anonymous = new Error('boom');
    anonymous.stack = `Error: boom\n    at ${modules.stageURL}:3:9`;
    expect(locateError(anonymous, modules)).toEqual({ message: 'boom', line: 3, column: 9 });
  });

  it('says so when the frame is in the helpers module', () => {
    const error = new RangeError('Invalid array length');
    error.stack = `RangeError: Invalid array length\n    at grow (${modules.helpersURL}:7:3)\n    at raster (${modules.stageURL}:2:3)`;
    expect(locateError(error, modules)).toEqual({
      message: 'RangeError: Invalid array length',
      line: 7,
      column: 3,
      module: 'helpers',
    });
  });

  it('has no line for what was thrown without a stack', () => {
    expect(locateError('oops', modules)).toEqual({ message: 'uncaught "oops"' });
    expect(locateError(42, modules)).toEqual({ message: 'uncaught 42' });
    expect(errorMessage({ message: 'like an error' })).toBe('like an error');
  });
});

describe('loading a stage from text', () => {
  it('gives the default export', async () => {
    const r = await loadStage('export default function stage(f) { return f + 1; }', '', {}, dataLoader);
    expect(r.ok).toBe(true);
    if (r.ok) expect(r.value(1)).toBe(2);
  });

  it('imports the helpers under their own name, and locates errors in either module', async () => {
    const helpers = 'export function twice(x) {\n  if (x < 0) throw new Error("negative");\n  return 2 * x;\n}\n';
    const stage = "import { twice } from './helpers.js';\nexport default function stage(f) {\n  return twice(f);\n}\n";
    const r = await loadStage(stage, helpers, {}, dataLoader);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.value(4)).toBe(8);
    let thrown: unknown;
    try {
      r.value(-1);
    } catch (e) {
      thrown = e;
    }
    expect(locateError(thrown, r.modules)).toEqual({ message: 'negative', line: 2, column: 20, module: 'helpers' });
  });

  it('says what is wrong with a module that loads but is no stage', async () => {
    expect(await loadStage('export const x = 1;', '', {}, dataLoader)).toEqual({
      ok: false,
      error: { message: 'the stage has no default export: write export default function stage(frame) { ... }' },
    });
    const r = await loadStage('export default 3;', '', {}, dataLoader);
    expect(r.ok === false && r.error.message).toMatch(/^the default export is number, not a function/);
  });

  it('locates a syntax error, in the stage or in the helpers', async () => {
    const r = await loadStage('export default function (f) {\n  for (;;\n}\n', '', {}, dataLoader);
    expect(r).toEqual({ ok: false, error: { message: 'Unexpected token', line: 3, column: 1 } });
    const h = await loadStage(
      "import { a } from './helpers.js';\nexport default () => a;",
      'export const a = {;',
      {},
      dataLoader,
    );
    expect(h).toEqual({ ok: false, error: { message: 'Unexpected token', line: 1, column: 19, module: 'helpers' } });
  });

  it('finds a syntax error by parsing, before anything runs', async () => {
    const r = await loadStage(
      'globalThis.ran = true;\nexport default function (f) {\n  let y = ;\n}',
      '',
      {},
      dataLoader,
    );
    expect(r).toEqual({ ok: false, error: { message: 'Unexpected token', line: 3, column: 11 } });
    expect((globalThis as { ran?: boolean }).ran).toBeUndefined();
  });

  it("refuses every import but './helpers.js', where it is written", async () => {
    const blocked = async (stage: string, helpers = '') => {
      const r = await loadStage(stage, helpers, {}, dataLoader);
      return r.ok ? 'loaded' : r.error;
    };
    const only =
      "is blocked by the site's policy: a stage may import only from './helpers.js' (the helpers tab), with an import declaration";
    expect(await blocked("import x from 'http://127.0.0.1:9/x.js';\nexport default () => x;")).toEqual({
      message: `importing 'http://127.0.0.1:9/x.js' ${only}`,
      line: 1,
      column: 1,
    });
    expect(
      await blocked("export default () => 1;\n  export * from 'data:text/javascript,export const a = 1';"),
    ).toEqual({
      message: `importing 'data:text/javascript,export const a = 1' ${only}`,
      line: 2,
      column: 3,
    });
    expect(await blocked("export { a } from './other.js';\nexport default () => 1;")).toMatchObject({
      message: `importing './other.js' ${only}`,
    });
    // A dynamic import anywhere, whatever its argument, even one that never runs.
    expect(await blocked("export default function (f) {\n  if (false) return import('./helpers.js');\n}")).toEqual({
      message: `import() ${only}`,
      line: 2,
      column: 21,
    });
    // The helpers module imports nothing; the error is located in it.
    expect(
      await blocked(
        "import { a } from './helpers.js';\nexport default () => a;",
        "export const a = 1;\nconst m = import('https://example.org/m.js');",
      ),
    ).toEqual({
      message:
        "import() is blocked by the site's policy: helpers.js cannot import other modules: keep everything it needs in this file",
      line: 2,
      column: 11,
      module: 'helpers',
    });
  });

  it("locates an error thrown by a module's top level", async () => {
    const r = await loadStage('const a = [];\na.length = -1;\nexport default () => {};', '', {}, dataLoader);
    expect(r).toEqual({ ok: false, error: { message: 'RangeError: Invalid array length', line: 2, column: 10 } });
  });

  it('names a missing helper by the name the student wrote', async () => {
    const r = await loadStage(
      "import { nothere } from './helpers.js';\nexport default () => nothere;",
      'export const a = 1;',
      {},
      dataLoader,
    );
    expect(r.ok).toBe(false);
    if (!r.ok) {
      expect(r.error.message).toContain('./helpers.js');
      expect(r.error.message).not.toContain('data:');
    }
  });
});

describe("a lab's given modules", () => {
  const given = { 'coverage.js': 'export function drawTriangles(frame) {\n  return frame.drawCount;\n}\n' };
  const importsCoverage = "import { drawTriangles } from './coverage.js';\nexport default (f) => drawTriangles(f);";
  const load = async (stage: string, withGiven: Record<string, string>, helpers = '') => {
    const r = await loadStage(stage, helpers, withGiven, dataLoader);
    return r.ok ? 'loaded' : r.error;
  };

  it('are imported by file name where the page gives them', async () => {
    const r = await loadStage(importsCoverage, '', given, dataLoader);
    expect(r.ok && r.value({ drawCount: 7 })).toBe(7);
    if (r.ok) expect(Object.keys(r.modules.givenURLs)).toEqual(['coverage.js']);
  });

  it('are refused where the page gives none, naming what a stage may import', async () => {
    expect(await load(importsCoverage, {})).toEqual({
      message:
        "importing './coverage.js' is blocked by the site's policy: a stage may import only from './helpers.js' (the helpers tab), with an import declaration",
      line: 1,
      column: 1,
    });
    // Given, the refusal of anything else names it too.
    expect(await load("import './other.js';\nexport default () => 1;", given)).toMatchObject({
      message:
        "importing './other.js' is blocked by the site's policy: a stage may import only from './helpers.js' (the helpers tab) or from './coverage.js' (given by the lab, read only), with an import declaration",
    });
    // No import(), even of a given module; and helpers.js imports nothing.
    expect(await load("export default () => import('./coverage.js');", given)).toMatchObject({
      message: expect.stringMatching(/^import\(\) is blocked by the site's policy/),
    });
    const fromHelpers = "import { d } from './helpers.js';\nexport default () => d;";
    expect(await load(fromHelpers, given, "export { drawTriangles as d } from './coverage.js';")).toMatchObject({
      message: expect.stringMatching(/helpers\.js cannot import other modules/),
      module: 'helpers',
    });
  });

  it("cannot be changed by the student's stage: the module namespace is read only", async () => {
    const assigns = "import * as given from './coverage.js';\ngiven.drawTriangles = () => 0;\nexport default () => 1;";
    expect(await load(assigns, given)).toMatchObject({ message: expect.stringMatching(/^TypeError/), line: 2 });
  });

  it('are checked where they enter a thread: file names, each with its text', () => {
    expect(givenProblem(given)).toBeNull();
    expect(givenProblem({ 'helpers.js': 'x' })).toMatch(/cannot name a given module/);
    expect(givenProblem({ '../coverage.js': 'x' })).toMatch(/cannot name a given module/);
    expect(givenProblem({ 'coverage.js': 3 })).toMatch(/must be text/);
    expect(givenProblem(['coverage.js'])).toMatch(/must be an object/);
  });

  it("locate an error thrown inside them at the student's call, naming the given line", () => {
    const modules = {
      stageURL: 'blob:x/stage',
      helpersURL: null,
      givenURLs: { 'coverage.js': 'blob:x/given' },
      shifts: [],
    };
    const error = new TypeError('shadePixel is not a function');
    error.stack = [
      `TypeError: ${error.message}`,
      '    at drawTriangle (blob:x/given:72:7)',
      '    at drawTriangles (blob:x/given:21:47)',
      '    at raster (blob:x/stage:3:3)',
    ].join('\n');
    expect(locateError(error, modules)).toEqual({
      message: 'TypeError: shadePixel is not a function (in the given coverage.js, line 72, called from here)',
      line: 3,
      column: 3,
    });
  });
});
