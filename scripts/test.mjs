#!/usr/bin/env node
// `npm test` after scripts/setup.sh: unit tests (Vitest), the types, the style (Biome,
// clang-format), the production build (Vite: dist/ is what the end-to-end tests
// serve statically), then end-to-end tests
// (Playwright, Debian's Chromium). Counts come from each runner's JSON report, and
// the last line printed is the sum over both runners (skips, such as a model file
// this machine lacks, are counted and named on the lines before it):
//
//   N passed, N failed
//
// The exit code is non-zero on any failure. A runner that crashed or wrote no report,
// or a failed build, counts as one failure. Reports stay in test-results/reports/.
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const reports = path.join(root, 'test-results/reports');
const bin = (name) => path.join(root, 'node_modules/.bin', name);

// One run at a time in a tree: runs share dist/, the reports and 2 cores.
if (!process.env.EASEL_TEST_LOCK_HELD) {
  fs.mkdirSync(path.join(root, 'test-results'), { recursive: true });
  const lock = path.join(root, 'test-results/.lock');
  if (spawnSync('flock', ['-n', lock, 'true']).status !== 0) {
    console.log('test: waiting for another test run in this tree');
  }
  const r = spawnSync('flock', [lock, process.execPath, fileURLToPath(import.meta.url), ...process.argv.slice(2)], {
    stdio: 'inherit',
    env: { ...process.env, EASEL_TEST_LOCK_HELD: '1' },
  });
  if (!r.error) process.exit(r.status ?? 1);
}

let child = null;
for (const sig of ['SIGINT', 'SIGTERM']) {
  process.on(sig, () => {
    child?.kill(sig);
    process.exit(130);
  });
}

function run(cmd, args, env = {}) {
  return new Promise((resolve) => {
    child = spawn(cmd, args, { cwd: root, stdio: 'inherit', env: { ...process.env, ...env } });
    child.on('error', (e) => {
      console.error(`test: cannot run ${path.basename(cmd)}: ${e.message}`);
      resolve(-1);
    });
    child.on('exit', (code, signal) => resolve(signal ? -1 : code));
  }).finally(() => (child = null));
}

function readJson(file) {
  try {
    return JSON.parse(fs.readFileSync(file, 'utf8'));
  } catch {
    return null;
  }
}

/** A free port on 127.0.0.1: the preferred one if no one holds it. */
function freePort(preferred) {
  const tryPort = (port) =>
    new Promise((resolve) => {
      const srv = net.createServer();
      srv.once('error', () => resolve(null));
      srv.listen(port, '127.0.0.1', () => {
        const { port: got } = srv.address();
        srv.close(() => resolve(got));
      });
    });
  return tryPort(preferred).then((p) => p ?? tryPort(0));
}

function hasSpecs(dir) {
  if (!fs.existsSync(dir)) return false;
  return fs.readdirSync(dir, { recursive: true }).some((f) => /\.(spec|test)\.[cm]?[jt]sx?$/.test(String(f)));
}

const total = { passed: 0, failed: 0, skipped: 0 };
const notes = [];
/** What was skipped, by name, so a skip is never silent. */
const skippedNames = [];

/** Vitest's report: the tests it did not run. */
function vitestSkips(report) {
  return (report.testResults ?? []).flatMap((file) =>
    (file.assertionResults ?? [])
      .filter((a) => ['pending', 'skipped', 'todo'].includes(a.status))
      .map((a) => `${path.relative(root, file.name)} › ${a.fullName ?? a.title}`),
  );
}

/** Playwright's report: the tests it skipped, through every nested suite. */
function playwrightSkips(suite) {
  const here = (suite.specs ?? []).flatMap((spec) =>
    (spec.tests ?? []).some((t) => t.status === 'skipped') ? [`${spec.file} › ${spec.title}`] : [],
  );
  return [...here, ...(suite.suites ?? []).flatMap(playwrightSkips)];
}

function count(runner, passed, failed, skipped, code) {
  // A non-zero exit with no failing test is still a failure (an unhandled error,
  // a suite that did not load, a server that did not start).
  if (code !== 0 && failed === 0) {
    failed = 1;
    notes.push(`${runner} exited with ${code === -1 ? 'a crash' : `code ${code}`}`);
  }
  total.passed += passed;
  total.failed += failed;
  total.skipped += skipped;
  notes.push(`${runner} ${passed} passed / ${failed} failed${skipped ? ` / ${skipped} skipped` : ''}`);
}

fs.rmSync(reports, { recursive: true, force: true });
fs.mkdirSync(reports, { recursive: true });

// ---- unit: Vitest -----------------------------------------------------------------
{
  const out = path.join(reports, 'vitest.json');
  const code = await run(bin('vitest'), ['run', '--reporter=default', '--reporter=json', `--outputFile.json=${out}`]);
  const r = readJson(out);
  if (!r) {
    count('unit', 0, 1, 0, 0);
    notes.push('unit wrote no report');
  } else {
    // A file that fails to load has no failing test of its own: count it once.
    const brokenFiles = (r.testResults ?? []).filter(
      (f) => f.status === 'failed' && !(f.assertionResults ?? []).some((a) => a.status === 'failed'),
    ).length;
    count(
      'unit',
      r.numPassedTests ?? 0,
      (r.numFailedTests ?? 0) + brokenFiles,
      (r.numPendingTests ?? 0) + (r.numTodoTests ?? 0),
      code,
    );
    skippedNames.push(...vitestSkips(r));
  }
}

// ---- types, style, fuzzing and build: tsc, Biome, clang-format, libFuzzer, Vite ---
// Each counts as one check: the types of every TypeScript file and of the JavaScript
// under @ts-check; the format and lint of the TypeScript, JavaScript and CSS
// (biome.json); the format of the C++ (.clang-format); the fuzz targets, each for
// EASEL_FUZZ_SECONDS (30) on a copy of its corpus (scripts/fuzz.mjs); then dist/
// (which the end-to-end tests serve). The build runs under the build lock: dist/
// must copy a finished WebAssembly module.
const cpp = spawnSync('git', ['ls-files', 'wasm/*.cpp', 'wasm/*.h'], { cwd: root, encoding: 'utf8' })
  .stdout.split('\n')
  .filter(Boolean);
for (const [name, cmd, args] of [
  ['typecheck', bin('tsc'), ['--noEmit']],
  ['lint and format', bin('biome'), ['ci', '--reporter=summary', '.']],
  ['C++ format', 'clang-format', ['--dry-run', '--Werror', ...cpp]],
  ['fuzz', process.execPath, [path.join(root, 'scripts/fuzz.mjs')]],
  ['build', 'flock', ['/tmp/easel-make.lock', bin('vite'), 'build', '--logLevel', 'warn']],
]) {
  console.log(`\ntest: ${name}`);
  const code = await run(cmd, args);
  if (code !== 0) {
    total.failed += 1;
    notes.push(`${name} failed (${code === -1 ? 'crash' : `code ${code}`})`);
  } else {
    total.passed += 1;
    notes.push(`${name} ok`);
  }
}

// ---- e2e: Playwright --------------------------------------------------------------
if (!hasSpecs(path.join(root, 'tests/e2e'))) {
  notes.push('e2e: no specs yet');
} else {
  const out = path.join(reports, 'playwright.json');
  // Free ports, so a dev server someone already runs is neither hit nor reused.
  const devPort = await freePort(Number(process.env.EASEL_DEV_PORT ?? 5173));
  let staticPort = await freePort(Number(process.env.EASEL_STATIC_PORT ?? 4180));
  while (staticPort === devPort) staticPort = await freePort(0);
  console.log(`\ntest: playwright (dev server :${devPort}, static server :${staticPort})`);
  const code = await run(bin('playwright'), ['test'], {
    EASEL_E2E_JSON: out,
    EASEL_DEV_PORT: String(devPort),
    EASEL_STATIC_PORT: String(staticPort),
    PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD: '1',
  });
  const r = readJson(out);
  if (!r?.stats) {
    count('e2e', 0, 1, 0, 0);
    notes.push('e2e wrote no report');
  } else {
    const s = r.stats;
    // Errors outside any test (a web server that did not start, a spec that does not load).
    const outside = (r.errors ?? []).length;
    count('e2e', (s.expected ?? 0) + (s.flaky ?? 0), (s.unexpected ?? 0) + outside, s.skipped ?? 0, code);
    skippedNames.push(...(r.suites ?? []).flatMap(playwrightSkips));
  }
}

console.log(`\ntest: ${notes.join('; ')}${total.skipped ? `; ${total.skipped} skipped in all` : ''}`);
for (const name of skippedNames) console.log(`test: skipped: ${name}`);
console.log(`${total.passed} passed, ${total.failed} failed`);
process.exit(total.failed ? 1 : 0);
