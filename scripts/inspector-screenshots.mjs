#!/usr/bin/env node
// The pixel inspector's pictures in docs/: a Gouraud bunny pixel at 1280 x 720
// (inspector-bunny.png) and 1920 x 1080 (inspector-bunny-1080.png), a student's world
// stage beside the reference (inspector-reference.png) and its stream table with the
// student's column marked (inspector-streams.png), and a triangle cut by the near
// plane with the t of each vertex clipping made (inspector-clipped.png), from the
// built page on a static server, in Debian's Chromium; and the inspection's time on
// the bunny at 800 x 600.
//
//   flock /tmp/easel-make.lock npx vite build && node scripts/serve-static.mjs --dir dist --port 4199 &
//   node scripts/inspector-screenshots.mjs [--url http://127.0.0.1:4199/]
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { CHROMIUM } from './chromium.mjs';
import { drawFloorBehindEye } from './floor-behind-eye.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const urlIndex = process.argv.indexOf('--url');
const url = urlIndex > 0 ? process.argv[urlIndex + 1] : 'http://127.0.0.1:4199/';

/** The demo at `viewport`, the bunny loaded, in Gouraud shading. */
async function open(browser, viewport) {
  // Without the site's service worker, whose first visit reloads the page (isolation.ts).
  const context = await browser.newContext({ viewport, serviceWorkers: 'block' });
  const page = await context.newPage();
  await page.goto(url);
  await page.evaluate(() => window.easel.ready);
  await page.evaluate(() => window.easel.set({ shading: 'gouraud', width: 800, height: 600 }));
  await page.evaluate(() => window.easel.frame());
  return page;
}

/** Inspect mode, and a click at (fx, fy) of the picture's size. */
async function inspectAt(page, fx, fy) {
  await page.keyboard.press('i');
  const box = await page.locator('#view').boundingBox();
  await page.mouse.click(box.x + fx * box.width, box.y + fy * box.height);
  await page.locator('.inspector .winner').waitFor();
  await page.waitForTimeout(200);
}

/** The inspector's panel scrolled to its section whose heading starts `title`. */
async function scrollTo(page, title) {
  await page.evaluate((title) => {
    const panel = document.querySelector('.inspector');
    const heading = [...panel.querySelectorAll('h3')].find((e) => e.textContent.startsWith(title));
    panel.scrollTop = heading.offsetTop - 12;
  }, title);
}

const browser = await chromium.launch(CHROMIUM);
try {
  for (const [viewport, file] of [
    [{ width: 1280, height: 720 }, 'inspector-bunny.png'],
    [{ width: 1920, height: 1080 }, 'inspector-bunny-1080.png'],
  ]) {
    const page = await open(browser, viewport);
    await inspectAt(page, 0.5, 0.45);
    await page.screenshot({ path: path.join(root, 'docs', file) });
    await page.close();
  }

  // Yours beside the reference: the starter world stage, each vertex moved 10^-6 along x.
  {
    const page = await open(browser, { width: 1280, height: 720 });
    await page.evaluate(async () => {
      const starter = window.easel.student.getCode('world');
      const off = starter.replace('there[0], there[1]', 'there[0] + 1e-6, there[1]');
      await window.easel.student.setCode('world', off);
      await window.easel.frame();
    });
    await inspectAt(page, 0.5, 0.45);
    await page.screenshot({ path: path.join(root, 'docs/inspector-reference.png') });
    await scrollTo(page, 'stream table');
    await page.screenshot({ path: path.join(root, 'docs/inspector-streams.png') });
    await page.close();
  }

  // The time of one inspection on the bunny at 800 x 600: the render thread's, and the page's round trip.
  const page = await open(browser, { width: 1280, height: 720 });
  const times = await page.evaluate(async () => {
    const out = [];
    for (let i = 0; i < 8; i++) {
      const start = performance.now();
      const story = await window.easel.inspect(400, 280 + i);
      out.push({ thread: story.ms, page: performance.now() - start, frame: window.easel.stats().trianglesIn });
    }
    return out;
  });
  console.log(JSON.stringify(times));

  // Triangles cut by the near plane.
  await drawFloorBehindEye(page);
  // Both triangles of the floor reach behind the eye: a pixel near the bottom is on a cut one.
  const story = await page.evaluate(() => window.easel.inspect(400, 480));
  console.log(
    'clipped:',
    story.clipped,
    story.corners.map((c) => c.vertex),
  );
  await inspectAt(page, 400.5 / 800, 480.5 / 600);
  // The corners in view: the vertices clipping made, with their t, and the corners among them.
  await scrollTo(page, 'corners');
  await page.screenshot({ path: path.join(root, 'docs/inspector-clipped.png') });
} finally {
  await browser.close();
}
