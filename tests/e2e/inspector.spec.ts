// The pixel inspector in the demo (docs/design.md, The pixel inspector): the I key
// freezes the frame, a click on the model opens the pixel's story beside the
// picture, window.easel.inspect() tells the same story of the same pixel, the arrow
// keys move to the next pixel, Esc leaves, and the frame shown never changes.
import type { Page } from '@playwright/test';
import { drawFloorBehindEye } from '../../scripts/floor-behind-eye.mjs';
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

  // The stream table: one corner's at a time, its columns the stages, none of them the student's.
  const table = page.locator('.inspector .stream-table:visible');
  await expect(table).toHaveCount(1);
  await expect(table.locator('thead th')).toContainText(['list', 'object', 'world', 'view', 'screen']);
  await expect(table.locator('th.student')).toHaveCount(0);
  await expect(table).toHaveAttribute('data-corner', '0');
  await page.locator('.inspector .corner-choice').nth(1).click();
  await expect(table).toHaveAttribute('data-corner', '1');
  expect(story.streamTable!.corners[1].rows.position[2]).toEqual(story.corners![1].world);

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
  // The stream table marks the world column as the student's, and nothing else.
  const marked = page.locator('.inspector .stream-table:visible thead th.student');
  await expect(marked).toHaveText(['world · yours']);

  const story = await page.evaluate(() => window.easel.inspect(0, 0).catch(() => null));
  expect(story?.reference).toBeTruthy();
  expect(pageErrors).toEqual([]);
});

test('a student view stage that leaves the normals unturned is named first, at a corner normal', async ({
  page,
  pageErrors,
}) => {
  await openEasel(page);
  await page.evaluate(() => window.easel.set({ shading: 'gouraud' }));
  const starter = await page.evaluate(() => window.easel.student.getCode('view'));
  const turn = '  turnAll(frame.normals, V);\n';
  expect(starter).toContain(turn);
  const unturned = starter.replace(turn, '');
  expect(await page.evaluate((s) => window.easel.student.setCode('view', s), unturned)).toEqual({ ok: true });
  await page.evaluate(() => window.easel.frame());

  const { width, height } = await page.evaluate(() => window.easel.pixels());
  const story = await page.evaluate(
    ([x, y]) => window.easel.inspect(x, y),
    [Math.floor(width / 2), Math.floor(height / 2)],
  );
  expect(story.firstDifference?.stage).toBe('view');
  expect(story.firstDifference?.path).toMatch(/normal/);
  expect(story.firstDifference?.yours).not.toEqual(story.firstDifference?.reference);

  await page.keyboard.press('i');
  const box = (await page.locator('#view').boundingBox())!;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await expect(page.locator('.inspector .beside-reference')).toContainText('made by the view stage');
  expect(pageErrors).toEqual([]);
});

test('a triangle cut by the near plane: the panel gives each vertex clipping made with its t', async ({
  page,
  pageErrors,
}) => {
  await openEasel(page);
  await drawFloorBehindEye(page);
  const story = await page.evaluate(() => window.easel.inspect(400, 480));
  expect(story.clipped).toBe(true);
  const made = story.clipVertices!;
  expect(made.length).toBeGreaterThan(0);
  for (const m of made) {
    expect(m.plane).toBe('near');
    expect(m.t).toBeGreaterThan(0);
    expect(m.t).toBeLessThan(1);
  }
  await page.keyboard.press('i');
  const box = (await page.locator('#view').boundingBox())!;
  await page.mouse.click(box.x + (400.5 / 800) * box.width, box.y + (480.5 / 600) * box.height);
  const rows = page.locator('.inspector .clip-vertices tbody tr');
  await expect(rows).toHaveCount(made.length);
  await expect(rows.first()).toContainText(made[0].t.toFixed(6));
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
  const inspector = page.locator('.inspector:not(.check-inspector)'); // the live picture's, not a check's
  await expect(inspector).toBeVisible();
  // The panel lies over the text's column, never over the picture.
  const panel = (await inspector.boundingBox())!;
  const box = (await page.locator('#view').boundingBox())!;
  expect(panel.x + panel.width).toBeLessThanOrEqual(box.x);
  expect(await inspector.evaluate((e) => e.scrollWidth <= e.clientWidth)).toBe(true);

  // The left torus, left of its hole.
  const at = { x: box.x + 0.16 * box.width, y: box.y + 0.5 * box.height };
  await page.mouse.click(at.x, at.y);
  const winner = inspector.locator('.winner');
  await expect(winner).toContainText('winner: draw');
  // The story, its stream table included, fits the column's width.
  await expect(inspector.locator('.stream-table:visible')).toHaveCount(1);
  expect(await inspector.evaluate((e) => e.scrollWidth <= e.clientWidth)).toBe(true);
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
