// Export and import of all of a student's code: one JSON file; import reads what it
// can and says exactly what it could not.
import { describe, expect, it } from 'vitest';
import { CODE_FORMAT, codeFileName, importSummary, readCodeFile, writeCodeFile } from '../../web/src/panel/code-file';

const now = new Date('2025-03-04T05:06:07.000Z');

describe('the code file', () => {
  it('writes the format, the lab, the date and each tab', () => {
    const text = writeCodeFile('demo', { raster: 'r()', helpers: 'h()' }, now);
    expect(JSON.parse(text)).toEqual({
      format: 'easel-code',
      version: 1,
      lab: 'demo',
      savedAt: '2025-03-04T05:06:07.000Z',
      stages: { raster: 'r()', helpers: 'h()' },
    });
    expect(codeFileName('demo', now)).toBe('easel-demo-code-2025-03-04.json');
  });

  it('reads back exactly what it wrote', () => {
    const code = { object: 'o\n', world: 'w "quoted" \\ \u2028', view: '', screen: 's', raster: 'r', helpers: 'h' };
    const r = readCodeFile(writeCodeFile('demo', code, now), 'demo');
    expect(r.code).toEqual(code);
    expect(r.problems).toEqual([]);
    expect(r.notes).toEqual([]);
  });

  it('refuses what is not a code file, keeping everything', () => {
    expect(readCodeFile('{not json', 'demo').problems[0]).toMatch(
      /^The file is not JSON \(.+\); kept all your current code$/,
    );
    expect(readCodeFile('[1, 2]', 'demo').problems).toEqual([
      'The file is not an Easel code file (its top level is not an object); kept all your current code',
    ]);
    expect(readCodeFile('{"format": "other"}', 'demo').problems).toEqual([
      `The file is not an Easel code file (format is "other", expected "${CODE_FORMAT}"); kept all your current code`,
    ]);
    expect(readCodeFile('{"format": "easel-code", "version": 0, "stages": {}}', 'demo').problems).toEqual([
      'version is the number 0, expected 1; kept all your current code',
    ]);
    expect(
      readCodeFile('{"format": "easel-code", "version": 1, "lab": "demo", "stages": "x"}', 'demo').problems,
    ).toEqual(['stages is "x", not an object of texts; kept all your current code']);
  });

  it('imports what it can and names each field it could not read', () => {
    const file = JSON.stringify({
      format: 'easel-code',
      version: 1,
      lab: 'demo',
      savedAt: '2025-01-01T00:00:00Z',
      stages: { raster: 42, view: 'v()', object: null, shader: 'x', helpers: ['a'] },
    });
    const r = readCodeFile(file, 'demo');
    expect(r.code).toEqual({ view: 'v()' });
    expect(r.problems).toEqual([
      'stages.raster is not text (it is the number 42); kept your current raster code',
      'stages.object is not text (it is null); kept your current object code',
      'stages.shader is not a stage of this lab (object, world, view, screen, raster, helpers); ignored',
      'stages.helpers is not text (it is a list); kept your current helpers code',
    ]);
    expect(importSummary(r, 'mine.json')).toBe(
      `Imported view from mine.json; press Run to use it. ${r.problems.map((p) => `${p}.`).join(' ')}`,
    );
  });

  it('takes code saved from another lab or a newer version, and says so', () => {
    const r = readCodeFile(
      JSON.stringify({ format: 'easel-code', version: 2, lab: 'a3', savedAt: 'yesterday', stages: { world: 'w' } }),
      'demo',
    );
    expect(r.code).toEqual({ world: 'w' });
    expect(r.problems).toEqual([]);
    expect(r.notes).toEqual([
      'The file is version 2, newer than this page reads (1); read what matched version 1',
      'The file was saved from lab "a3"; its code goes into this lab ("demo")',
      'savedAt is "yesterday", not a date; ignored',
    ]);
  });

  it('refuses a stage too long to be typed', () => {
    const r = readCodeFile(
      JSON.stringify({ format: 'easel-code', version: 1, lab: 'demo', stages: { raster: 'x'.repeat(1_000_001) } }),
      'demo',
    );
    expect(r.code).toEqual({});
    expect(r.problems[0]).toMatch(
      /^stages\.raster is 1,000,001 characters, more than the 1,000,000 a stage may have; kept your current raster code$/,
    );
    expect(importSummary(r, 'big.json')).toMatch(/^Nothing imported from big\.json\. stages\.raster/);
  });
});
