#!/usr/bin/env node
// The README's picture of the demo: the built page (dist/) under `vite preview`,
// the Stanford Bunny in Gouraud shading with the live profiler, at 1680 x 960, in
// Debian's Chromium. Build first (the build lock keeps builds in a tree apart):
//
//   flock /tmp/easel-make.lock npx vite build && node scripts/screenshot.mjs [--out docs/demo.png]
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { CHROMIUM } from './chromium.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const outIndex = process.argv.indexOf('--out');
const out = path.resolve(root, outIndex > 0 ? process.argv[outIndex + 1] : 'docs/demo.png');
const VIEWPORT = { width: 1680, height: 960 };
// The profiler averages over the last second: let it fill before the picture.
const SETTLE_MS = 1500;

if (!fs.existsSync(path.join(root, 'dist/index.html'))) {
  console.error('screenshot: no dist/; build first: flock /tmp/easel-make.lock npx vite build');
  process.exit(1);
}

/** A port no one listens on now. */
function freePort() {
  return new Promise((resolve, reject) => {
    const server = net.createServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

/** Resolves once `url` answers, or rejects after `ms`. */
async function waitFor(url, ms, server) {
  const end = Date.now() + ms;
  while (Date.now() < end) {
    if (server.exitCode !== null) throw new Error(`vite preview exited with code ${server.exitCode}`);
    try {
      const response = await fetch(url);
      if (response.ok) return;
    } catch {
      // not up yet
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`${url} did not answer within ${ms / 1000} s`);
}

const port = await freePort();
const url = `http://127.0.0.1:${port}/`;
// The preview server sends COOP/COEP (vite.config.ts): frames in shared memory.
const server = spawn(
  process.execPath,
  [
    path.join(root, 'node_modules/vite/bin/vite.js'),
    'preview',
    '--host',
    '127.0.0.1',
    '--port',
    String(port),
    '--strictPort',
  ],
  { cwd: root, stdio: ['ignore', 'ignore', 'inherit'] },
);

let browser = null;
try {
  await waitFor(url, 30_000, server);
  browser = await chromium.launch(CHROMIUM);
  const page = await browser.newPage({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(url);
  await page.waitForFunction(() => window.easel?.ready !== undefined);
  await page.evaluate(async () => {
    const e = window.easel;
    await e.ready;
    await e.load('bunny');
    e.set({ shading: 'gouraud' });
    await e.frame();
  });
  await page.waitForTimeout(SETTLE_MS);
  await page.evaluate(() => window.easel.frame());
  if (errors.length) throw new Error(`the page reported errors:\n${errors.join('\n')}`);
  fs.mkdirSync(path.dirname(out), { recursive: true });
  await page.screenshot({ path: out });
  console.log(`screenshot: ${path.relative(root, out)} (bunny, ${VIEWPORT.width}x${VIEWPORT.height})`);
} catch (error) {
  console.error(`screenshot: ${error instanceof Error ? error.message : error}`);
  process.exitCode = 1;
} finally {
  await browser?.close();
  server.kill();
}
