// The check before Run: a syntax error is found in the page, at its line and
// column, and nothing is sent.
import { describe, expect, it } from 'vitest';
import { STARTERS } from '../../web/src/panel/starters';
import { checkSource } from '../../web/src/panel/syntax';
import { TABS, isStage } from '../../web/src/panel/tabs';

describe('checkSource', () => {
  it('passes every starter', () => {
    for (const tab of TABS) expect(checkSource(STARTERS[tab], isStage(tab) ? 'stage' : 'helpers'), tab).toBeNull();
  });

  it('reports a syntax error at its line and column, counted from 1', () => {
    const source = 'export default function stage(frame) {\n  const x = ;\n}\n';
    expect(checkSource(source, 'stage')).toEqual({ message: 'Unexpected token', line: 2, column: 13 });
  });

  it('reports an unclosed block at the end', () => {
    const e = checkSource('export default function stage(frame) {\n  for (;;) {\n', 'stage')!;
    expect(e.message).toBe('Unexpected token');
    expect(e.line).toBe(3);
  });

  it('parses ES2022 modules (class fields, top-level await, ?? and ?.)', () => {
    const source = 'class A { #x = 1; static y = 2; }\nawait 0;\nexport default (f) => f?.a ?? 1;\n';
    expect(checkSource(source, 'stage')).toBeNull();
  });

  it('wants the stage as the default export, a function', () => {
    expect(checkSource('export function stage(frame) {}', 'stage')!.message).toMatch(/must be the default export/);
    expect(checkSource('export default 42;', 'stage')).toMatchObject({
      line: 1,
      column: 1,
      message: expect.stringMatching(/must be a function/),
    });
    expect(checkSource('function s(f) {}\nexport default s;', 'stage')).toBeNull();
  });

  it('lets a stage import only ./helpers.js, and helpers.js nothing', () => {
    expect(checkSource("import { dot } from './helpers.js';\nexport default function s(f) {}", 'stage')).toBeNull();
    expect(checkSource("import x from 'three';\nexport default function s(f) {}", 'stage')).toMatchObject({
      line: 1,
      column: 1,
      message: expect.stringMatching(/only from '\.\/helpers\.js'/),
    });
    expect(checkSource("export * from './other.js';", 'helpers')!.message).toMatch(/cannot import/);
    expect(checkSource('export const a = 1;', 'helpers')).toBeNull();
  });

  it('reports strict-mode errors of a module', () => {
    expect(checkSource('with (a) {}\nexport default function s(f) {}', 'stage')!.line).toBe(1);
  });
});
