// The pages at a laptop's sizes (1280x720, 1366x768): the picture takes the room it
// can, the frame-rate bar is beside it and never over it, no panel overlaps
// another, every stage tab shows whole, and the status line is not cut off. Folded
// side panels stay folded across a reload. Screenshots go to test-results/layout/.
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Locator, Page } from '@playwright/test';
import { expect, openEasel, openLabs, test } from './fixtures';

const shots = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../test-results/layout');

type Box = { x: number; y: number; width: number; height: number };

async function box(locator: Locator): Promise<Box> {
  const b = await locator.boundingBox();
  expect(b, 'the element is laid out').not.toBeNull();
  return b!;
}

/** The area two boxes share, in square pixels (a shared edge is none). */
function overlap(a: Box, b: Box): number {
  const w = Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x);
  const h = Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y);
  return Math.max(0, w) * Math.max(0, h);
}

const inside = (a: Box, b: Box) =>
  a.x >= b.x - 0.5 &&
  a.y >= b.y - 0.5 &&
  a.x + a.width <= b.x + b.width + 0.5 &&
  a.y + a.height <= b.y + b.height + 0.5;

/** No two of the boxes overlap. */
async function apart(named: Record<string, Locator>): Promise<void> {
  const boxes = await Promise.all(Object.entries(named).map(async ([name, l]) => [name, await box(l)] as const));
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length; j++)
      expect(overlap(boxes[i][1], boxes[j][1]), `${boxes[i][0]} and ${boxes[j][0]} overlap`).toBe(0);
  }
}

/** Every stage tab inside the tab list, its label not cut; the status line whole and above the editor. */
async function codePanelWhole(page: Page): Promise<void> {
  const list = await box(page.locator('.code-tabs'));
  const tabs = page.getByRole('tab');
  expect(await tabs.count()).toBe(6);
  for (const tab of await tabs.all()) {
    expect(inside(await box(tab), list), `tab ${await tab.textContent()} is inside the tab list`).toBe(true);
    expect(await tab.evaluate((e) => e.scrollWidth <= e.clientWidth), `tab ${await tab.textContent()} is not cut`).toBe(
      true,
    );
  }
  const status = page.locator('#code-status');
  await expect(status).not.toBeEmpty();
  expect(await status.evaluate((e) => e.scrollHeight <= e.clientHeight + 1), 'the status line is not cut').toBe(true);
  await apart({ 'status line': status, editor: page.locator('#code-editor'), tabs: page.locator('.code-tabs') });
}

for (const viewport of [
  { width: 1280, height: 720 },
  { width: 1366, height: 768 },
]) {
  test.describe(`at ${viewport.width}x${viewport.height}`, () => {
    test.use({ viewport });

    test('the demo: the picture fills its column, the bar is above it, the panels fold and stay folded', async ({
      page,
    }) => {
      await openEasel(page);
      const canvas = page.locator('#view'),
        bar = page.locator('#frame-bar');
      await expect(bar).toContainText('fps');
      await expect(page.locator('.app')).toHaveClass(/folded-settings/); // a laptop's window: the settings start folded
      await apart({
        code: page.locator('.code-panel'),
        picture: page.locator('.viewport'),
        settings: page.locator('.settings-panel'),
      });
      await apart({ 'frame-rate bar': bar, picture: canvas, 'camera keys': page.locator('.camera-keys') });
      // The picture reaches its column's width or its height, less the padding, the bar and the keys.
      const view = await box(page.locator('.viewport')),
        shown = await box(canvas);
      const room = {
        width: view.width - 48,
        height: view.height - 48 - (await box(bar)).height - (await box(page.locator('.camera-keys'))).height - 24,
      };
      expect(Math.max(shown.width / room.width, shown.height / room.height)).toBeGreaterThan(0.97);
      expect(shown.width).toBeGreaterThan(0.5 * viewport.width);
      await codePanelWhole(page);
      await page.screenshot({ path: path.join(shots, `demo-${viewport.width}.png`) });

      // Open the settings, fold the code: remembered across a reload.
      await page.locator('.fold-settings').click();
      await page.locator('.fold-code').click();
      await expect(page.getByRole('heading', { name: 'Easel' })).toBeVisible();
      await page.reload();
      await openEasel(page);
      await expect(page.locator('.app')).toHaveClass(/folded-code/);
      await expect(page.locator('.app')).not.toHaveClass(/folded-settings/);
      await expect(page.locator('.fold-code')).toHaveAttribute('aria-expanded', 'false');
      await apart({
        code: page.locator('.code-panel'),
        picture: page.locator('.viewport'),
        settings: page.locator('.settings-panel'),
      });
      await page.screenshot({ path: path.join(shots, `demo-${viewport.width}-code-folded.png`) });
    });

    test('a lab: instructions, picture and checks, and code side by side, nothing over anything', async ({ page }) => {
      await openLabs(page, '/labs.html#/09-clipping');
      await expect(page.locator('#frame-bar')).toContainText('fps');
      await apart({
        instructions: page.locator('.lab-text'),
        work: page.locator('.lab-work'),
        code: page.locator('.code-panel'),
      });
      await apart({ 'frame-rate bar': page.locator('#frame-bar'), picture: page.locator('#view') });
      await codePanelWhole(page);
      await page.screenshot({ path: path.join(shots, `lab-${viewport.width}.png`) });
    });
  });
}
