#!/usr/bin/env node
// A soak run: the built demo in headless Chromium for minutes on end, on both ways
// frames reach the page, the shared-memory path (vite preview, with COOP/COEP: cross-
// origin isolated) and the transfer path (scripts/serve-static.mjs on a copy of
// dist/, without them, as the end-to-end tests serve it, service workers off). Every
// few seconds it changes what the page does, through window.easel and the page's own
// controls: each model the page offers, the shadings, the raster variants, canvas
// sizes and debug views; student stages swapped in (the starters, the test suite's
// raster stages) and back to the reference; a malformed model file once a cycle (the
// "Open OBJ/PLY…" input); and once a minute a raster or view stage that never
// returns, which the watchdog must stop, the picture back on a new render thread. A
// cycle is one pass over the models, the same pass each time (two settings a model,
// so that every shading, variant, size and debug view comes up), so that the heaps
// taken after each cycle compare.
//
//   node bench/soak.mjs [--minutes 10] [--step-seconds 2] [--save] [--out DIR]
//   npm run soak -- --minutes 3 --save
//   node bench/soak.mjs --from bench/results/soak.json [--save]   the report again, from a run's JSON
//
// It records, per path: frames drawn; the longest gap between two frames on the
// canvas and what was happening then (the runaway's own gap apart, reported with
// its recovery); each runaway's recovery time; render-thread restarts; after each
// cycle the page's JS heap, the render threads' JS heaps and the module's memory,
// all after a forced garbage collection; console errors and uncaught page errors;
// messages the page showed in its error box; and whether the code set in each tab of
// the code panel is what the editor holds (and keeps in the browser) at the end.
//
// Criteria, each reported with its verdict: the heap flat after warm-up (a least-
// squares slope under 1 MiB per cycle over the cycles after the first two, for the
// page's JS heap and the module's), no stall over 3 s but the runaway's recovery, no
// console error, the code never lost. Like the other benchmarks it reports: it exits
// non-zero only when it cannot measure at all (the page does not start, no frame is
// drawn, no cycle completes).
//
// Writes soak.json and soak.md (its "## Soak" section) into bench/out/ (--out DIR:
// there); --save writes them into bench/results/ and puts the section at the end of
// bench/results/latest.md in place of the one there (the rest stays as it was).
// @ts-check
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { flag, option, resultsDir, root, withBenchPage, writeResult } from './page.mjs';
import { placeSection } from './sections.mjs';

/** @typedef {import('@playwright/test').Page} Page */
/** @typedef {import('@playwright/test').Browser} Browser */
/** @typedef {import('@playwright/test').CDPSession} CDPSession */
/** @typedef {{ ms: number, before: string, during: string }} Gap a gap between two frames, the actions at its ends */
/** @typedef {{ stage: string, ms: number, during: string, ours: boolean }} RunawayEvent */
/**
 * A runaway of the soak's own, timed from when setCode answered.
 * @typedef {{ at: number, stage: string, setCode: string, recovered: boolean, event: { stage: string, ms: number } | null,
 *   reportedMs: number | null, backMs: number | null, frozenMs: number | null, active: string[], codeKept: boolean }} Recovery
 */
/** @typedef {{ cycle: number, at: number, js: number, module: number, workers: number[], restarts: number }} HeapSample restarts: render threads replaced so far */
/** @typedef {{ at: number, during: string, tabs: number, lost: string[] }} CodeCheck */
/** @typedef {{ at: number, file: string, said: string | null, modelKept: boolean }} MalformedFile */
/**
 * What the page's monitor saw (installMonitor).
 * @typedef {{ frames: number, longest: Gap | null, slow: Gap[], slowMore: number, runaways: RunawayEvent[],
 *   stageErrors: { stage: string, kind: string, message: string, during: string }[], stageErrorsMore: number,
 *   presented: number }} Monitor
 */
/**
 * One path's run, as soakPath gathered it.
 * @typedef {{ where: { name: string, url: string }, offered: { isolated: boolean, path: string, rasters: string[] },
 *   models: string[], elapsedS: number, cycles: number, frames: number, monitor: Monitor, runaways: Recovery[],
 *   samples: HeapSample[], codeChecks: CodeCheck[], lostAtEnd: string[],
 *   consoleErrors: { at: number, during: string, text: string }[], shown: { during: string, text: string }[],
 *   malformed: MalformedFile[], failures: { during: string, message: string }[], workersStarted: number,
 *   rebuiltBy: number | null, stoppedBecause: string }} PathRun
 */
/** @typedef {ReturnType<typeof summarize>} PathResult */

const minutes = Number(option('minutes', 10));
const stepMs = Number(option('step-seconds', 2)) * 1000;
const previewPort = Number(option('port', 4390)); // not 4190: fetch refuses that port (sieve)
const staticPort = Number(option('static-port', 4391));
const VIEWPORT = { width: 1680, height: 960 }; // both side panels open, the code panel among them

const MiB = 2 ** 20;
const STALL_LIMIT_MS = 3000;
const HEAP_LIMIT = MiB; // growth per cycle
const WARMUP_CYCLES = 2;
const RUNAWAY_EVERY_MS = 60_000;
const FIRST_RUNAWAY_MS = 30_000;
// Student stages run on the models up to the bunny's size, where the starters' frames
// stay well under the watchdog's 2 s; before a larger model they go back to the reference.
const STUDENT_MAX_TRIANGLES = 70_000;

// What the soak goes through: the models (those the page offers), web/src/engine/
// options.ts's shadings and debug views, the raster variants the page names, sizes.
const MODELS = ['teapot', 'spot', 'bunny', 'dragon-48k', 'dragon-202k', 'dragon'];
const SHADINGS = ['gouraud', 'flat', 'phong', 'textured', 'wireframe', 'bump'];
const DEBUG_VIEWS = ['none', 'overdraw', 'depth', 'normals', 'triangles'];
const SIZES = [
  [320, 240],
  [800, 600],
  [1280, 720],
];

const read = (/** @type {string} */ file) => fs.readFileSync(path.join(root, file), 'utf8');
const STARTERS = Object.fromEntries(
  ['object', 'world', 'view', 'screen', 'raster', 'helpers'].map((t) => [t, read(`web/src/panel/starters/${t}.js`)]),
);
/** @type {[string, string][]} The raster stage a cycle sets first, in turn. */
const RASTER_STAGES = [
  [read('tests/stages/raster-halfspace.js'), 'a half-space raster stage'],
  [read('tests/stages/raster-accessors.js'), 'a raster stage written with accessors'],
  [STARTERS.raster, 'the raster starter'],
];
/**
 * What each cycle does with student code on its small models, in order: tabs set
 * and run (a tab, its text, what it is), or every stage back to the reference ('').
 * @type {[string, string, string][][]}
 */
const STUDENT_PLAN = [
  [['raster', '', '']], // RASTER_STAGES, in turn
  [
    ['object', STARTERS.object, 'the object starter'],
    ['world', STARTERS.world, 'the world starter'],
  ],
  [
    ['view', STARTERS.view, 'the view starter'],
    ['screen', STARTERS.screen, 'the screen starter'],
    ['helpers', STARTERS.helpers, 'the helpers starter, sent again to the stages'],
  ],
  [['', '', '']],
];
/** @type {[string, string][]} */
const RUNAWAYS = [
  ['raster', 'export default function raster(frame) {\n  while (true) {}\n}\n'],
  ['view', 'export default function view(frame) {\n  while (true) {}\n}\n'],
];

/** A binary PLY of one triangle whose header promises two faces: the bytes end in the second. */
function truncatedPly() {
  const header =
    'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n' +
    'element face 2\nproperty list uchar int vertex_indices\nend_header\n';
  const vertices = Buffer.from(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).buffer);
  return Buffer.concat([Buffer.from(header), vertices, Buffer.from([3, 0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0])]);
}
const MALFORMED = [
  { name: 'past-the-end.obj', mimeType: 'text/plain', buffer: Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n') },
  { name: 'truncated.ply', mimeType: 'application/octet-stream', buffer: truncatedPly() },
  {
    name: 'not-deflate.obj.gz',
    mimeType: 'application/octet-stream',
    buffer: Buffer.from([0x1f, 0x8b, 8, 0, 0, 0, 0, 0, 0, 3, 0xff, 0xff, 0xff, 0xff, 1, 2, 3]),
  },
];

const sleep = (/** @type {number} */ ms) => new Promise((resolve) => setTimeout(resolve, ms));

/**
 * `promise`, or a rejection after `ms`.
 * @template T
 * @param {Promise<T>} promise
 * @param {number} ms
 * @param {string} what
 * @returns {Promise<T>}
 */
function within(promise, ms, what) {
  /** @type {NodeJS.Timeout | undefined} */
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`${what}: no answer within ${ms / 1000} s`)), ms);
  });
  return /** @type {Promise<T>} */ (Promise.race([promise, timeout]).finally(() => clearTimeout(timer)));
}

/**
 * The least-squares slope of y against x (per unit of x); null with fewer than two points.
 * @param {number[]} xs
 * @param {number[]} ys
 */
function slope(xs, ys) {
  const n = xs.length;
  if (n < 2) return null;
  const mx = xs.reduce((a, b) => a + b, 0) / n;
  const my = ys.reduce((a, b) => a + b, 0) / n;
  let sxy = 0,
    sxx = 0;
  for (let i = 0; i < n; i++) {
    sxy += (xs[i] - mx) * (ys[i] - my);
    sxx += (xs[i] - mx) ** 2;
  }
  return sxx ? sxy / sxx : 0;
}

/**
 * The least-squares slope within groups, one line a group with a common slope (each
 * group a render thread's life: a restart gives the module and the thread's heap a
 * fresh start); null without a group of two points.
 * @param {number[]} xs
 * @param {number[]} ys
 * @param {number[]} groups
 */
function slopeWithin(xs, ys, groups) {
  let sxy = 0,
    sxx = 0;
  for (const g of new Set(groups)) {
    const at = groups.flatMap((h, i) => (h === g ? [i] : []));
    if (at.length < 2) continue;
    const mx = at.reduce((a, i) => a + xs[i], 0) / at.length;
    const my = at.reduce((a, i) => a + ys[i], 0) / at.length;
    for (const i of at) {
      sxy += (xs[i] - mx) * (ys[i] - my);
      sxx += (xs[i] - mx) ** 2;
    }
  }
  return sxx ? sxy / sxx : null;
}

// ---- in the page ---------------------------------------------------------------

/**
 * Installed once window.easel is ready: notes every frame put on the canvas (an
 * animation-frame poll of stats().presentedFrames), the gaps between them with the
 * action under way at either end, and the engine's runaway and stage-error events.
 * While a runaway of the soak's own is on (__soak.runaway), its gaps are kept apart.
 */
function installMonitor() {
  const w = /** @type {any} */ (window);
  const easel = window.easel;
  const s = {
    label: 'starting',
    labelAtLast: 'starting',
    frames: 0,
    lastAt: performance.now(),
    longest: /** @type {any} */ (null),
    slow: /** @type {any[]} */ ([]),
    slowMore: 0,
    runaway: /** @type {any} */ (null),
    runaways: /** @type {any[]} */ ([]),
    stageErrors: /** @type {any[]} */ ([]),
    stageErrorsMore: 0,
  };
  w.__soak = s;
  let seen = easel.stats().presentedFrames;
  const tick = () => {
    requestAnimationFrame(tick);
    const n = easel.stats().presentedFrames;
    if (n === seen) return;
    const now = performance.now();
    s.frames += n - seen;
    seen = n;
    const gap = { ms: Math.round(now - s.lastAt), before: s.labelAtLast, during: s.label };
    const r = s.runaway;
    if (r && !r.backAt) {
      r.longestGapMs = Math.max(r.longestGapMs ?? 0, gap.ms);
      if (r.eventAt !== undefined) {
        r.backAt = now;
        r.frozenMs = gap.ms;
      }
    } else {
      if (!s.longest || gap.ms > s.longest.ms) s.longest = gap;
      if (gap.ms > 1000) {
        if (s.slow.length < 100) s.slow.push(gap);
        else s.slowMore++;
      }
    }
    s.lastAt = now;
    s.labelAtLast = s.label;
  };
  requestAnimationFrame(tick);
  easel.student.on((e) => {
    const at = performance.now();
    if (e.type === 'runaway') {
      const r = s.runaway;
      const ours = !!r && r.eventAt === undefined;
      s.runaways.push({ stage: e.stage, ms: e.ms, during: s.label, ours });
      if (ours) {
        r.eventAt = at;
        r.event = { stage: e.stage, ms: e.ms };
      }
    } else if (e.type === 'stage-error') {
      if (s.stageErrors.length < 50)
        s.stageErrors.push({ stage: e.stage, kind: e.kind, message: e.error.message, during: s.label });
      else s.stageErrorsMore++;
    }
  });
}

/**
 * A runaway stage of the soak's own: sets it, waits for the watchdog's report and the
 * first frame after it. Times from when setCode answered (the next frame hangs).
 * @param {[string, string]} arg the stage and its source
 */
async function runawayInPage([stage, source]) {
  const s = /** @type {any} */ (window).__soak;
  /** @type {any} */
  const r = { from: performance.now(), setCodeAt: 0, eventAt: undefined, backAt: 0, frozenMs: 0, event: null };
  s.runaway = r;
  const result = await window.easel.student.setCode(/** @type {any} */ (stage), source);
  r.setCodeAt = performance.now();
  const deadline = r.setCodeAt + 15_000;
  while (!r.backAt && performance.now() < deadline) await new Promise((resolve) => setTimeout(resolve, 20));
  s.runaway = null;
  const since = (/** @type {number | undefined} */ t) => (t ? Math.round(t - r.setCodeAt) : null);
  return {
    stage,
    setCode: result.ok ? 'ok' : (result.error?.message ?? 'failed'),
    recovered: !!r.backAt,
    event: r.event,
    reportedMs: since(r.eventAt),
    backMs: since(r.backAt),
    frozenMs: r.frozenMs || null,
    active: window.easel.student.active(),
    codeKept: window.easel.student.getCode(/** @type {any} */ (stage)) === source,
  };
}

/** What the error box over the canvas says (dismissed, as a person would), or null. */
function errorBoxInPage() {
  const box = document.getElementById('error');
  if (!box || box.hidden) return null;
  const text = `${box.querySelector('strong')?.textContent ?? ''}: ${box.querySelector('pre')?.textContent ?? ''}`;
  /** @type {HTMLElement | null} */ (box.querySelector('.close'))?.click();
  return text;
}

/**
 * Each tab's code against what was set: what the panel holds, what the editor shows
 * with the tab open (with `show`), and what the browser keeps (null: nothing saved yet).
 * @param {{ expected: Record<string, string>, show: boolean }} arg
 */
function codeInPage({ expected, show }) {
  /** @type {Record<string, { held: string, shown: string | null, stored: string | null }>} */
  const out = {};
  for (const tab of Object.keys(expected)) {
    let shown = null;
    if (show) {
      document.getElementById(`code-tab-${tab}`)?.click();
      const content = /** @type {any} */ (document.querySelector('#code-editor .cm-content'));
      shown = content?.cmTile?.root?.view?.state.doc.toString() ?? null;
    }
    out[tab] = {
      held: window.easel.student.getCode(/** @type {any} */ (tab)),
      shown,
      stored: localStorage.getItem(`easel.code.demo.${tab}`),
    };
  }
  return out;
}

// ---- the render threads' heaps, through the page's DevTools session -------------

/**
 * The page's dedicated workers (the render thread, a standby one while student code
 * runs), reached through the page's own CDP session as child targets.
 * @param {CDPSession} cdp
 */
async function workerTargets(cdp) {
  /** @type {Map<string, string>} */
  const sessions = new Map();
  /** @type {Map<number, (reply: any) => void>} */
  const waiting = new Map();
  let id = 0;
  cdp.on('Target.attachedToTarget', (e) => {
    if (e.targetInfo.type === 'worker') sessions.set(e.sessionId, e.targetInfo.url);
  });
  cdp.on('Target.detachedFromTarget', (e) => {
    if (e.sessionId) sessions.delete(e.sessionId);
  });
  cdp.on('Target.receivedMessageFromTarget', (e) => {
    const message = JSON.parse(e.message);
    waiting.get(message.id)?.(message);
    waiting.delete(message.id);
  });
  await cdp.send('Target.setAutoAttach', { autoAttach: true, waitForDebuggerOnStart: false, flatten: false });
  /** @param {string} sessionId @param {string} method */
  const send = (sessionId, method) => {
    const n = ++id;
    const reply = new Promise((resolve) => waiting.set(n, resolve));
    cdp.send('Target.sendMessageToTarget', { sessionId, message: JSON.stringify({ id: n, method }) }).catch(() => {});
    return within(reply, 10_000, method).finally(() => waiting.delete(n));
  };
  /** The JS heap in use of each worker, after a garbage collection; a busy one is left out. */
  return async () => {
    const heaps = [];
    for (const sessionId of [...sessions.keys()]) {
      try {
        await send(sessionId, 'HeapProfiler.collectGarbage');
        const reply = await send(sessionId, 'Runtime.getHeapUsage');
        if (reply.result) heaps.push(reply.result.usedSize);
      } catch {}
    }
    return heaps;
  };
}

// ---- one path --------------------------------------------------------------------

/**
 * The soak on one path, in a fresh browser context: its own render thread, module,
 * storage and DevTools session.
 * @param {Browser} browser
 * @param {{ name: string, url: string, serviceWorkers: 'allow' | 'block', live: boolean }} where live: served
 *   from dist/ itself, which a build during the run would replace
 */
async function soakPath(browser, where) {
  const context = await browser.newContext({ viewport: VIEWPORT, serviceWorkers: where.serviceWorkers });
  const page = await context.newPage();
  const started = Date.now();
  const seconds = () => Math.round((Date.now() - started) / 100) / 10;
  let label = 'opening the page';
  /** @type {{ at: number, during: string, text: string }[]} */
  const consoleErrors = [];
  const noteError = (/** @type {string} */ text) => consoleErrors.push({ at: seconds(), during: label, text });
  page.on('console', (m) => {
    if (m.type() === 'error' && !m.worker()) noteError(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => noteError(`pageerror: ${e.message}`));
  let workersStarted = 0;
  page.on('worker', (worker) => {
    workersStarted++;
    worker.on('console', (m) => {
      if (m.type() === 'error') noteError(`worker console: ${m.text()}`);
    });
  });

  await page.goto(where.url);
  await page.waitForFunction(() => window.easel?.ready !== undefined, undefined, { timeout: 60_000 });
  await within(
    page.evaluate(() => window.easel.ready),
    90_000,
    'easel.ready',
  );
  const offered = await page.evaluate(() => ({
    isolated: crossOriginIsolated,
    path: window.easel.stats().path,
    models: window.easel.models(),
    rasters: window.easel.variants('raster'),
  }));
  await page.evaluate(installMonitor);
  const cdp = await context.newCDPSession(page);
  const workerHeaps = await workerTargets(cdp);
  const models = MODELS.filter((m) => offered.models.includes(m));
  // Triangles a model has: the deployment's list (the generated teapot is small).
  /** @type {{ name: string, triangles: number }[]} */
  const listed = await (await fetch(new URL('models/index.json', where.url))).json();
  const triangles = Object.fromEntries(models.map((m) => [m, listed.find((l) => l.name === m)?.triangles ?? 0]));
  console.log(
    `soak: ${where.name} path (${offered.path}, cross-origin isolated: ${offered.isolated}): ${models.join(', ')}; ${offered.rasters.join(', ')}`,
  );

  /** @type {Record<string, string>} */
  const lastSet = {}; // each tab's text, as the soak last set it
  /** @type {{ during: string, message: string }[]} */
  const failures = [];
  // The page stopped drawing for good (a render thread that did not start again, or
  // nothing answering): the rest of the run would measure nothing.
  let stoppedBecause = '';
  const stopped = () => {
    if (!stoppedBecause && runaways.some((r) => !r.recovered)) stoppedBecause = 'a runaway was not recovered';
    if (!stoppedBecause && failedInARow >= 3)
      stoppedBecause = `three actions failed in a row, the last: ${failures[failures.length - 1].message}`;
    return stoppedBecause !== '';
  };
  let failedInARow = 0;
  /** @type {{ during: string, text: string }[]} */
  const shown = []; // what the error box said, but for the malformed files
  /** @type {MalformedFile[]} */
  const malformed = [];
  /** @type {Recovery[]} */
  const runaways = [];
  /** @type {HeapSample[]} */
  const samples = [];
  /** @type {CodeCheck[]} */
  const codeChecks = [];
  const state = { model: '', shading: '', raster: '', size: '', debug: '', student: /** @type {string[]} */ ([]) };
  const describe = () =>
    `${state.model}, ${state.shading}, ${state.raster}, ${state.size}, debug ${state.debug}` +
    (state.student.length ? `, student ${state.student.join('+')}` : '');

  /** Runs `action` under `name`, noting a failure (the soak goes on). */
  const step = async (/** @type {string} */ name, /** @type {() => Promise<unknown>} */ action, timeoutMs = 60_000) => {
    label = `${name} [${describe()}]`;
    await page.evaluate((l) => {
      /** @type {any} */ (window).__soak.label = l;
    }, label);
    try {
      await within(action(), timeoutMs, name);
      failedInARow = 0;
    } catch (error) {
      failedInARow++;
      failures.push({ during: label, message: String(/** @type {Error} */ (error).message).split('\n')[0] });
    }
    const said = await page.evaluate(errorBoxInPage);
    if (said) shown.push({ during: label, text: said });
  };
  const refreshStudent = async () => {
    state.student = await page.evaluate(() => window.easel.student.active());
  };
  const useReference = () =>
    step('every stage back to the reference', async () => {
      await page.evaluate(() => {
        for (const s of window.easel.student.active()) window.easel.student.useReference(s);
      });
      await refreshStudent();
    });
  const setCode = (/** @type {string} */ tab, /** @type {string} */ text, /** @type {string} */ what) =>
    step(`set ${tab}: ${what}`, async () => {
      lastSet[tab] = text;
      const result = await page.evaluate(
        ([t, s]) => window.easel.student.setCode(/** @type {any} */ (t), s),
        [tab, text],
      );
      await refreshStudent();
      if (!result.ok) throw new Error(`setCode ${tab}: ${result.error?.message}`);
    });
  const checkCode = async (/** @type {boolean} */ show) => {
    const found = await page.evaluate(codeInPage, { expected: lastSet, show });
    const lost = Object.entries(found)
      .filter(([tab, f]) => {
        const stored = f.stored ?? STARTERS[tab];
        return f.held !== lastSet[tab] || (f.shown !== null && f.shown !== lastSet[tab]) || stored !== lastSet[tab];
      })
      .map(([tab]) => tab);
    codeChecks.push({ at: seconds(), during: label, tabs: Object.keys(found).length, lost });
    return lost;
  };

  const built0 = builtAt();
  /** @type {number | null} */
  let rebuiltBy = null; // seconds into the path when dist/ was seen rebuilt
  const watchBuild = () => {
    if (where.live && rebuiltBy === null && builtAt() !== built0) {
      rebuiltBy = seconds();
      console.warn(
        `soak: ${where.name}: dist/ was rebuilt during the run (seen at ${rebuiltBy} s): the page's files changed under it`,
      );
    }
  };
  const frames0 = await page.evaluate(() => window.easel.stats().presentedFrames);
  const deadline = Date.now() + minutes * 60_000;
  let nextRunaway = Date.now() + FIRST_RUNAWAY_MS;
  let cycles = 0;
  for (let cycle = 0; Date.now() < deadline; cycle++) {
    let complete = true;
    let smallSeen = 0;
    for (let i = 0; i < models.length; i++) {
      if (Date.now() >= deadline) {
        complete = false;
        break;
      }
      const model = models[i];
      const small = triangles[model] <= STUDENT_MAX_TRIANGLES;
      if (!small && state.student.length) await useReference();
      await step(`load ${model}`, () => page.evaluate((m) => window.easel.load(m), model), 180_000);
      state.model = model;
      // Two settings a model, the same every cycle, so that cycles compare: over a cycle
      // every shading, raster variant, size and debug view comes up.
      for (const [n, [a, b, c, d]] of [
        [i, i, i, i],
        [i + 3, i + 2, i + 1, i + 2],
      ].entries()) {
        const [width, height] = SIZES[c % SIZES.length];
        const options = {
          shading: SHADINGS[a % SHADINGS.length],
          raster: offered.rasters[b % offered.rasters.length],
          width,
          height,
          debug: DEBUG_VIEWS[d % DEBUG_VIEWS.length],
        };
        await step(
          `set ${options.shading}, ${options.raster}, ${width}x${height}, debug ${options.debug}`,
          async () => {
            Object.assign(state, { ...options, size: `${width}x${height}` });
            await page.evaluate((o) => {
              window.easel.set(/** @type {any} */ (o));
              return window.easel.frame();
            }, options);
          },
        );
        if (n === 0) await sleep(stepMs / 2);
      }
      const plan = small ? (STUDENT_PLAN[smallSeen++] ?? []) : [];
      for (const [tab, text, what] of plan) {
        if (!tab) await useReference();
        else if (tab === 'raster' && !text) await setCode(tab, ...RASTER_STAGES[cycle % RASTER_STAGES.length]);
        else await setCode(tab, text, what);
      }
      if (i === 0) {
        const file = MALFORMED[cycle % MALFORMED.length];
        await step(`open ${file.name} (malformed)`, async () => {
          const before = await page.evaluate(() => window.easel.stats().trianglesIn);
          await page.locator('input#file').setInputFiles(file);
          await page.waitForFunction(() => !document.getElementById('error')?.hidden, undefined, { timeout: 20_000 });
          const said = await page.evaluate(errorBoxInPage);
          await page.evaluate(() => window.easel.frame());
          const after = await page.evaluate(() => window.easel.stats().trianglesIn);
          malformed.push({ at: seconds(), file: file.name, said, modelKept: after === before });
        });
        if (Date.now() >= nextRunaway) {
          nextRunaway = Date.now() + RUNAWAY_EVERY_MS;
          const [stage, source] = RUNAWAYS[runaways.length % RUNAWAYS.length];
          await step(`a ${stage} stage that never returns`, async () => {
            lastSet[stage] = source;
            const r = await page.evaluate(runawayInPage, /** @type {[string, string]} */ ([stage, source]));
            runaways.push({ at: seconds(), ...r });
            await refreshStudent();
            console.log(
              `soak: ${where.name}: runaway ${stage}: ${r.recovered ? `reported after ${r.reportedMs} ms, frames back after ${r.backMs} ms` : 'not recovered'}`,
            );
          });
        }
      }
      await sleep(stepMs / 2);
      if (stopped()) {
        complete = false;
        break;
      }
    }
    if (!complete) break;
    cycles++;
    watchBuild();
    label = `after cycle ${cycles} [${describe()}]`;
    await checkCode(false);
    await cdp.send('HeapProfiler.collectGarbage');
    const { usedSize } = await cdp.send('Runtime.getHeapUsage');
    const workers = await workerHeaps();
    const [moduleBytes, restarts] = await page.evaluate(() => [
      window.easel.stats().heapBytes,
      /** @type {any} */ (window).__soak.runaways.length,
    ]);
    samples.push({ cycle: cycles, at: seconds(), js: usedSize, module: moduleBytes, workers, restarts });
    console.log(
      `soak: ${where.name}: cycle ${cycles} at ${seconds()} s: JS heap ${(usedSize / MiB).toFixed(2)} MiB, module ${(moduleBytes / MiB).toFixed(0)} MiB, render threads ${workers.map((b) => (b / MiB).toFixed(2)).join(' + ')} MiB`,
    );
  }

  // The end: every tab shown in the editor, after the autosave's delay.
  await sleep(1000);
  label = 'the end';
  const lostAtEnd = await checkCode(true);
  watchBuild();
  stopped();
  const monitor = await page.evaluate(() => {
    const s = /** @type {any} */ (window).__soak;
    return {
      frames: s.frames,
      longest: s.longest,
      slow: s.slow,
      slowMore: s.slowMore,
      runaways: s.runaways,
      stageErrors: s.stageErrors,
      stageErrorsMore: s.stageErrorsMore,
      presented: window.easel.stats().presentedFrames,
    };
  });
  await context.close();
  return summarize({
    where,
    offered,
    models,
    elapsedS: seconds(),
    cycles,
    frames: monitor.presented - frames0,
    monitor,
    runaways,
    samples,
    codeChecks,
    lostAtEnd,
    consoleErrors,
    shown,
    malformed,
    failures,
    workersStarted,
    rebuiltBy,
    stoppedBecause,
  });
}

/**
 * The figures of one path and the verdict of each criterion.
 * @param {PathRun} r
 */
function summarize(r) {
  const after = r.samples.filter((s) => s.cycle > WARMUP_CYCLES);
  const perCycle = (/** @type {(s: HeapSample) => number} */ of) =>
    slope(
      after.map((s) => s.cycle),
      after.map(of),
    );
  const jsSlope = perCycle((s) => s.js);
  const moduleSlope = perCycle((s) => s.module);
  const threads = (/** @type {HeapSample} */ s) => s.workers.reduce((a, b) => a + b, 0);
  const workersSlope = perCycle(threads);
  const perThread = (/** @type {(s: HeapSample) => number} */ of) =>
    slopeWithin(
      after.map((s) => s.cycle),
      after.map(of),
      after.map((s) => s.restarts),
    );
  const longest = r.monitor.longest;
  const ours = r.monitor.runaways.filter((e) => e.ours).length;
  const codeKept = r.codeChecks.every((c) => c.lost.length === 0);
  const heapFlat = jsSlope === null || moduleSlope === null ? null : jsSlope < HEAP_LIMIT && moduleSlope < HEAP_LIMIT;
  return {
    path: r.where.name,
    url: r.where.url,
    framePath: r.offered.path,
    crossOriginIsolated: r.offered.isolated,
    models: r.models,
    rasters: r.offered.rasters,
    minutes: Math.round((r.elapsedS / 60) * 100) / 100,
    cycles: r.cycles,
    frames: r.frames,
    framesPerSecond: Math.round((r.frames / r.elapsedS) * 10) / 10,
    longestStall: longest ? { ms: longest.ms, before: longest.before, during: longest.during } : null,
    stallsOver1s: r.monitor.slow,
    stallsOver1sNotListed: r.monitor.slowMore,
    runawayRecoveries: r.runaways,
    workerRestarts: {
      total: r.monitor.runaways.length,
      runaways: ours,
      other: r.monitor.runaways.filter((e) => !e.ours),
    },
    renderThreadsStarted: r.workersStarted,
    stoppedEarly: r.stoppedBecause || null,
    distRebuiltDuringRunAtS: r.rebuiltBy,
    heap: {
      samples: r.samples,
      warmupCycles: WARMUP_CYCLES,
      jsSlopeBytesPerCycle: jsSlope,
      moduleSlopeBytesPerCycle: moduleSlope,
      renderThreadsJsSlopeBytesPerCycle: workersSlope,
      // Between restarts: what one render thread and its module gather a cycle.
      moduleSlopeWithinThreadBytesPerCycle: perThread((s) => s.module),
      renderThreadsJsSlopeWithinThreadBytesPerCycle: perThread(threads),
    },
    consoleErrors: r.consoleErrors,
    stageErrors: r.monitor.stageErrors,
    stageErrorsNotListed: r.monitor.stageErrorsMore,
    errorBox: r.shown,
    malformedFiles: r.malformed,
    actionsFailed: r.failures,
    codeChecks: r.codeChecks,
    codeKept,
    codeLostAtEnd: r.lostAtEnd,
    verdicts: {
      heapFlat,
      noStallOver3s: longest ? longest.ms <= STALL_LIMIT_MS : null,
      noConsoleErrors: r.consoleErrors.length === 0,
      codeNeverLost: codeKept,
    },
  };
}

// ---- the report ------------------------------------------------------------------

const mib = (/** @type {number | null} */ b) =>
  b === null ? '—' : `${(b / MiB).toFixed(b && Math.abs(b) < MiB / 10 ? 3 : 2)} MiB`;
const verdict = (/** @type {boolean | null} */ v) => (v === null ? 'not measured' : v ? 'holds' : '**fails**');
const cell = (/** @type {string} */ s) => s.replace(/\|/g, '\\|').replace(/\n/g, ' ');

/**
 * The "## Soak" section.
 * @param {{ minutes: number, stepSeconds: number, date: string, browserVersion: string, cores: number,
 *   commit: string | null, dirty: boolean | null, paths: PathResult[] }} result
 */
function markdown(result) {
  const paths = result.paths;
  const row = (/** @type {string} */ name, /** @type {(p: PathResult) => string} */ of) =>
    `| ${name} | ${paths.map((p) => cell(of(p))).join(' | ')} |`;
  const heapRange = (/** @type {PathResult} */ p, /** @type {'js' | 'module'} */ key) => {
    const s = p.heap.samples;
    return s.length ? `${mib(s[0][key])} → ${mib(s[s.length - 1][key])}` : '';
  };
  const lines = [
    '## Soak',
    '',
    `\`npm run soak\` (\`bench/soak.mjs\`): the built demo for ${result.minutes} minutes on each path, in Chromium ${result.browserVersion} (headless, ${result.cores} cores), ${result.date.slice(0, 10)}, commit ${result.commit ? result.commit.slice(0, 7) : 'unknown'}${result.dirty ? ' with uncommitted changes' : ''}. ` +
      `About every ${result.stepSeconds / 2} s it changes what the page does (two settings a model, each held ${result.stepSeconds / 2} s): the models (${paths[0]?.models.join(', ')}), shadings, raster variants, sizes (${SIZES.map((s) => s.join('x')).join(', ')}) and debug views; student stages in and out (the starters, the tests' raster stages); a malformed model file a cycle; a stage that never returns once a minute. ` +
      `A cycle is one pass over the models, the same pass each time. Heaps are taken after each cycle, after a forced garbage collection; the slope is the least-squares fit over the cycles after the first ${WARMUP_CYCLES}.`,
    '',
    `| | ${paths.map((p) => `${p.path} path (${p.crossOriginIsolated ? 'cross-origin isolated' : 'not isolated'}; stats().path ${p.framePath})`).join(' | ')} |`,
    `| --- | ${paths.map(() => '---').join(' | ')} |`,
    row('minutes, cycles', (p) => `${p.minutes}, ${p.cycles}`),
    row('frames drawn', (p) => `${p.frames.toLocaleString('en-US')} (${p.framesPerSecond} a second)`),
    row('longest stall between frames', (p) =>
      p.longestStall ? `${p.longestStall.ms} ms, during: ${p.longestStall.during}` : '—',
    ),
    row('stalls over 1 s', (p) => String(p.stallsOver1s.length + p.stallsOver1sNotListed)),
    row('runaway recoveries (frames back after)', (p) =>
      p.runawayRecoveries.length
        ? p.runawayRecoveries
            .map((r) =>
              r.recovered ? `${r.stage} ${((r.backMs ?? 0) / 1000).toFixed(2)} s` : `${r.stage} not recovered`,
            )
            .join(', ')
        : 'none',
    ),
    row(
      'render-thread restarts',
      (p) =>
        `${p.workerRestarts.total} (${p.workerRestarts.runaways} the soak's runaways, ${p.workerRestarts.other.length} other)`,
    ),
    row('page JS heap per cycle', (p) => `${mib(p.heap.jsSlopeBytesPerCycle)} (${heapRange(p, 'js')})`),
    row("module's memory per cycle", (p) => `${mib(p.heap.moduleSlopeBytesPerCycle)} (${heapRange(p, 'module')})`),
    row(
      'render threads\u2019 JS heap per cycle (information): overall, within one thread',
      (p) =>
        `${mib(p.heap.renderThreadsJsSlopeBytesPerCycle)}, ${mib(p.heap.renderThreadsJsSlopeWithinThreadBytesPerCycle)}`,
    ),
    row('console errors', (p) => String(p.consoleErrors.length)),
    row(
      'malformed files refused, model kept',
      (p) => `${p.malformedFiles.filter((m) => m.said && m.modelKept).length} of ${p.malformedFiles.length}`,
    ),
    row('code in the editor at the end', (p) =>
      p.codeLostAtEnd.length ? `lost: ${p.codeLostAtEnd.join(', ')}` : 'as set',
    ),
    row('heap flat after warm-up (< 1 MiB a cycle)', (p) => verdict(p.verdicts.heapFlat)),
    row('no stall over 3 s but the runaway\u2019s', (p) => verdict(p.verdicts.noStallOver3s)),
    row('no console errors', (p) => verdict(p.verdicts.noConsoleErrors)),
    row('code never lost', (p) => verdict(p.verdicts.codeNeverLost)),
  ];
  for (const p of paths) {
    const notes = [
      ...(p.stoppedEarly ? [`stopped early: ${p.stoppedEarly}`] : []),
      ...(p.distRebuiltDuringRunAtS !== null
        ? [
            `dist/ was rebuilt during this path (seen ${p.distRebuiltDuringRunAtS} s in): what followed ran on replaced files`,
          ]
        : []),
      ...p.consoleErrors.slice(0, 10).map((e) => `console error at ${e.at} s (${e.during}): ${e.text}`),
      ...p.stallsOver1s.filter((s) => s.ms > STALL_LIMIT_MS).map((s) => `stall of ${s.ms} ms: ${s.during}`),
      ...p.workerRestarts.other.map((e) => `restart not the soak's: ${e.stage} after ${e.ms} ms (${e.during})`),
      ...p.errorBox.slice(0, 10).map((e) => `the page said "${e.text}" (${e.during})`),
      ...p.actionsFailed.slice(0, 10).map((f) => `could not ${f.during}: ${f.message}`),
      ...p.stageErrors.slice(0, 5).map((e) => `${e.stage} stage error (${e.kind}): ${e.message} (${e.during})`),
    ];
    if (notes.length) lines.push('', `${p.path} path:`, '', ...notes.map((n) => `- ${cell(n)}`));
  }
  return `${lines.join('\n')}\n`;
}

// ---- main ------------------------------------------------------------------------

/** When dist/ was last built: a build during the run replaces the page's files under it. */
const builtAt = () => fs.statSync(path.join(root, 'dist/index.html')).mtimeMs;

/** A copy of dist/ for the transfer path, taken between builds (they hold the lock). */
function snapshotDist() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'easel-soak-'));
  const copy = path.join(dir, 'dist');
  const r = spawnSync('flock', ['/tmp/easel-make.lock', 'cp', '-a', path.join(root, 'dist'), copy]);
  if (r.status !== 0) fs.cpSync(path.join(root, 'dist'), copy, { recursive: true });
  return { dir, copy };
}

/**
 * Serves a copy of dist/ as a static host without COOP/COEP would (scripts/serve-static.mjs).
 * @param {number} port
 * @param {string} dir
 */
async function startStatic(port, dir) {
  const server = spawn(
    process.execPath,
    ['scripts/serve-static.mjs', '--dir', dir, '--port', String(port), '--host', '127.0.0.1'],
    { cwd: root, stdio: 'ignore' },
  );
  const url = `http://127.0.0.1:${port}/`;
  for (let i = 0; i < 150; i++) {
    try {
      if ((await fetch(url)).ok) return { server, url };
    } catch {}
    await sleep(200);
  }
  server.kill();
  throw new Error(`the static server did not answer on ${url}`);
}

/** The report again from a soak.json (--from FILE), without running: after a change to the report. */
function reportFrom(/** @type {string} */ file) {
  const result = JSON.parse(fs.readFileSync(file, 'utf8'));
  const section = markdown({ ...result, paths: result.paths.filter((/** @type {any} */ p) => !('failed' in p)) });
  const dir = resultsDir();
  fs.mkdirSync(dir, { recursive: true });
  fs.writeFileSync(path.join(dir, 'soak.md'), section);
  if (flag('save')) placeSection(path.join(root, 'bench/results/latest.md'), section);
  process.stdout.write(section);
}

async function main() {
  if (option('from', '')) return reportFrom(option('from', ''));
  if (!(minutes > 0) || !(stepMs > 0)) throw new Error('--minutes and --step-seconds must be positive numbers');
  const started = performance.now();
  if (!fs.existsSync(path.join(root, 'dist/index.html'))) throw new Error('no dist/: run `npm run build` first');
  // vite preview (the shared path) serves dist/ itself; the transfer path a copy of it.
  const snapshot = snapshotDist();
  const { server, url: staticURL } = await startStatic(staticPort, snapshot.copy);
  try {
    await withBenchPage(
      { port: previewPort, viewport: VIEWPORT },
      async (/** @type {Page} */ first, /** @type {any} */ environment) => {
        const browser = first.context().browser();
        if (!browser) throw new Error('no browser');
        const previewURL = first.url();
        await first.close(); // each path gets a context of its own
        const paths = [];
        for (const where of [
          { name: 'shared', url: previewURL, serviceWorkers: /** @type {const} */ ('allow'), live: true },
          { name: 'transfer', url: staticURL, serviceWorkers: /** @type {const} */ ('block'), live: false },
        ]) {
          try {
            paths.push(await soakPath(browser, where));
          } catch (error) {
            console.error(`soak: ${where.name} path: could not measure: ${/** @type {Error} */ (error).message}`);
            paths.push({ path: where.name, url: where.url, failed: /** @type {Error} */ (error).message });
          }
        }
        const measured = paths.filter((p) => !('failed' in p));
        const result = {
          ...environment,
          date: new Date().toISOString(),
          minutes,
          stepSeconds: stepMs / 1000,
          elapsedS: Math.round((performance.now() - started) / 1000),
          criteria: {
            heap: `least-squares slope under ${HEAP_LIMIT / MiB} MiB a cycle after ${WARMUP_CYCLES} cycles, page JS heap and module memory`,
            stall: `no gap between frames over ${STALL_LIMIT_MS} ms but a runaway's recovery`,
            console: 'no console error, no uncaught page error',
            code: 'every tab holds, shows and keeps what was set',
          },
          paths,
        };
        const dir = resultsDir();
        writeResult('soak.json', { ...environment, isolated: 'on the shared path' }, result, dir);
        const section = markdown({ ...result, paths: measured });
        fs.writeFileSync(path.join(dir, 'soak.md'), section);
        if (flag('save')) {
          placeSection(path.join(root, 'bench/results/latest.md'), section);
          console.log('soak: the "## Soak" section of bench/results/latest.md is this run\u2019s');
        }
        process.stdout.write(`\n${section}\n`);
        const unmeasured = paths.filter((p) => 'failed' in p || !p.frames || !p.cycles);
        if (unmeasured.length) {
          console.error(`soak: could not measure the ${unmeasured.map((p) => p.path).join(' and ')} path`);
          process.exitCode = 1;
        }
      },
    );
  } finally {
    server.kill();
    fs.rmSync(snapshot.dir, { recursive: true, force: true });
  }
}

main().catch((e) => {
  console.error(`soak: ${e.message}`);
  process.exit(1);
});
