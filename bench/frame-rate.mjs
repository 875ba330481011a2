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
import { option, withBenchPage, writeResult } from './page.mjs';

const list = (name, fallback) => option(name, fallback).split(',').filter(Boolean);

const frames = Number(option('frames', 100));
const models = list('models', 'teapot,bunny,dragon');
const modes = list('modes', 'gouraud');
const rasters = list('rasters', 'halfspace');
const port = Number(option('port', 4273)); // not 4190: fetch refuses that port (sieve)

async function main() {
  await withBenchPage({ port, viewport: { width: 1280, height: 800 } }, async (page, environment) => {
    const rows = [];
    for (const model of models) {
      const counts = await page.evaluate((m) => window.easel.load(m), model);
      for (const shading of modes) {
        for (const raster of rasters) {
          await page.evaluate((o) => window.easel.set(o), { width: 800, height: 600, shading, raster, zbuffer: raster !== 'canvas2d', cull: true, debug: 'none' });
          const r = await page.evaluate((n) => window.easel.bench(n), frames);
          const stats = await page.evaluate(() => window.easel.stats());
          rows.push({ model, triangles: counts.triangles, shading, raster, ...r, trianglesDrawn: stats.trianglesDrawn, heapBytes: stats.heapBytes, streams: stats.streams });
          const split = Object.entries(r.stages).map(([k, v]) => `${k} ${v.toFixed(2)}`).join(', ');
          console.log(`${model.padEnd(12)} ${String(counts.triangles).padStart(8)} tris  ${shading.padEnd(9)} ${raster.padEnd(9)} median ${r.medianMs.toFixed(2).padStart(7)} ms  p95 ${r.p95Ms.toFixed(2).padStart(7)} ms  ${r.fps.toFixed(1).padStart(6)} fps  [${split}]`);
        }
      }
    }
    writeResult('frame-rate.json', environment, { ...environment, width: 800, height: 600, frames, date: new Date().toISOString(), rows });
  });
}

main().catch((e) => {
  console.error(`bench: ${e.message}`);
  process.exit(1);
});
