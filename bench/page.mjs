// What the benchmarks share: their options, and the built page (dist/) opened in
// headless Chromium under vite preview, which sends COOP/COEP (the shared-memory
// path), with window.easel ready.
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { CHROMIUM } from '../scripts/chromium.mjs';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

/** The value after --name on the command line, or the fallback. */
export function option(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 && process.argv[i + 1] ? process.argv[i + 1] : fallback;
}

/** Whether --name is on the command line. */
export const flag = (name) => process.argv.includes(`--${name}`);

/** Where a run's results go: --out, else bench/results/ (the repository's results)
 * with --save, else bench/out/ (ignored by git), so that a quick or partial run
 * never replaces the full set by accident. */
export function resultsDir() {
  const out = option('out', '');
  if (out) return path.resolve(out);
  return path.join(root, flag('save') ? 'bench/results' : 'bench/out');
}

export const median = (values) => {
  const s = [...values].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

async function startPreview(port) {
  const server = spawn(
    process.execPath,
    ['node_modules/vite/bin/vite.js', 'preview', '--host', '127.0.0.1', '--port', String(port), '--strictPort'],
    {
      cwd: root,
      stdio: 'ignore',
    },
  );
  const url = `http://127.0.0.1:${port}/`;
  for (let i = 0; i < 300; i++) {
    try {
      if ((await fetch(url)).ok) return { server, url };
    } catch {}
    await new Promise((r) => setTimeout(r, 200));
  }
  server.kill();
  throw new Error(`vite preview did not answer on ${url}`);
}

async function openEasel(browser, url, viewport) {
  const page = await browser.newPage({ viewport });
  await page.goto(url);
  await page.waitForFunction(() => window.easel?.ready !== undefined);
  await page.evaluate(() => window.easel.ready);
  return page;
}

/**
 * Runs `measure(page, environment, reopen)` on the built page and closes everything
 * after. `reopen()` closes the page and resolves to a fresh one: its own render
 * thread and module, whose memory holds only what comes after.
 * Pick a port fetch accepts (not 4190: that is sieve's, and refused).
 */
export async function withBenchPage({ port, viewport }, measure) {
  if (!fs.existsSync(path.join(root, 'dist/index.html'))) throw new Error('no dist/: run `npm run build` first');
  const { server, url } = await startPreview(port);
  const browser = await chromium.launch(CHROMIUM);
  try {
    let page = await openEasel(browser, url, viewport);
    const reopen = async () => {
      await page.close();
      page = await openEasel(browser, url, viewport);
      return page;
    };
    const environment = {
      ...(await page.evaluate(() => ({
        browser: navigator.userAgent,
        cores: navigator.hardwareConcurrency,
        isolated: crossOriginIsolated,
      }))),
      browserVersion: browser.version(),
      ...commitMeasured(),
    };
    return await measure(page, environment, reopen);
  } finally {
    await browser.close();
    server.kill();
  }
}

/** The commit measured, and whether the code had changes beside it (results and the
 * files setup places do not count); nulls outside a git checkout. */
export function commitMeasured() {
  const git = (...args) => spawnSync('git', args, { cwd: root, encoding: 'utf8' });
  const head = git('rev-parse', 'HEAD');
  if (head.status !== 0) return { commit: null, dirty: null };
  const changes = git('status', '--porcelain', '--untracked-files=no', '--', '.', ':!bench/results', ':!web/public');
  return { commit: head.stdout.trim(), dirty: changes.stdout.trim() !== '' };
}

/** Writes a result file into `dir` and says so, with the browser and commit it measured. */
export function writeResult(name, environment, result, dir = resultsDir()) {
  fs.mkdirSync(dir, { recursive: true });
  fs.writeFileSync(path.join(dir, name), JSON.stringify(result, null, 2));
  const commit = environment.commit
    ? `, commit ${environment.commit.slice(0, 7)}${environment.dirty ? ' with changes' : ''}`
    : '';
  console.log(
    `bench: Chromium ${environment.browserVersion}, ${environment.cores} cores, cross-origin isolated: ${environment.isolated}${commit}; wrote ${path.relative(root, path.join(dir, name))}`,
  );
}
