// How the grader writes grades down: a line per student, the class's CSV with the
// reason when one cause failed everything, and the report's figures as PNG files.
import { describe, expect, it } from 'vitest';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { csv, line, summary, writeReport } from '../../scripts/grade-report.mjs';
import type { GradeReport, GradedCheck } from '../../web/src/labs/page/automation';

const check = (id: string, pass: boolean, detail = 'd 1') => ({
  id,
  title: id.toUpperCase(),
  pass,
  compared: 'c',
  detail,
  numbers: {} as Record<string, number>,
});
const report = (checks: GradedCheck[], extra = {}): GradeReport => ({
  lab: 1,
  ok: true,
  notes: [],
  checks,
  passed: checks.filter((c) => c.pass).length,
  total: checks.length,
  score: checks.filter((c) => c.pass).length / checks.length,
  ...extra,
});

describe('the grade report', () => {
  it('gives a line per student: the score and what failed', () => {
    expect(line(report([check('a', true), check('b', false)]), 'ann.js')).toBe('ann.js: 1/2  failed: b');
    expect(line(report([check('a', true)]), 'bo.json')).toBe('bo.json: 1/1  all pass');
    expect(line({ ...report([]), ok: false, error: 'no object stage' }, 'cy.json')).toBe(
      'cy.json: 0/0  not graded: no object stage',
    );
  });

  it('writes the CSV with a column per check, the reason when one cause failed them all, quoted', () => {
    const hang = (ms: number) => check('a', false, `your stage ran for ${ms} ms without finishing`);
    const rows = [
      { name: 'ok.js', report: report([check('a', true), check('b', false)]) },
      { name: 'hang, "x".js', report: report([hang(2100), { ...hang(2050), id: 'b' }]) },
    ];
    expect(csv(rows, ['a', 'b'])).toBe(
      'submission,score,passed,total,a,b,reason\nok.js,0.500,1,2,1,0,\n"hang, ""x"".js",0.000,0,2,0,0,your stage ran for 2100 ms without finishing\n',
    );
  });

  it('puts figures in PNG files beside the JSON and their paths in the report', () => {
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'easel-report-'));
    const png = `data:image/png;base64,${Buffer.from('png bytes').toString('base64')}`;
    const r = report([{ ...check('picture', false), figures: { yours: png, reference: png, diff: png } }]);
    const { report: written, file } = writeReport(r, dir, 'dee.js');
    expect(file).toBe(path.join(dir, 'dee.json'));
    const figures = written.checks[0].figures!;
    expect(figures.diff).toBe(path.join(dir, 'dee-picture-diff.png'));
    expect(fs.readFileSync(figures.yours, 'utf8')).toBe('png bytes');
    expect(JSON.parse(fs.readFileSync(file, 'utf8')).submission).toBe('dee.js');
    expect(summary(written, 'dee.js')).toContain('FAIL  picture');
  });

  it('says what was compared, and only the reason where nothing could be', () => {
    const stopped = { ...check('b', false, 'your stage ran for 2040 ms without finishing'), compared: '' };
    expect(summary(report([check('a', false), stopped]), 'eve.js').split('\n')).toEqual([
      'eve.js: lab 1',
      '  FAIL  a                      A',
      '        compared c',
      '        d 1',
      '  FAIL  b                      B',
      '        your stage ran for 2040 ms without finishing',
      '  score 0/2 (0%)',
    ]);
  });
});
