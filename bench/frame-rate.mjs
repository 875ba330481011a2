#!/usr/bin/env node
// Frame-rate benchmark: drives the built page in headless Chromium through
// window.easel, as a user's browser would run it, and reports each scene's median
// and 95th-percentile frame time with the per-stage split.
//
//   npm run bench                      the default rows (teapot, bunny, dragon)
//   npm run bench -- --frames 200      more frames per row
//   npm run bench -- --models teapot,spot --modes flat,gouraud --rasters dda,halfspace
//
// Writes bench/results/frame-rate.json and prints a table. Runs are compared only
// within one run: the machine is shared and its speed varies.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

function option(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 && process.argv[i + 1] ? process.argv[i + 1] : fallback;
}
const list = (name, fallback) => option(name, fallback).split(',').filter(Boolean);

const frames = Number(option('frames', 100));
const models = list('models', 'teapot,bunny,dragon');
const modes = list('modes', 'gouraud');
const rasters = list('rasters', 'halfspace');
const port = Number(option('port', 4273)); // not 4190: fetch refuses that port (sieve)

/** Serves dist/ with vite preview, which sends COOP/COEP: the shared-memory path. */
async function startPreview() {
  const server = spawn(process.execPath, ['node_modules/vite/bin/vite.js', 'preview', '--host', '127.0.0.1', '--port', String(port), '--strictPort'], {
    cwd: root,
    stdio: 'ignore',
  });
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

async function main() {
  if (!fs.existsSync(path.join(root, 'dist/index.html'))) throw new Error('no dist/: run `npm run build` first');
  const { server, url } = await startPreview();
  const browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  const rows = [];
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await page.goto(url);
    await page.waitForFunction(() => window.easel?.ready !== undefined);
    await page.evaluate(() => window.easel.ready);
    const environment = await page.evaluate(() => ({
      browser: navigator.userAgent,
      cores: navigator.hardwareConcurrency,
      isolated: crossOriginIsolated,
    }));
    for (const model of models) {
      const counts = await page.evaluate((m) => window.easel.load(m), model);
      for (const shading of modes) {
        for (const raster of rasters) {
          await page.evaluate((o) => window.easel.set(o), { width: 800, height: 600, shading, raster, zbuffer: raster !== 'canvas2d', cull: true, debug: 'none' });
          const r = await page.evaluate((n) => window.easel.bench(n), frames);
          const stats = await page.evaluate(() => window.easel.stats());
          const row = { model, triangles: counts.triangles, shading, raster, ...r, trianglesDrawn: stats.trianglesDrawn, heapBytes: stats.heapBytes, streams: stats.streams };
          rows.push(row);
          const split = Object.entries(r.stages).map(([k, v]) => `${k} ${v.toFixed(2)}`).join(', ');
          console.log(`${model.padEnd(12)} ${String(counts.triangles).padStart(8)} tris  ${shading.padEnd(9)} ${raster.padEnd(9)} median ${r.medianMs.toFixed(2).padStart(7)} ms  p95 ${r.p95Ms.toFixed(2).padStart(7)} ms  ${r.fps.toFixed(1).padStart(6)} fps  [${split}]`);
        }
      }
    }
    const out = { ...environment, width: 800, height: 600, frames, date: new Date().toISOString(), rows };
    fs.mkdirSync(path.join(root, 'bench/results'), { recursive: true });
    fs.writeFileSync(path.join(root, 'bench/results/frame-rate.json'), JSON.stringify(out, null, 2));
    console.log(`bench: ${environment.browser.match(/Chrome\/[\d.]+/)?.[0]}, ${environment.cores} cores, cross-origin isolated: ${environment.isolated}; wrote bench/results/frame-rate.json`);
  } finally {
    await browser.close();
    server.kill();
  }
}

main().catch((e) => {
  console.error(`bench: ${e.message}`);
  process.exit(1);
});
