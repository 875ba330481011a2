#!/usr/bin/env node
// Grades students' code for a lab, headless, with the same checks the lab's page
// runs when the student presses Check:
//
//   npm run grade -- --lab 1 alice.json             one submission: summary and JSON
//   npm run grade -- --lab 1 submissions/           a folder: a line per student, then a CSV
//   npm run grade -- course/                        a folder per lab (01/, 07-z-buffer/, ...):
//                                                   each graded as its lab, a CSV per lab
//       [--out grades] [--workers <cores>] [--json]
//
// --json prints the JSON alone on standard output (a folder's progress lines go to
// standard error). The exit code is for scripts: 0 when every submission passes
// every check, 1 when any fails one, 2 on a usage error, 3 when grading itself could
// not run (no browser, no page): a teacher's script never takes that for a grade.
//
// A submission is a code file exported from the panel or a single stage's .js.
// The built labs page (dist/, `npm run build`) is served statically and driven in
// Debian's Chromium; each worker is a page of its own, grading one submission at a
// time, one worker per core unless --workers says otherwise. A submission that hangs, crashes or throws is graded as failing, with the
// reason, and the run goes on: the page's check thread stops runaway code itself,
// and a page that stops answering is replaced.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { CHROMIUM } from './chromium.mjs';
import { csv, line, summary, writeReport } from './grade-report.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const EXIT = { allPass: 0, someFail: 1, usage: 2, broken: 3 };
const PAGE_TIMEOUT_MS = 180_000; // far beyond any lab's checks, runaways included

/** A path as the user would type it: relative when it is under the working folder. */
function shown(file) {
  const relative = path.relative(process.cwd(), file);
  return relative.startsWith('..') ? file : relative;
}

/** A mistake in the command itself: said with the usage line, exit code 2. */
class UsageError extends Error {}

function usage(message) {
  throw new UsageError(message);
}

function parseArgs(argv) {
  const options = { out: 'grades', workers: os.availableParallelism(), json: false };
  const rest = [];
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--lab') options.lab = Number(argv[++i]);
    else if (a === '--out') options.out = argv[++i];
    else if (a === '--workers') options.workers = Number(argv[++i]);
    else if (a === '--json') options.json = true;
    else if (a.startsWith('--')) usage(`unknown option ${a}`);
    else rest.push(a);
  }
  if (options.lab !== undefined && !Number.isInteger(options.lab)) usage('--lab needs a lab number');
  if (rest.length !== 1) usage('give one submission file or one folder');
  if (!(options.workers >= 1)) usage('--workers must be 1 or more');
  return { ...options, target: path.resolve(rest[0]) };
}

const csvName = (lab) => `lab-${String(lab).padStart(2, '0')}.csv`;

/** The .json and .js files of a folder, sorted. */
function submissionsIn(folder) {
  return fs
    .readdirSync(folder)
    .filter((f) => /\.(json|js)$/.test(f))
    .sort()
    .map((f) => path.join(folder, f));
}

/**
 * What to grade, as groups of one lab's submissions: the file or folder given
 * with --lab, or without it a course folder, whose subfolders are named for
 * their labs by number (01, 07-z-buffer).
 */
function plan(options) {
  const { target, lab, out } = options;
  if (!fs.existsSync(target)) usage(`${target} does not exist`);
  const isFolder = fs.statSync(target).isDirectory();
  if (lab !== undefined) {
    const files = isFolder ? submissionsIn(target) : [target];
    if (!files.length) usage(`${target} holds no .json or .js submissions`);
    return {
      course: false,
      folder: isFolder,
      groups: [{ lab, files, out: path.resolve(out), table: path.resolve(out, csvName(lab)), prefix: '' }],
    };
  }
  if (!isFolder) usage('--lab needs a lab number (without it, give a course folder with a folder per lab)');
  const groups = fs
    .readdirSync(target)
    .filter((d) => /^\d+(-|$)/.test(d) && fs.statSync(path.join(target, d)).isDirectory())
    .sort()
    .map((d) => ({
      lab: parseInt(d, 10),
      files: submissionsIn(path.join(target, d)),
      out: path.resolve(out, d),
      table: path.resolve(out, csvName(parseInt(d, 10))),
      prefix: `${d}/`,
    }));
  if (!groups.some((g) => g.files.length))
    usage(
      `${target} has no folder named for a lab (01, 07-z-buffer, ...) with .json or .js submissions in it; grade a folder of one lab's submissions with --lab`,
    );
  return { course: true, folder: true, groups };
}

function freePort() {
  return new Promise((resolve, reject) => {
    const server = net.createServer().listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
    server.on('error', reject);
  });
}

async function serve() {
  if (!fs.existsSync(path.join(root, 'dist/labs.html')))
    throw new Error('no dist/labs.html: run `npm run build` first');
  const port = await freePort();
  const server = spawn(process.execPath, ['scripts/serve-static.mjs', '--dir', 'dist', '--port', String(port)], {
    cwd: root,
    stdio: 'ignore',
  });
  const url = `http://127.0.0.1:${port}/labs.html`;
  for (let i = 0; i < 150; i++) {
    try {
      if ((await fetch(url)).ok) return { server, url };
    } catch {}
    await new Promise((r) => setTimeout(r, 100));
  }
  server.kill();
  throw new Error(`the static server did not answer on ${url}`);
}

/** A labs page, ready to grade. */
async function openPage(browser, url) {
  const page = await browser.newPage();
  await page.goto(url);
  await page.waitForFunction(() => window.easelLabs !== undefined, undefined, { timeout: 60_000 });
  return page;
}

/** The report for a submission no check could finish: every check failed, with the reason. */
function failedReport(lab, checks, reason) {
  return {
    lab,
    ok: false,
    error: reason,
    notes: [],
    passed: 0,
    total: checks.length,
    score: 0,
    checks: checks.map((c) => ({ ...c, pass: false, compared: '', failure: 'stopped', detail: reason, numbers: {} })),
  };
}

async function gradeOn(page, lab, text) {
  let timer;
  const timeout = new Promise(
    (_, reject) =>
      (timer = setTimeout(() => reject(new Error(`no answer in ${PAGE_TIMEOUT_MS / 1000} s`)), PAGE_TIMEOUT_MS)),
  );
  try {
    return await Promise.race([
      page.evaluate(({ lab, text }) => window.easelLabs.grade(lab, text), { lab, text }),
      timeout,
    ]);
  } finally {
    clearTimeout(timer);
  }
}

/** Grades every job on the pages, a job at a time each; a page that stops answering is replaced. */
async function gradeAll(browser, url, pages, jobs, checks, progress, folder) {
  const queue = [...jobs];
  const worker = async (page) => {
    for (let job = queue.shift(); job; job = queue.shift()) {
      const name = path.basename(job.file);
      let report;
      try {
        report = await gradeOn(page, job.group.lab, fs.readFileSync(job.file, 'utf8'));
      } catch (error) {
        report = failedReport(
          job.group.lab,
          checks.get(job.group.lab),
          `the grading page stopped: ${String(error.message ?? error).split('\n')[0]}`,
        );
        await page.close().catch(() => {});
        page = await openPage(browser, url);
      }
      const written = writeReport(report, job.group.out, name);
      job.group.rows[job.index] = { name, report: written.report, file: written.file };
      if (folder) progress(line(report, job.group.prefix + name));
    }
    await page.close().catch(() => {});
  };
  await Promise.all(pages.map(worker));
}

/** A folder's results: a CSV per lab, and with --json the reports on standard output. */
function reportFolders(work, checks, options, progress) {
  for (const g of work.groups) {
    fs.mkdirSync(path.dirname(g.table), { recursive: true });
    fs.writeFileSync(
      g.table,
      csv(
        g.rows,
        checks.get(g.lab).map((c) => c.id),
      ),
    );
    const count = `${g.rows.length} submission${g.rows.length === 1 ? '' : 's'}`;
    progress(
      `grade: ${g.prefix ? `${g.prefix}: ` : ''}${count}; wrote ${shown(g.table)} and a JSON report per submission ${work.course ? `in ${shown(g.out)}` : 'beside it'}`,
    );
  }
  if (!options.json) return;
  const labReport = (g) => ({ lab: g.lab, submissions: g.rows.map((r) => ({ submission: r.name, ...r.report })) });
  console.log(JSON.stringify(work.course ? { labs: work.groups.map(labReport) } : labReport(work.groups[0]), null, 2));
}

async function main() {
  const options = parseArgs(process.argv.slice(2));
  // With --json, standard output carries the JSON alone.
  const progress = options.json ? (text) => console.error(text) : (text) => console.log(text);
  const work = plan(options);
  const { server, url } = await serve();
  const browser = await chromium.launch(CHROMIUM);
  try {
    const first = await openPage(browser, url);
    const labs = await first.evaluate(() => window.easelLabs.labs());
    const checks = new Map();
    for (const { lab } of work.groups) {
      if (!labs.some((l) => l.number === lab))
        usage(`there is no lab ${lab}; the labs are ${labs.map((l) => l.number).join(', ')}`);
      checks.set(lab, await first.evaluate((n) => window.easelLabs.checks(n), lab));
    }
    const jobs = work.groups.flatMap(
      (group) => (
        (group.rows = new Array(group.files.length)), group.files.map((file, index) => ({ group, file, index }))
      ),
    );
    const more = Math.min(options.workers, jobs.length) - 1;
    const pages = [first, ...(await Promise.all(Array.from({ length: more }, () => openPage(browser, url))))];
    await gradeAll(browser, url, pages, jobs, checks, progress, work.folder);

    if (work.folder) reportFolders(work, checks, options, progress);
    else {
      const { name, report, file } = work.groups[0].rows[0];
      if (!options.json) console.log(summary(report, name));
      console.log(JSON.stringify(report, null, 2));
      progress(`grade: wrote ${shown(file)}`);
    }
    const rows = work.groups.flatMap((g) => g.rows);
    return rows.every((r) => r.report.passed === r.report.total) ? EXIT.allPass : EXIT.someFail;
  } finally {
    await browser.close();
    server.kill();
  }
}

main().then(
  (code) => process.exit(code),
  (error) => {
    if (error instanceof UsageError) {
      console.error(
        `grade: ${error.message}\nusage: npm run grade -- [--lab <n>] <submission file or folder, or without --lab a folder per lab> [--out <dir>] [--workers <n>] [--json]`,
      );
      process.exit(EXIT.usage);
    }
    console.error(`grade: ${error.message ?? error}`);
    process.exit(EXIT.broken);
  },
);
