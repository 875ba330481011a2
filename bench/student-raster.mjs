#!/usr/bin/env node
// The paper's Figure 5 against its Figure 6, in the browser: the frame rate of the
// bunny with the reference C++ raster stage, with a straightforward JavaScript
// half-space raster stage written on the frame's arrays (tests/stages/
// raster-halfspace.js), and with the same algorithm written with accessors
// (tests/stages/raster-accessors.js: getScreenTriangle, setPixel). All three in
// one run, in one page, through window.easel, rows taken in turns so that a
// change in the machine's speed falls on all of them alike.
//
//   vite build && node bench/student-raster.mjs [--frames 60] [--rounds 3] [--shading flat] [--contract off]
//
// Checks the pictures too: the accessor stage must draw exactly what the direct one
// draws, and both are compared with the reference. Prints a table and writes
// student-raster.json to bench/out/ (bench/results/ with --save, or --out <dir>).
import fs from 'node:fs';
import path from 'node:path';
import { median, option, root, withBenchPage, writeResult } from './page.mjs';

const frames = Number(option('frames', 60));
const rounds = Number(option('rounds', 3));
const shading = option('shading', 'flat');
const contract = option('contract', 'on') !== 'off';
const model = option('model', 'bunny');
const port = Number(option('port', 4191));

const ROWS = [
  { name: 'reference', style: 'C++ half-space raster (the reference stage)', file: null },
  { name: 'js-direct', style: 'JavaScript, direct arrays (Figure 5)', file: 'tests/stages/raster-halfspace.js' },
  { name: 'js-accessors', style: 'JavaScript, accessors (Figure 6)', file: 'tests/stages/raster-accessors.js' },
];

/** Puts a row's raster stage in place; resolves once a frame with it is on the canvas. */
async function use(page, row) {
  if (!row.file) {
    await page.evaluate(() => {
      window.easel.student.useReference('raster');
      return window.easel.frame();
    });
    return;
  }
  const source = fs.readFileSync(path.join(root, row.file), 'utf8');
  const result = await page.evaluate((s) => window.easel.student.setCode('raster', s), source);
  if (!result.ok) throw new Error(`${row.file}: ${JSON.stringify(result.error)}`);
  await page.evaluate(() => window.easel.frame());
  const active = await page.evaluate(() => window.easel.student.active());
  if (!active.includes('raster')) throw new Error(`${row.file} is not running (a stage error?)`);
}

/** The picture of the current state, fingerprinted, and its difference from the reference. */
async function picture(page, name) {
  return page.evaluate(async (name) => {
    const c = await window.easel.student.compare();
    const rgba = c.student.data;
    (window.__pictures ??= {})[name] = rgba;
    let hash = 0;
    let covered = 0;
    for (let i = 0; i < rgba.length; i += 4) {
      hash = (Math.imul(hash, 31) + rgba[i] + (rgba[i + 1] << 8) + (rgba[i + 2] << 16)) | 0;
      if (rgba[i] !== rgba[0] || rgba[i + 1] !== rgba[1] || rgba[i + 2] !== rgba[2]) covered++;
    }
    return { hash, covered, differing: c.differing };
  }, name);
}

async function main() {
  await withBenchPage({ port, viewport: { width: 1400, height: 900 } }, async (page, environment) => {
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.evaluate(() => {
      window.__stageErrors = [];
      window.easel.student.on((e) => e.type !== 'profile' && window.__stageErrors.push(e));
    });
    const counts = await page.evaluate((m) => window.easel.load(m), model);
    await page.evaluate((o) => window.easel.set(o), {
      width: 800,
      height: 600,
      shading,
      raster: 'halfspace',
      zbuffer: true,
      cull: true,
      debug: 'none',
    });
    await page.evaluate((on) => window.easel.student.setContractCheck(on), contract);

    // The pictures first: each JavaScript stage against the reference, and against each other.
    const pictures = {};
    for (const row of ROWS.slice(1)) {
      await use(page, row);
      pictures[row.name] = await picture(page, row.name);
    }
    const sameAsDirect = await page.evaluate(() => {
      const a = window.__pictures['js-direct'],
        b = window.__pictures['js-accessors'];
      return a.length === b.length && a.every((v, i) => v === b[i]);
    });

    const samples = Object.fromEntries(ROWS.map((r) => [r.name, []]));
    for (let round = 0; round < rounds; round++) {
      for (const row of ROWS) {
        await use(page, row);
        const r = await page.evaluate((n) => window.easel.bench(n), frames);
        const active = await page.evaluate(() => window.easel.student.active());
        if (row.file && !active.includes('raster'))
          throw new Error(
            `${row.name} stopped during the benchmark: ${JSON.stringify(await page.evaluate(() => window.__stageErrors))}`,
          );
        samples[row.name].push(r);
      }
    }
    await page.evaluate(() => window.easel.student.useReference('raster'));

    const rows = ROWS.map((row) => {
      const runs = samples[row.name];
      const m = (f) => median(runs.map(f));
      const stages = Object.fromEntries(Object.keys(runs[0].stages).map((k) => [k, m((r) => r.stages[k])]));
      return {
        name: row.name,
        style: row.style,
        medianMs: m((r) => r.medianMs),
        p95Ms: m((r) => r.p95Ms),
        fps: m((r) => r.fps),
        rasterMs: stages.raster,
        renderMs: m((r) => r.renderMs),
        stages,
        rounds: runs.map((r) => ({ medianMs: r.medianMs, p95Ms: r.p95Ms, fps: r.fps, rasterMs: r.stages.raster })),
        ...(row.file
          ? {
              file: row.file,
              differingFromReference: pictures[row.name].differing,
              coveredPixels: pictures[row.name].covered,
            }
          : {}),
      };
    });
    const ref = rows[0];
    console.log(
      `${model} (${counts.triangles} triangles), 800x600, ${shading}, z-buffer on, contract check ${contract ? 'on' : 'off'}; ${rounds} rounds of ${frames} frames, medians`,
    );
    console.log(
      `${'raster stage'.padEnd(46)} ${'median ms'.padStart(10)} ${'p95 ms'.padStart(8)} ${'fps'.padStart(7)} ${'raster ms'.padStart(10)} ${'vs ref'.padStart(7)}  differing px`,
    );
    for (const r of rows) {
      const slower = r === ref ? '' : `${(r.rasterMs / ref.rasterMs).toFixed(1)}x`;
      const diff = r.differingFromReference === undefined ? '' : String(r.differingFromReference);
      console.log(
        `${r.style.padEnd(46)} ${r.medianMs.toFixed(2).padStart(10)} ${r.p95Ms.toFixed(2).padStart(8)} ${r.fps.toFixed(1).padStart(7)} ${r.rasterMs.toFixed(2).padStart(10)} ${slower.padStart(7)}  ${diff}`,
      );
    }
    const direct = rows[1],
      accessors = rows[2];
    const cost = (100 * (accessors.rasterMs - direct.rasterMs)) / direct.rasterMs;
    console.log(
      `accessors against direct arrays: raster stage ${cost >= 0 ? '+' : ''}${cost.toFixed(0)}% time, ${accessors.fps.toFixed(1)} against ${direct.fps.toFixed(1)} fps; same picture: ${sameAsDirect}`,
    );
    const stageErrors = await page.evaluate(() => window.__stageErrors);
    const out = {
      ...environment,
      model,
      triangles: counts.triangles,
      width: 800,
      height: 600,
      shading,
      zbuffer: true,
      contract,
      frames,
      rounds,
      date: new Date().toISOString(),
      rows,
      accessorsCostPercent: cost,
      accessorsPictureEqualsDirect: sameAsDirect,
      stageErrors,
      pageErrors: errors,
    };
    writeResult('student-raster.json', environment, out);
    if (!sameAsDirect) throw new Error('the accessor stage drew a different picture from the direct one');
    if (stageErrors.length) throw new Error(`stage errors during the run: ${JSON.stringify(stageErrors)}`);
  });
}

main().catch((e) => {
  console.error(`bench: ${e.message}`);
  process.exit(1);
});
