// The pixel inspector in the demo (docs/design.md, The pixel inspector): the I key
// freezes the frame, a click on the model opens the pixel's story beside the
// picture, window.easel.inspect() tells the same story of the same pixel, the arrow
// keys move to the next pixel, Esc leaves, and the frame shown never changes.
import type { Page } from '@playwright/test';
import { expect, openEasel, openLabs, test } from './fixtures';

test.use({ viewport: { width: 1280, height: 720 } });

/** A fingerprint of the canvas now. */
async function shownHash(page: Page): Promise<number> {
  return page.evaluate(async () => {
    const { rgba } = await window.easel.pixels();
    let hash = 0;
    for (let i = 0; i < rgba.length; i++) hash = (Math.imul(hash, 31) + rgba[i]) | 0;
    return hash;
  });
}

/** The picture's pixel under the page point `at`. */
function pixelUnder(page: Page, at: { x: number; y: number }): Promise<{ x: number; y: number }> {
  return page.evaluate(({ x, y }) => {
    const canvas = document.querySelector<HTMLCanvasElement>('#view')!;
    const r = canvas.getBoundingClientRect();
    return {
      x: Math.floor(((x - r.left) * canvas.width) / r.width),
      y: Math.floor(((y - r.top) * canvas.height) / r.height),
    };
  }, at);
}

test('inspect mode: a click on the bunny names the winner, as easel.inspect does', async ({ page, pageErrors }) => {
  await openEasel(page); // the bunny, in Gouraud shading
  await page.evaluate(() => window.easel.set({ shading: 'gouraud' }));
  await page.evaluate(() => window.easel.frame());

  await page.keyboard.press('i');
  await expect(page.locator('.inspector')).toBeVisible();
  await expect(page.locator('.inspect-button')).toHaveAttribute('aria-pressed', 'true');
  const before = await shownHash(page);

  const box = (await page.locator('#view').boundingBox())!;
  const at = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  await page.mouse.click(at.x, at.y);
  const winner = page.locator('.inspector .winner');
  await expect(winner).toContainText('winner: draw');
  const pixel = await pixelUnder(page, at);
  await expect(page.locator('.inspector .pixel-line')).toContainText(`pixel (${pixel.x}, ${pixel.y})`);
  const story = await page.evaluate(({ x, y }) => window.easel.inspect(x, y), pixel);
  const w = story.coverage.winner!;
  await expect(winner).toHaveText(`winner: draw ${w.draw} · triangle ${w.triangle} · object ${w.object}`);
  expect(story.shading!.mode).toBe('gouraud');
  expect(story.shading!.rgb).toEqual(story.pixel);
  for (const corner of story.corners!) {
    expect(corner.view).toHaveLength(3);
    if (!corner.madeByClipping) expect(corner.world).toHaveLength(3);
  }
  expect(story.interpolation!.zbuffer).toBe(story.interpolation!.depth);
  await expect(page.locator('.inspector')).toContainText('edges');

  // The arrow keys move to the next pixel; the frame shown is the same throughout.
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('.inspector .pixel-line')).toContainText(`pixel (${pixel.x + 1}, ${pixel.y})`);
  expect(await shownHash(page)).toBe(before);

  // Bad input, named.
  const refusal = await page.evaluate(() => window.easel.inspect(1.5, 2).catch((e: Error) => e.message));
  expect(refusal).toBe('inspect: x must be a whole number of pixels, not 1.5');
  const outside = await page.evaluate(() => window.easel.inspect(100000, 2).catch((e: Error) => e.message));
  expect(outside).toMatch(/^inspect: pixel \(100000, 2\) is outside the \d+x\d+ picture$/);

  await page.keyboard.press('Escape');
  await expect(page.locator('.inspector')).toBeHidden();
  await expect(page.locator('.inspect-button')).toHaveAttribute('aria-pressed', 'false');
  expect(pageErrors).toEqual([]);
});

test('a tap works as a click, and the button enters and leaves inspect mode', async ({ page, pageErrors }) => {
  await openEasel(page);
  await page.evaluate(() => window.easel.load('teapot'));
  await page.evaluate(() => window.easel.frame());
  await page.click('.inspect-button');
  await expect(page.locator('.inspector')).toBeVisible();
  const box = (await page.locator('#view').boundingBox())!;
  await page.locator('#view').dispatchEvent('pointerdown', {
    pointerId: 7,
    pointerType: 'touch',
    clientX: box.x + box.width / 2,
    clientY: box.y + box.height / 2,
  });
  await page.locator('#view').dispatchEvent('pointerup', {
    pointerId: 7,
    pointerType: 'touch',
    clientX: box.x + box.width / 2,
    clientY: box.y + box.height / 2,
  });
  await expect(page.locator('.inspector .winner')).toContainText('winner: draw');
  await page.click('.inspect-button');
  await expect(page.locator('.inspector')).toBeHidden();
  expect(pageErrors).toEqual([]);
});

test('yours beside the reference: a student world stage a little off is named as the first difference', async ({
  page,
  pageErrors,
}) => {
  await openEasel(page);
  await page.evaluate(() => window.easel.set({ shading: 'gouraud' }));
  // The starter world stage, each vertex moved 10^-6 along x (about a hundred float steps at the bunny's size).
  const starter = await page.evaluate(() => window.easel.student.getCode('world'));
  const exact = 'frame.setVertex(v, there[0], there[1], there[2]);';
  expect(starter).toContain(exact);
  const off = starter.replace(exact, 'frame.setVertex(v, there[0] + 1e-6, there[1], there[2]);');
  expect(await page.evaluate((s) => window.easel.student.setCode('world', s), off)).toEqual({ ok: true });
  await page.evaluate(() => window.easel.frame());

  await page.keyboard.press('i');
  const box = (await page.locator('#view').boundingBox())!;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  const banner = page.locator('.inspector .beside-reference');
  await expect(banner).toContainText('Yours beside the reference');
  await expect(banner).toContainText('made by the world stage');
  await expect(page.locator('.inspector .first-difference')).toHaveCount(1);
  await expect(page.locator('.inspector .reference-value').first()).toBeVisible();

  const story = await page.evaluate(() => window.easel.inspect(0, 0).catch(() => null));
  expect(story?.reference).toBeTruthy();
  expect(pageErrors).toEqual([]);
});

test("in a lab: the button freezes the lab's picture, a click on it names the winner, as easelLabs.page.inspect does", async ({
  page,
  staticURL,
  pageErrors,
}) => {
  await openLabs(page, `${staticURL}/labs.html#/10-phong-shading`);
  await page.waitForFunction(() => window.easelLabs.page !== null);
  await page.click('.inspect-button');
  const inspector = page.locator('.inspector');
  await expect(inspector).toBeVisible();
  // The panel lies over the text's column, never over the picture.
  const panel = (await inspector.boundingBox())!;
  const box = (await page.locator('#view').boundingBox())!;
  expect(panel.x + panel.width).toBeLessThanOrEqual(box.x);
  expect(await inspector.evaluate((e) => e.scrollWidth <= e.clientWidth)).toBe(true);

  // The left torus, left of its hole.
  const at = { x: box.x + 0.16 * box.width, y: box.y + 0.5 * box.height };
  await page.mouse.click(at.x, at.y);
  const winner = page.locator('.inspector .winner');
  await expect(winner).toContainText('winner: draw');
  const pixel = await pixelUnder(page, at);
  const story = await page.evaluate(({ x, y }) => window.easelLabs.page!.inspect(x, y), pixel);
  const w = story.coverage.winner!;
  await expect(winner).toHaveText(`winner: draw ${w.draw} · triangle ${w.triangle} · object ${w.object}`);
  expect(story.shading!.mode).toBe('phong');
  expect(story.shading!.rgb).toEqual(story.pixel);
  await page.keyboard.press('Escape');
  await expect(inspector).toBeHidden();
  expect(pageErrors).toEqual([]);
});
