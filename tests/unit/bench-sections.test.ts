// bench/sections.mjs: the benchmark and the soak each write their part of latest.md
// and keep the other's, on real files in a temporary folder.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { placeSection, sectionOf } from '../../bench/sections.mjs';

const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'easel-sections-'));
afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));
const file = (name: string, text?: string) => {
  const p = path.join(dir, name);
  if (text !== undefined) fs.writeFileSync(p, text);
  return p;
};

const REPORT = '# Speed against error\n\nIntro.\n\n## Table 1\n\n| a |\n\n## Memory\n\nBytes.\n';
const SOAK = '## Soak\n\nThree minutes, no stall over 2 s.\n';

describe('the sections of latest.md', () => {
  it('puts the soak section after a report that has none, and finds it again', () => {
    const p = file('a.md', REPORT);
    placeSection(p, SOAK);
    expect(fs.readFileSync(p, 'utf8')).toBe(`${REPORT}\n${SOAK}`);
    expect(sectionOf(p, 'Soak')).toBe(SOAK);
    expect(sectionOf(p, 'Memory')).toBe('## Memory\n\nBytes.\n');
  });

  it('replaces the section of that title in place, keeping those after it', () => {
    const p = file('b.md', `${REPORT.replace('## Memory', `${SOAK}\n## Memory`)}`);
    placeSection(p, '## Soak\n\nTen minutes.\n');
    const text = fs.readFileSync(p, 'utf8');
    expect(text).toContain('## Soak\n\nTen minutes.\n\n## Memory\n\nBytes.\n');
    expect(text).not.toContain('Three minutes');
    expect(text.match(/## Soak/g)).toHaveLength(1);
  });

  it('gives nothing for a section or a file that is not there', () => {
    expect(sectionOf(file('c.md', REPORT), 'Soak')).toBe('');
    expect(sectionOf(path.join(dir, 'none.md'), 'Soak')).toBe('');
    const p = path.join(dir, 'new.md');
    placeSection(p, SOAK);
    expect(fs.readFileSync(p, 'utf8')).toBe(SOAK);
  });
});
