#!/usr/bin/env node
// Grades students' code for a lab, headless, with the same checks the lab's page
// runs when the student presses Check:
//
//   npm run grade -- --lab 1 alice.json             one submission: summary and JSON
//   npm run grade -- --lab 1 submissions/           a folder: a line per student, then a CSV
//       [--out grades] [--workers 2] [--json]
//
// --json prints the JSON alone on standard output (a folder's progress lines go to
// standard error). The exit code is for scripts: 0 when every submission passes
// every check, 1 when any fails one, 2 on a usage error, 3 when grading itself could
// not run (no browser, no page): a teacher's script never takes that for a grade.
//
// A submission is a code file exported from the panel or a single stage's .js.
// The built labs page (dist/, `npm run build`) is served statically and driven in
// Debian's Chromium; each worker is a page of its own, grading one submission at a
// time. A submission that hangs, crashes or throws is graded as failing, with the
// reason, and the run goes on: the page's check thread stops runaway code itself,
// and a page that stops answering is replaced.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { csv, line, summary, writeReport } from './grade-report.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const EXIT = { allPass: 0, someFail: 1, usage: 2, broken: 3 };
const PAGE_TIMEOUT_MS = 180_000; // far beyond any lab's checks, runaways included
const CHROMIUM = {
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
};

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
  const options = { out: 'grades', workers: 2, json: false };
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
  if (!Number.isInteger(options.lab)) usage('--lab needs a lab number');
  if (rest.length !== 1) usage('give one submission file or one folder');
  if (!(options.workers >= 1)) usage('--workers must be 1 or more');
  return { ...options, target: path.resolve(rest[0]) };
}

function submissions(target) {
  if (!fs.existsSync(target)) usage(`${target} does not exist`);
  if (!fs.statSync(target).isDirectory()) return { folder: false, files: [target] };
  const files = fs.readdirSync(target).filter((f) => /\.(json|js)$/.test(f)).sort().map((f) => path.join(target, f));
  if (!files.length) usage(`${target} holds no .json or .js submissions`);
  return { folder: true, files };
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
  if (!fs.existsSync(path.join(root, 'dist/labs.html'))) throw new Error('no dist/labs.html: run `npm run build` first');
  const port = await freePort();
  const server = spawn(process.execPath, ['scripts/serve-static.mjs', '--dir', 'dist', '--port', String(port)], { cwd: root, stdio: 'ignore' });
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
    lab, ok: false, error: reason, notes: [], passed: 0, total: checks.length, score: 0,
    checks: checks.map((c) => ({ ...c, pass: false, compared: '', failure: 'stopped', detail: reason, numbers: {} })),
  };
}

async function gradeOn(page, lab, text) {
  let timer;
  const timeout = new Promise((_, reject) => (timer = setTimeout(() => reject(new Error(`no answer in ${PAGE_TIMEOUT_MS / 1000} s`)), PAGE_TIMEOUT_MS)));
  try {
    return await Promise.race([page.evaluate(({ lab, text }) => window.easelLabs.grade(lab, text), { lab, text }), timeout]);
  } finally {
    clearTimeout(timer);
  }
}

async function main() {
  const options = parseArgs(process.argv.slice(2));
  // With --json, standard output carries the JSON alone.
  const progress = options.json ? (text) => console.error(text) : (text) => console.log(text);
  const { folder, files } = submissions(options.target);
  const { server, url } = await serve();
  const browser = await chromium.launch(CHROMIUM);
  try {
    const first = await openPage(browser, url);
    const labs = await first.evaluate(() => window.easelLabs.labs());
    if (!labs.some((l) => l.number === options.lab)) usage(`there is no lab ${options.lab}; the labs are ${labs.map((l) => l.number).join(', ')}`);
    const checks = await first.evaluate((lab) => window.easelLabs.checks(lab), options.lab);
    const queue = files.map((file, index) => ({ file, index }));
    const rows = new Array(files.length);
    const worker = async (page) => {
      for (let job = queue.shift(); job; job = queue.shift()) {
        const name = path.basename(job.file);
        let report;
        try {
          report = await gradeOn(page, options.lab, fs.readFileSync(job.file, 'utf8'));
        } catch (error) {
          report = failedReport(options.lab, checks, `the grading page stopped: ${String(error.message ?? error).split('\n')[0]}`);
          await page.close().catch(() => {});
          page = await openPage(browser, url);
        }
        const written = writeReport(report, path.resolve(options.out), name);
        rows[job.index] = { name, report: written.report, file: written.file };
        if (folder) progress(line(report, name));
      }
      await page.close().catch(() => {});
    };
    const pages = [first, ...(await Promise.all(Array.from({ length: Math.min(options.workers, files.length) - 1 }, () => openPage(browser, url))))];
    await Promise.all(pages.map(worker));

    if (folder) {
      const table = path.join(path.resolve(options.out), `lab-${String(options.lab).padStart(2, '0')}.csv`);
      fs.writeFileSync(table, csv(rows, checks.map((c) => c.id)));
      if (options.json) console.log(JSON.stringify({ lab: options.lab, submissions: rows.map((r) => ({ submission: r.name, ...r.report })) }, null, 2));
      progress(`grade: ${rows.length} submissions; wrote ${shown(table)} and a JSON report per submission beside it`);
    } else {
      const { name, report, file } = rows[0];
      if (!options.json) console.log(summary(report, name));
      console.log(JSON.stringify(report, null, 2));
      progress(`grade: wrote ${shown(file)}`);
    }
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
      console.error(`grade: ${error.message}\nusage: npm run grade -- --lab <n> <submission file or folder> [--out <dir>] [--workers <n>] [--json]`);
      process.exit(EXIT.usage);
    }
    console.error(`grade: ${error.message ?? error}`);
    process.exit(EXIT.broken);
  },
);
