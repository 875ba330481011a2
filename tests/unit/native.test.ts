// The native stress check (wasm/tools/check.cpp): the pipeline driven through its
// C API under AddressSanitizer and UndefinedBehaviorSanitizer, over every shape,
// shading, raster variant, debug view and a set of hard cameras and meshes. Builds
// it with make (`make -C wasm check`), runs it, and fails with its output when any
// check fails or a sanitizer reports.
import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const binary = path.join(root, 'wasm/build/native/check');

const hasCompiler = spawnSync('g++', ['--version']).status === 0;
if (!hasCompiler) console.warn('native.test.ts: skipped, g++ is not installed (the native check needs it)');

// The first build compiles the whole core with sanitizers (about 1 min on 2 cores),
// after waiting for anyone else's build holding the lock; the run takes under a minute.
const kTimeoutMs = 15 * 60_000;

// Keeps the end of a long output, where the summary and any sanitizer report are.
function tail(text: string, lines = 400): string {
  const all = text.split('\n');
  return all.length <= lines ? text : `... (${all.length - lines} lines before)\n${all.slice(-lines).join('\n')}`;
}

describe('native stress check', () => {
  it.skipIf(!hasCompiler)(
    hasCompiler ? 'passes under ASan and UBSan' : 'passes under ASan and UBSan (skipped: g++ is not installed)',
    () => {
      try {
        execFileSync('flock', ['/tmp/easel-make.lock', 'make', '-C', 'wasm', 'check', '-j2'], {
          cwd: root,
          encoding: 'utf8',
          stdio: 'pipe',
          maxBuffer: 64 << 20,
        });
      } catch (e: any) {
        throw new Error(`make -C wasm check failed:\n${tail(`${e.stdout ?? ''}\n${e.stderr ?? e.message}`)}`);
      }

      // stdout and stderr into one file, so that a sanitizer's report stays next to
      // the check's own lines about the same frame.
      const log = path.join(os.tmpdir(), `easel-native-check-${process.pid}.log`);
      const fd = fs.openSync(log, 'w');
      const run = spawnSync(binary, [], {
        cwd: root,
        stdio: ['ignore', fd, fd],
        timeout: kTimeoutMs,
        env: {
          ...process.env,
          // AddressSanitizer stops at its first report, leaks included. UBSan reports
          // each kind of UB once and goes on; the check counts every report as a
          // failure (its exit status is then 1), and the output is searched below too.
          ASAN_OPTIONS: 'halt_on_error=1:detect_leaks=1:abort_on_error=0',
          UBSAN_OPTIONS: 'halt_on_error=0:print_stacktrace=1:print_summary=1',
        },
      });
      fs.closeSync(fd);
      const output = fs.readFileSync(log, 'utf8');
      fs.rmSync(log, { force: true });
      const how = run.error
        ? `${run.error.message}`
        : run.signal
          ? `signal ${run.signal}`
          : `exit status ${run.status}`;
      expect(run.status, `native check failed (${how}):\n${tail(output)}`).toBe(0);
      expect(output, `sanitizer report in the output:\n${tail(output)}`).not.toMatch(/runtime error:|Sanitizer/);
      expect(output).toMatch(/^OK: \d+ checks, 0 failed/m);
    },
    kTimeoutMs,
  );
});
