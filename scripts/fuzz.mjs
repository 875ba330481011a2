#!/usr/bin/env node
// The fuzz targets of wasm/fuzz/ (libFuzzer, AddressSanitizer, UndefinedBehaviorSanitizer):
// builds them (make -C wasm fuzz, under the build lock), then runs each for a
// bounded time from its seed corpus, wasm/fuzz/corpus/<target>/.
//
//   node scripts/fuzz.mjs [target ...]            30 s a target (EASEL_FUZZ_SECONDS), on a copy of the corpus
//   node scripts/fuzz.mjs --seconds 120           another time, still on a copy
//   npm run fuzz -- --minutes 10 [target ...]     10 min a target; what it finds that covers something new is
//                                                 merged into the committed corpus
//
// Each target prints one line: executions, executions a second, coverage (edges
// and features), the corpus, findings. A finding is a crash, a sanitizer report, a
// violated property, a timeout or running out of memory; its input is saved in
// test-results/fuzz/<target>/ and named with the command that reproduces it, and
// the end of the target's log (test-results/fuzz/<target>.log) is printed. The exit
// code is non-zero on any finding or a failed build.
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const fuzzDir = path.join(root, 'wasm/fuzz');
const binDir = path.join(root, 'wasm/build/fuzz');
const results = path.join(root, 'test-results/fuzz');

function option(name) {
  const i = process.argv.indexOf(`--${name}`);
  if (i < 0) return null;
  const value = Number(process.argv[i + 1]);
  if (!(value > 0)) {
    console.error(`fuzz: --${name} needs a positive number`);
    process.exit(2);
  }
  return value;
}

const minutes = option('minutes');
const seconds = Math.round(
  minutes ? minutes * 60 : (option('seconds') ?? Number(process.env.EASEL_FUZZ_SECONDS ?? 30)),
);
const growCorpus = minutes !== null;
const named = process.argv.slice(2).filter((a, i, all) => !a.startsWith('--') && !all[i - 1]?.startsWith('--'));
const targets = fs
  .readdirSync(fuzzDir)
  .filter((f) => f.endsWith('.cpp'))
  .map((f) => f.slice(0, -4))
  .filter((t) => named.length === 0 || named.includes(t))
  .sort();
for (const t of named) {
  if (!targets.includes(t)) {
    console.error(`fuzz: no target ${t} (wasm/fuzz/${t}.cpp)`);
    process.exit(2);
  }
}

let child = null;
for (const sig of ['SIGINT', 'SIGTERM']) {
  process.on(sig, () => {
    child?.kill(sig);
    process.exit(130);
  });
}

function build() {
  console.log('fuzz: building the targets (make -C wasm fuzz)');
  const r = spawnSync('flock', ['/tmp/easel-make.lock', 'make', '--no-print-directory', '-C', 'wasm', 'fuzz', '-j2'], {
    cwd: root,
    encoding: 'utf8',
  });
  if (r.status === 0) return true;
  console.error(`${r.stdout ?? ''}${r.stderr ?? r.error?.message ?? ''}`.split('\n').slice(-40).join('\n'));
  console.error('fuzz: the build failed (is clang++ installed? scripts/setup.sh installs it)');
  return false;
}

/** Runs a target's binary with libFuzzer's flags; resolves to its exit code, its output in `log`. */
function libFuzzer(target, args, log) {
  return new Promise((resolve) => {
    const out = fs.openSync(log, 'w');
    child = spawn(path.join(binDir, target), args, { cwd: root, stdio: ['ignore', out, out] });
    child.on('error', (e) => resolve({ code: -1, error: e.message }));
    child.on('exit', (code, signal) => resolve({ code: signal ? -1 : code }));
  }).finally(() => (child = null));
}

const count = (n) => Number(n).toLocaleString('en-US');

/** The figures libFuzzer prints at the end (-print_final_stats=1) and on its last status line. */
function figures(text) {
  const stat = (name) => text.match(new RegExp(`stat::${name}:\\s+(\\d+)`))?.[1] ?? '?';
  const status = [...text.matchAll(/cov: (\d+) ft: (\d+) corp: (\d+)/g)].at(-1);
  return {
    execs: stat('number_of_executed_units'),
    perSecond: stat('average_exec_per_sec'),
    cov: status?.[1] ?? '?',
    ft: status?.[2] ?? '?',
    corpus: status?.[3] ?? '?',
    peakMb: stat('peak_rss_mb'),
  };
}

const files = (dir) => (fs.existsSync(dir) ? fs.readdirSync(dir).length : 0);

/** Fuzzes one target on a copy of its corpus; returns the number of findings (0 or 1: libFuzzer stops at the first). */
async function fuzz(target, work) {
  const committed = path.join(fuzzDir, 'corpus', target);
  const corpus = path.join(work, target);
  const artifacts = path.join(results, target);
  fs.mkdirSync(artifacts, { recursive: true });
  fs.mkdirSync(committed, { recursive: true });
  fs.cpSync(committed, corpus, { recursive: true });
  const log = path.join(results, `${target}.log`);
  const run = await libFuzzer(
    target,
    [
      `-max_total_time=${seconds}`,
      '-print_final_stats=1',
      '-timeout=20',
      `-artifact_prefix=${artifacts}${path.sep}`,
      corpus,
    ],
    log,
  );
  const text = fs.readFileSync(log, 'utf8');
  const f = figures(text);
  const saved = [...text.matchAll(/Test unit written to (\S+)/g)].map((m) => path.relative(root, m[1]));
  const found = run.code === 0 ? 0 : 1;
  console.log(
    `fuzz: ${target.padEnd(11)} ${count(f.execs).padStart(11)} execs  ${count(f.perSecond).padStart(7)}/s  ` +
      `cov ${f.cov}  ft ${f.ft}  corpus ${files(committed)} -> ${f.corpus}  ` +
      `peak ${f.peakMb} MB  findings ${found}`,
  );
  if (found) {
    console.log(text.split('\n').slice(-60).join('\n'));
    if (run.error) console.log(`fuzz: ${target}: cannot run: ${run.error}`);
    for (const file of saved)
      console.log(`fuzz: ${target}: finding saved as ${file} (wasm/build/fuzz/${target} ${file})`);
    if (!saved.length) console.log(`fuzz: ${target}: exited with ${run.code}, no input saved (see ${log})`);
  }
  if (growCorpus && !found) merge(target, committed, corpus);
  return found;
}

/**
 * Adds to the committed corpus the fewest new inputs that reach code it does not
 * (a greedy set cover of edges; counting how often an edge runs, as the fuzzing
 * does, would keep hundreds of inputs that differ only in loop counts).
 */
function merge(target, committed, corpus) {
  const before = files(committed);
  const args = ['-set_cover_merge=1', '-use_counters=0', committed, corpus];
  const r = spawnSync(path.join(binDir, target), args, { encoding: 'utf8' });
  if (r.status !== 0) {
    console.log(`fuzz: ${target}: the merge failed:\n${(r.stderr ?? '').split('\n').slice(-20).join('\n')}`);
    return;
  }
  console.log(`fuzz: ${target}: corpus ${before} -> ${files(committed)} files (wasm/fuzz/corpus/${target}/)`);
}

if (!build()) process.exit(1);
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'easel-fuzz-'));
let findings = 0;
try {
  console.log(`fuzz: ${targets.length} targets, ${seconds} s each${growCorpus ? ', growing the corpus' : ''}`);
  for (const target of targets) findings += await fuzz(target, work);
} finally {
  fs.rmSync(work, { recursive: true, force: true });
}
console.log(`fuzz: ${targets.length} targets, ${findings} with findings`);
process.exit(findings ? 1 : 0);
