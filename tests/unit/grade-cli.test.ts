// The grader's command line before any grading: a mistake in the command exits 2
// with what was wrong and the usage line, and a tree with no built site exits 3;
// neither opens a browser. (Exit codes 0 and 1, and an unknown lab, are exercised
// on the built site in tests/e2e/labs.spec.ts.)
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const grade = (...args: string[]) =>
  spawnSync(process.execPath, ['scripts/grade.mjs', ...args], { cwd: root, encoding: 'utf8', timeout: 30_000 });

describe('npm run grade, given a wrong command', () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'easel-grade-cli-'));
  const empty = path.join(dir, 'empty');
  fs.mkdirSync(empty);
  fs.mkdirSync(path.join(dir, '01')); // a lab's folder, but empty
  const submission = path.join(dir, 'alice.js');
  fs.writeFileSync(submission, 'export default function object(frame) {}\n');
  afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));

  it.each([
    [
      'a file without --lab',
      [submission],
      '--lab needs a lab number (without it, give a course folder with a folder per lab)',
    ],
    [
      'a folder without --lab and no folder per lab',
      [dir],
      `${dir} has no folder named for a lab (01, 07-z-buffer, ...) with .json or .js submissions in it; grade a folder of one lab's submissions with --lab`,
    ],
    ['a lab that is not a number', ['--lab', 'one', submission], '--lab needs a lab number'],
    ['no submission', ['--lab', '1'], 'give one submission file or one folder'],
    ['two submissions', ['--lab', '1', submission, submission], 'give one submission file or one folder'],
    ['an unknown option', ['--lab', '1', '--verbose', submission], 'unknown option --verbose'],
    ['no workers', ['--lab', '1', '--workers', '0', submission], '--workers must be 1 or more'],
    [
      'a missing file',
      ['--lab', '1', path.join(empty, 'nobody.js')],
      `${path.join(empty, 'nobody.js')} does not exist`,
    ],
    ['an empty folder', ['--lab', '1', empty], `${empty} holds no .json or .js submissions`],
  ])('%s: exits 2 and says what is wrong', (_, args, message) => {
    const run = grade(...args);
    expect(run.status).toBe(2);
    expect(run.stdout).toBe('');
    expect(run.stderr).toBe(
      `grade: ${message}\nusage: npm run grade -- [--lab <n>] <submission file or folder, or without --lab a folder per lab> [--out <dir>] [--workers <n>] [--json]\n`,
    );
  });
});

describe('npm run grade, in a tree with no built site', () => {
  it('exits 3, grading nothing, and says to build first', () => {
    // The grader's own files in a tree of their own, with this tree's packages but no dist/.
    const tree = fs.mkdtempSync(path.join(os.tmpdir(), 'easel-grade-nodist-'));
    try {
      fs.mkdirSync(path.join(tree, 'scripts'));
      for (const file of ['grade.mjs', 'grade-report.mjs', 'chromium.mjs'])
        fs.copyFileSync(path.join(root, 'scripts', file), path.join(tree, 'scripts', file));
      fs.symlinkSync(path.join(root, 'node_modules'), path.join(tree, 'node_modules'));
      const submission = path.join(tree, 'alice.js');
      fs.writeFileSync(submission, 'export default function object(frame) {}\n');
      const run = spawnSync(process.execPath, ['scripts/grade.mjs', '--lab', '1', submission], {
        cwd: tree,
        encoding: 'utf8',
        timeout: 30_000,
      });
      expect(run.status).toBe(3);
      expect(run.stderr).toBe('grade: no dist/labs.html: run `npm run build` first\n');
      expect(fs.existsSync(path.join(tree, 'grades'))).toBe(false);
    } finally {
      fs.rmSync(tree, { recursive: true, force: true });
    }
  });
});
