#!/usr/bin/env node
// Speed against error: drives the built page in headless Chromium through
// window.easel and measures every renderer (each raster variant of the pipeline,
// the browser's Canvas 2D and WebGL2, and WebGL2 as an application uses it,
// outside the pipeline) on the paper's models: frame rate, error
// against the exact reference and against WebGL2, memory, cost against work, and
// the hard cases (bench/hard-cases.mjs).
//
//   npm run bench                       the full set (about eight minutes here)
//   npm run bench -- --quick            a reduced set in under two minutes, for CI
//   npm run bench -- --models teapot,spot --renderers easel:halfspace,webgl2,webgl2-app
//   npm run bench -- --plan tiny        two rows, in seconds: checks the benchmark itself
//   npm run bench -- --save             the repository's results: into bench/results/
//   npm run bench -- --out <dir>        results there instead
//
// Writes latest.json (with the commit, browser, core count and date it measured),
// latest.md, speed-error.svg and time-triangles.svg into bench/out/ (ignored by git).
// Only --save writes them to bench/results/, the results the repository keeps, and
// copies the JSON and the plots to web/public/bench/ for the demo's Benchmarks
// view; a quick or partial run never replaces the full set by accident. It never
// fails because a figure is slow: it exits
// non-zero only when it cannot measure (the page does not load, a renderer errors).
// The plans, the in-page measurement, the plots and the report are shared with
// that view (web/src/ui/benchmarks/).
import fs from 'node:fs';
import path from 'node:path';
import { measureHardCases } from './hard-cases.mjs';
import { flag, option, resultsDir, root, withBenchPage, writeResult } from './page.mjs';
import { placeResults } from './place-results.mjs';
import { sectionOf } from './sections.mjs';
import * as f from '../web/src/ui/benchmarks/format.js';
import { costFits } from '../web/src/ui/benchmarks/fit.js';
import { measureRow } from '../web/src/ui/benchmarks/measure.js';
import { PLANS, planRows, rendererNames, renderersOf, SIZE } from '../web/src/ui/benchmarks/plan.js';
import { speedErrorPlot, timeTrianglesPlot } from '../web/src/ui/benchmarks/plots.js';
import { markdownReport } from '../web/src/ui/benchmarks/report.js';

const planName = flag('quick') ? 'quick' : option('plan', 'full');
const only = (name) => option(name, '').split(',').filter(Boolean);
const onlyModels = only('models');
const onlyRenderers = only('renderers');
const port = Number(option('port', 4274)); // not 4190: fetch refuses that port (sieve)

/** The plan, narrowed to the models and renderers asked for on the command line. */
function chosenPlan() {
  const plan = PLANS[planName];
  if (!plan) throw new Error(`no plan ${JSON.stringify(planName)}; the plans are: ${Object.keys(PLANS).join(', ')}`);
  return {
    ...plan,
    models: onlyModels.length ? plan.models.filter((m) => onlyModels.includes(m.model)) : plan.models,
    renderers: onlyRenderers.length ? onlyRenderers : plan.renderers,
  };
}

const rowName = (spec) => `${spec.model}, ${spec.mode}, ${spec.renderer}`;

function describe(row) {
  const e = row.error
    ? `coverage ${f.percent(row.error.coverage).padStart(7)} mean ${f.diff(row.error.meanDiff).padStart(6)}`
    : 'no reference'.padEnd(27);
  const gl = row.versusWebgl2
    ? `  vs webgl2: coverage ${f.percent(row.versusWebgl2.coverage)} mean ${f.diff(row.versusWebgl2.meanDiff)}`
    : '';
  return `${row.model.padEnd(12)} ${f.count(row.triangles).padStart(8)}  ${row.mode.padEnd(9)} ${row.renderer.padEnd(16)} ${f.fps(row.fps).padStart(6)} fps  ${f.ms(row.medianMs).padStart(7)} ms (p95 ${f.ms(row.p95Ms)})  ${e}${gl}`;
}

/** Every row of the plan, each model in a fresh page (so that its heap holds that
 * scene and what came after, not the models before). A row that errors is recorded
 * and the run goes on; a model that does not load takes its rows with it. */
async function measureRows(reopen, specs) {
  const rows = [];
  const failures = [];
  let page = null;
  let unloaded = '';
  for (const spec of specs) {
    if (spec.model === unloaded) {
      failures.push({ what: rowName(spec), message: 'the model did not load' });
      continue;
    }
    try {
      if (spec.load) page = await reopen();
      const row = await page.evaluate(measureRow, spec);
      rows.push(row);
      console.log(describe(row));
    } catch (error) {
      const message = error.message.split('\n')[0];
      if (spec.load) unloaded = spec.model;
      failures.push({ what: rowName(spec), message });
      console.error(`${rowName(spec)}: could not measure: ${message}`);
    }
  }
  return { rows, failures };
}

function writeOutputs(result, environment) {
  const results = resultsDir();
  writeResult('latest.json', environment, result, results);
  // The soak's section of the latest.md there (soak.mjs) stays under the new report.
  const soak = sectionOf(path.join(results, 'latest.md'), 'Soak');
  const files = {
    'latest.md': soak ? `${markdownReport(result).trimEnd()}\n\n${soak}` : markdownReport(result),
    'speed-error.svg': speedErrorPlot(result.rows),
    'time-triangles.svg': timeTrianglesPlot(result.rows),
  };
  for (const [name, text] of Object.entries(files)) fs.writeFileSync(path.join(results, name), text);
  console.log(`bench: wrote ${path.relative(root, results) || results}/{${Object.keys(files).join(',')}}`);
  if (results !== path.join(root, 'bench/results')) {
    console.log("bench: the repository's results (bench/results/) are unchanged: --save writes there");
    return;
  }
  placeResults({ force: true });
}

async function main() {
  const started = performance.now();
  const plan = chosenPlan();
  const failed = await withBenchPage(
    { port, viewport: { width: 1680, height: 960 } },
    async (page, environment, reopen) => {
      const offered = await page.evaluate(() => ({
        variants: window.easel.variants('raster'),
        outside: Object.keys(window.easelBaselines ?? {}),
        models: window.easel.models(),
        threads: window.easel.availableThreads(),
      }));
      const renderers = rendererNames(offered.variants, offered.outside, offered.threads);
      if (!renderers.includes('webgl2'))
        console.warn('bench: this build has no webgl2 renderer: no baseline, no figures against WebGL2');
      const { rows: specs, missing } = planRows(plan, { renderers, models: offered.models });
      for (const model of missing) console.warn(`bench: ${model} is not in this deployment (npm run models)`);
      console.log(`bench: the ${planName} set, ${specs.length} rows: ${renderersOf(specs).join(', ')}`);
      const { rows, failures } = await measureRows(reopen, specs);
      console.log('bench: hard cases');
      const hardCases = await measureHardCases(await reopen()).catch((error) => {
        failures.push({ what: 'the hard cases', message: error.message });
        return [];
      });
      const result = {
        ...environment,
        ...SIZE,
        plan: planName,
        date: new Date().toISOString(),
        elapsedS: (performance.now() - started) / 1000,
        rows,
        costFits: costFits(rows),
        hardCases,
        missing,
        failures,
      };
      writeOutputs(result, environment);
      return failures.length;
    },
  );
  console.log(`bench: ${Math.round((performance.now() - started) / 1000)} s`);
  if (failed) {
    console.error(`bench: ${failed} measurements failed (see "Not measured" in latest.md)`);
    process.exit(1);
  }
}

main().catch((e) => {
  console.error(`bench: ${e.message}`);
  process.exit(1);
});
