// The Benchmarks view: opened from the side panel, it shows the latest results of
// `npm run bench` (table and plots), says how to make them when there are none, and
// runs a plan live in this browser, rows appearing as they are measured.
import type { Page } from '@playwright/test';
import { expect, openEasel, test } from './fixtures';

const row = (model: string, renderer: string, fps: number, meanDiff: number) => ({
  model,
  triangles: model === 'teapot' ? 2256 : 69451,
  mode: 'gouraud',
  renderer,
  medianMs: 1000 / fps,
  p95Ms: 1200 / fps,
  fps,
  stages: { raster: 500 / fps },
  error: { coverage: meanDiff / 100, maxDiff: 10, meanDiff, psnr: 50 },
  heapBytes: 64 * 2 ** 20,
  depthOrder: 0,
  versusWebgl2: null,
  streams: ['position', 'normal', 'color', 'depth'],
});

const LATEST = {
  browser: 'HeadlessChrome/156.0.0.0',
  browserVersion: '156.0.8078.73',
  cores: 2,
  commit: 'c0ffee0123456789c0ffee0123456789c0ffee01',
  width: 800,
  height: 600,
  plan: 'quick',
  date: '2026-12-12T09:00:00.000Z',
  rows: [
    row('teapot', 'easel:halfspace', 400, 1e-4),
    row('teapot', 'webgl2', 110, 0.01),
    row('bunny', 'easel:halfspace', 90, 1e-4),
  ],
  hardCases: [{ case: 'fan', raster: 'halfspace', invariant: 'each pixel once', holds: true }],
};

async function openView(page: Page, url = '/'): Promise<void> {
  await openEasel(page, url);
  await page.getByRole('button', { name: 'Speed and error…' }).click();
  await expect(page.locator('dialog#benchmarks')).toBeVisible();
}

const points = (page: Page) => page.locator('dialog#benchmarks .plot svg .bp-point');

test('shows the latest results: a line per row, and the plots', async ({ page, pageErrors }) => {
  await page.route('**/bench/latest.json', (route) => route.fulfill({ json: LATEST }));
  await openView(page);
  const lines = page.locator('dialog#benchmarks tbody tr');
  await expect(lines).toHaveCount(3);
  await expect(lines.first()).toContainText('easel:halfspace');
  await expect(lines.first()).toContainText('400');
  await expect(page.locator('dialog#benchmarks .plot svg')).toHaveCount(2);
  // Speed against error: one point per renderer and model; time against triangles:
  // the two teapot rows on its ladder.
  await expect(points(page)).toHaveCount(3 + 2);
  await expect(page.locator('dialog#benchmarks .caption')).toHaveText(
    'measured on Chromium 156.0.8078.73 (headless), 2 cores, 12 Dec 2026, commit c0ffee0, not in this browser · the quick set, 3 rows',
  );
  await expect(page.locator('dialog#benchmarks .chip')).toHaveText('halfspace 1/1');
  await page.keyboard.press('Escape');
  await expect(page.locator('dialog#benchmarks')).toBeHidden();
  expect(pageErrors).toEqual([]);
});

test('says how to make results when there are none', async ({ page }) => {
  await page.route('**/bench/latest.json', (route) => route.fulfill({ status: 404, body: 'not found' }));
  await openView(page);
  await expect(page.locator('dialog#benchmarks .empty')).toContainText('npm run bench');
  await expect(page.locator('dialog#benchmarks tbody tr')).toHaveCount(0);
});

test('runs a plan live in this browser, and gives the scene back after', async ({ page, pageErrors }) => {
  await page.route('**/bench/latest.json', (route) => route.fulfill({ json: LATEST }));
  await openView(page, '/?bench-plan=tiny');
  await page.evaluate(() => window.easel.load('cube'));
  await page.getByRole('button', { name: 'Run the tiny set here' }).click();
  await expect(page.locator('#bench-tab-live')).toHaveAttribute('aria-selected', 'true');
  const lines = page.locator('dialog#benchmarks tbody tr');
  await expect(lines).toHaveCount(2, { timeout: 60_000 });
  await expect(page.locator('#bench-run')).toBeEnabled({ timeout: 30_000 });
  await expect(lines.nth(0)).toContainText('easel:halfspace');
  await expect(lines.nth(1)).toContainText('canvas2d');
  for (const line of await lines.all()) await expect(line).toContainText('teapot');
  await expect(page.locator('dialog#benchmarks .status')).toHaveText('2 rows measured');
  // The teapot in Gouraud, twice: a point each in both plots.
  await expect(points(page)).toHaveCount(4);
  await expect.poll(() => page.evaluate(() => window.easel.stats().trianglesIn)).toBe(12); // the cube again
  expect(pageErrors).toEqual([]);
});
