// Student stages end to end, through window.easel.student: code compiled and run
// in the render thread, checked after each stage, put back on the reference when
// it throws or breaks the frame, and a runaway stage stopped without the page
// ever freezing, on both ways frames reach the page.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from '@playwright/test';
import { expect, openEasel, test } from './fixtures';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const HALFSPACE = fs.readFileSync(path.join(root, 'tests/stages/raster-halfspace.js'), 'utf8');
const BACKGROUND = [16, 18, 22];

/** Opens the page with a known background and a log of the engine's events in window.__events. */
async function start(page: Page, url = '/'): Promise<void> {
  await openEasel(page, url);
  await page.evaluate((bg) => {
    const w = window as any;
    w.__events = [];
    w.easel.student.on((e: any) => {
      if (e.type !== 'profile') w.__events.push({ ...e, at: performance.now() });
      else w.__profiles = (w.__profiles ?? 0) + 1;
    });
    w.easel.set({ background: bg, width: 400, height: 300 });
  }, BACKGROUND);
}

const events = (page: Page) => page.evaluate(() => (window as any).__events as any[]);

/** Pixels of the canvas that are not the background, once every change so far shows. */
async function covered(page: Page): Promise<number> {
  return page.evaluate(async (bg) => {
    const { rgba } = await window.easel.pixels();
    let n = 0;
    for (let i = 0; i < rgba.length; i += 4)
      if (rgba[i] !== bg[0] || rgba[i + 1] !== bg[1] || rgba[i + 2] !== bg[2]) n++;
    return n;
  }, BACKGROUND);
}

async function framesArrive(page: Page, count = 5, timeout = 5000): Promise<void> {
  const before = await page.evaluate(() => window.easel.stats().presentedFrames);
  await page.waitForFunction((n) => window.easel.stats().presentedFrames >= n, before + count, { timeout });
}

for (const model of ['teapot', 'bunny']) {
  test(`a JavaScript half-space raster stage matches the reference to the pixel: ${model}, flat`, async ({
    page,
    pageErrors,
  }) => {
    await start(page);
    await page.evaluate((m) => window.easel.load(m), model);
    await page.evaluate(() => window.easel.set({ shading: 'flat', zbuffer: true, cull: true, raster: 'halfspace' }));
    const result = await page.evaluate((source) => window.easel.student.setCode('raster', source), HALFSPACE);
    expect(result).toEqual({ ok: true });
    expect(await page.evaluate(() => window.easel.student.active())).toEqual(['raster']);
    const c = await page.evaluate(async () => {
      const p = await window.easel.student.compare();
      return {
        differing: p.differing,
        width: p.width,
        height: p.height,
        stages: Object.keys(p.referenceStages),
        heat: p.heat.width,
      };
    });
    expect(c.width).toBe(400);
    expect(c.heat).toBe(400);
    expect(c.differing).toBe(0);
    expect(c.stages).toEqual(['object', 'world', 'view', 'screen', 'raster']);
    // The canvas shows the student's picture: the model, drawn by it.
    expect(await covered(page)).toBeGreaterThan(0.02 * 400 * 300);
    await framesArrive(page);
    const stats = await page.evaluate(() => window.easel.stats());
    expect(stats.allocationsLastFrame).toBe(0);
    // The profile reports the student's stage, a few times a second.
    await page.waitForFunction(() => ((window as any).__profiles ?? 0) >= 2);
    expect(await events(page)).toEqual([]);
    expect(pageErrors).toEqual([]);
  });
}

test('a syntax error is reported at its line, and nothing runs', async ({ page }) => {
  await start(page);
  const source = 'export default function raster(frame) {\n  const x = 1;\n  let y = ;\n}\n';
  const result: any = await page.evaluate((s) => window.easel.student.setCode('raster', s), source);
  expect(result.ok).toBe(false);
  expect(result.error?.line).toBe(3);
  expect(result.error?.message).toMatch(/unexpected token/i);
  expect(await page.evaluate(() => window.easel.student.active())).toEqual([]);
  expect(await page.evaluate(() => window.easel.student.getCode('raster'))).toBe(source);
  // A module that throws while it loads: that line too.
  const top = 'const table = [];\ntable.length = -1;\nexport default function raster(frame) {}\n';
  const thrown: any = await page.evaluate((s) => window.easel.student.setCode('raster', s), top);
  expect(thrown.ok).toBe(false);
  expect(thrown.error?.line).toBe(2);
  expect(thrown.error?.message).toMatch(/RangeError/);
});

test('a stage that throws at frame 10: the error at its line, the picture goes on with the reference', async ({
  page,
  pageErrors,
}) => {
  await start(page);
  await page.evaluate(() => window.easel.load('teapot'));
  const lines = HALFSPACE.split('\n');
  const at = lines.findIndex((l) => l.startsWith('export default function raster(frame) {'));
  lines.splice(at, 1, 'let n = 0;', lines[at], "  if (++n === 10) throw new Error('boom');");
  const throwLine = at + 3; // from 1: the line after the function's first line, which moved down by one
  const result = await page.evaluate((s) => window.easel.student.setCode('raster', s), lines.join('\n'));
  expect(result).toEqual({ ok: true });
  await page.waitForFunction(() => (window as any).__events.length > 0, undefined, { timeout: 10_000 });
  const [e] = await events(page);
  expect(e).toMatchObject({
    type: 'stage-error',
    stage: 'raster',
    kind: 'runtime',
    error: { message: 'boom', line: throwLine, column: 25 },
  }); // V8 points at the 'new'
  expect(await page.evaluate(() => window.easel.student.active())).toEqual([]);
  await framesArrive(page, 10);
  expect(await covered(page)).toBeGreaterThan(0.02 * 400 * 300);
  expect(pageErrors).toEqual([]);
});

test('an error in the helpers module is reported there, at its line', async ({ page }) => {
  await start(page);
  const helpers =
    'export function fill(frame, n) {\n  if (n === 3) throw new Error("helper failed");\n  frame.color.fill(0xff00ff00);\n}\n';
  const stage =
    "import { fill } from './helpers.js';\nlet n = 0;\nexport default function raster(frame) {\n  fill(frame, ++n);\n}\n";
  expect(await page.evaluate((h) => window.easel.student.setCode('helpers', h), helpers)).toEqual({ ok: true });
  expect(await page.evaluate((s) => window.easel.student.setCode('raster', s), stage)).toEqual({ ok: true });
  expect(await page.evaluate(() => window.easel.student.getCode('helpers'))).toBe(helpers);
  await page.waitForFunction(() => (window as any).__events.length > 0, undefined, { timeout: 10_000 });
  const [e] = await events(page);
  expect(e).toMatchObject({
    type: 'stage-error',
    stage: 'raster',
    kind: 'runtime',
    error: { message: 'helper failed', line: 2, column: 22, module: 'helpers' },
  });
});

for (const server of ['dev', 'static'] as const) {
  test(`an import the helpers do not have is named as the student wrote it (${server} server)`, async ({
    page,
    devURL,
    staticURL,
  }) => {
    await start(page, server === 'dev' ? `${devURL}/` : `${staticURL}/`);
    expect(await page.evaluate(() => window.easel.student.setCode('helpers', 'export const a = 1;\n'))).toEqual({
      ok: true,
    });
    // The panel's parser accepts this; the render thread's import refuses it.
    const r: any = await page.evaluate(() =>
      window.easel.student.setCode(
        'raster',
        "import { nothere } from './helpers.js';\nexport default () => nothere;\n",
      ),
    );
    expect(r.ok).toBe(false);
    expect(r.error.message).toMatch(/nothere/);
    expect(r.error.message).toContain("'./helpers.js'");
    expect(r.error.message).not.toContain('blob:');
    expect(await page.evaluate(() => window.easel.student.active())).toEqual([]);
  });
}

test('the contract check names the stream and the element', async ({ page }) => {
  await start(page);
  await page.evaluate(() => window.easel.load('cube'));
  // NaN positions out of a world stage.
  await page.evaluate(() =>
    window.easel.student.setCode('world', 'export default function world(f) {\n  f.positions[3 * 5 + 1] = NaN;\n}\n'),
  );
  await page.waitForFunction(() => (window as any).__events.length >= 1);
  // A triangle past the end of the list out of a view stage.
  await page.evaluate(() =>
    window.easel.student.setCode(
      'view',
      'export default function view(f) {\n  f.setVisibleCount(1);\n  f.visible[0] = 1000000;\n}\n',
    ),
  );
  await page.waitForFunction(() => (window as any).__events.length >= 2);
  const [nan, past] = await events(page);
  expect(nan).toMatchObject({ type: 'stage-error', stage: 'world', kind: 'contract' });
  expect(nan.error.message).toBe(
    'after the world stage: position[16] is NaN (vertex 5, y); every value must be a finite number',
  );
  expect(past).toMatchObject({ type: 'stage-error', stage: 'view', kind: 'contract' });
  expect(past.error.message).toMatch(/^after the view stage: visible\[0\] = 1000000 is past the last triangle/);
  // Writes outside the framebuffer through setPixel.
  await page.evaluate(() =>
    window.easel.student.setCode(
      'raster',
      'export default function raster(f) {\n  f.setPixel(f.width, 0, 0xffffffff);\n}\n',
    ),
  );
  await page.waitForFunction(() => (window as any).__events.length >= 3);
  const outside = (await events(page))[2];
  expect(outside.error.message).toBe(
    'after the raster stage: setPixel(400, 0) is outside the 400x300 framebuffer; x must be a whole number from 0 to 399 and y from 0 to 299',
  );
  // With the check off, the same broken stage runs on (a speed run is the student's risk).
  await page.evaluate(() => window.easel.student.setContractCheck(false));
  await page.evaluate(() =>
    window.easel.student.setCode(
      'raster',
      'export default function raster(f) {\n  f.setPixel(f.width, 0, 0xffffffff);\n}\n',
    ),
  );
  await framesArrive(page, 10);
  expect(await page.evaluate(() => window.easel.student.active())).toEqual(['raster']);
  expect((await events(page)).length).toBe(3);
  await page.evaluate(() => window.easel.student.setContractCheck(true));
});

test("an endless loop in a module's top level: setCode fails, the thread restarts", async ({ page }) => {
  await start(page);
  await page.evaluate(() => window.easel.load('teapot'));
  const started = Date.now();
  const result: any = await page.evaluate(() =>
    window.easel.student.setCode('raster', 'while (true) {}\nexport default function raster(frame) {}\n'),
  );
  expect(Date.now() - started).toBeLessThan(4000);
  expect(result.ok).toBe(false);
  expect(result.error.message).toMatch(/restarted/);
  await page.waitForFunction(() => (window as any).__events.some((e: any) => e.type === 'runaway'));
  expect((await events(page)).find((e) => e.type === 'runaway')).toMatchObject({ stage: 'raster' });
  await framesArrive(page);
  expect(await covered(page)).toBeGreaterThan(0.01 * 400 * 300);
  expect(await page.evaluate(() => window.easel.student.active())).toEqual([]);
});

test('after a runaway the new thread draws the very same picture, twice over', async ({ page }) => {
  await start(page);
  await page.evaluate(() => window.easel.load('teapot'));
  await page.evaluate(() => window.easel.set({ shading: 'gouraud', camera: { eye: [3, 2, 6], target: [0, 0.5, 0] } }));
  const fingerprint = () =>
    page.evaluate(async () => {
      const { rgba } = await window.easel.pixels();
      let hash = 0;
      for (let i = 0; i < rgba.length; i++) hash = (Math.imul(hash, 31) + rgba[i]) | 0;
      return hash;
    });
  const before = await fingerprint();
  for (let round = 1; round <= 2; round++) {
    await page.evaluate(() =>
      window.easel.student.setCode('world', 'export default function world(f) {\n  for (;;) {}\n}\n'),
    );
    await page.waitForFunction(
      (n) => (window as any).__events.filter((e: any) => e.type === 'runaway').length >= n,
      round,
      { timeout: 5000 },
    );
    await framesArrive(page);
    expect(await fingerprint()).toBe(before);
  }
  const runaways = (await events(page)).filter((e) => e.type === 'runaway');
  expect(runaways.map((e) => e.stage)).toEqual(['world', 'world']);
});

for (const server of ['dev', 'static'] as const) {
  test(`an endless loop: the page answers, the thread restarts, the picture is back within 3 s (${server} server)`, async ({
    page,
    devURL,
    staticURL,
  }) => {
    await start(page, server === 'dev' ? `${devURL}/` : `${staticURL}/`);
    const path = await page.evaluate(() => window.easel.stats().path);
    expect(path).toBe(server === 'dev' ? 'shared' : 'transfer');
    await page.evaluate(() => window.easel.load('bunny').catch(() => window.easel.load('teapot')));
    await page.evaluate(() => window.easel.set({ shading: 'gouraud' }));
    await framesArrive(page);
    const source = 'export default function raster(frame) {\n  while (true) {}\n}\n';
    const t0 = await page.evaluate(async (s) => {
      const r = await window.easel.student.setCode('raster', s);
      if (!r.ok) throw new Error(r.error?.message);
      return performance.now(); // the next frame hangs from about now
    }, source);

    // The page answers at once, and its controls work, while the render thread is stuck.
    const asked = Date.now();
    await page.evaluate(() => 1 + 1);
    expect(Date.now() - asked).toBeLessThan(500);
    await page.locator('label[for="shading-flat"]').click({ timeout: 1000 });
    await expect(page.locator('#shading-flat')).toBeChecked({ timeout: 1000 });
    if (await page.locator('#code-panel').count()) {
      await page.locator('#code-tab-helpers').click({ timeout: 1000 });
      await expect(page.locator('#code-tab-helpers')).toHaveAttribute('aria-selected', 'true', { timeout: 1000 });
    }

    // Within 3 s: the runaway is reported and frames arrive again.
    const back = await page.evaluate(
      (start) =>
        new Promise<{ event: any; backAt: number }>((resolve, reject) => {
          const w = window as any;
          const done = setTimeout(
            () => reject(new Error(`no frames within 5 s; events: ${JSON.stringify(w.__events)}`)),
            5000,
          );
          const poll = () => {
            const event = w.__events.find((e: any) => e.type === 'runaway');
            if (!event) return void setTimeout(poll, 20);
            const frames = w.easel.stats().presentedFrames;
            const wait = () => {
              if (w.easel.stats().presentedFrames > frames) {
                clearTimeout(done);
                resolve({ event, backAt: performance.now() - start });
              } else requestAnimationFrame(wait);
            };
            wait();
          };
          poll();
        }),
      t0,
    );
    expect(back.event).toMatchObject({ type: 'runaway', stage: 'raster' });
    expect(back.event.ms).toBeGreaterThanOrEqual(2000);
    console.log(
      `${server}: runaway reported after ${back.event.ms} ms of the stage; frames back ${Math.round(back.backAt)} ms after the hang began`,
    );
    expect(back.backAt).toBeLessThan(3000);
    // The restarted thread shows the same scene, with the shading picked during the hang.
    expect(await covered(page)).toBeGreaterThan(0.02 * 400 * 300);
    const state = await page.evaluate(() => ({
      active: window.easel.student.active(),
      code: window.easel.student.getCode('raster'),
      width: window.easel.stats().path,
    }));
    expect(state.active).toEqual([]);
    expect(state.code).toBe(source);
    // Flat shading, picked during the hang, made it to the new thread: no vertex normals.
    await expect.poll(() => page.evaluate(() => window.easel.stats().streams)).not.toContain('normal');
    const frame = await page.evaluate(async () => {
      const { width, height } = await window.easel.pixels();
      return { width, height };
    });
    expect(frame).toEqual({ width: 400, height: 300 });

    // After a reload nothing student runs, and the page renders.
    await page.reload();
    await page.waitForFunction(() => (window as any).easel?.ready !== undefined);
    await page.evaluate(() => window.easel.ready);
    await framesArrive(page);
    expect(await page.evaluate(() => window.easel.student.active())).toEqual([]);
    await page.waitForTimeout(500);
    expect(await page.evaluate(() => window.easel.student.active())).toEqual([]);
    if (await page.locator('#code-panel').count()) {
      // With the code panel mounted, the code is still in the editor.
      expect(await page.evaluate(() => window.easel.student.getCode('raster'))).toBe(source);
    }
  });
}
