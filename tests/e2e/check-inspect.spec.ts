// The pixel inspector on a check's pictures (docs/design.md, The pixel inspector):
// in a lab, a click on a pixel of a failing check's difference picture opens the
// inspector on that pixel of the frame the check drew, with the check's scene and
// size and the student's stage as the check ran it, yours beside the reference's;
// easelLabs.page.inspectCheck() tells the same story. The lab's live picture goes
// on as before. A picture that is not a frame of the pipeline offers no click.
import fs from 'node:fs';
import path from 'node:path';
import type { Page } from '@playwright/test';
import { seededBugs, labsDir } from '../labs/submissions';
import { expect, openLabs, test } from './fixtures';

const shots = path.join(labsDir, '../../test-results/check-inspect');

async function openLab(page: Page, key: string): Promise<void> {
  await openLabs(page, `/labs.html#/${key}`);
  await page.waitForFunction(() => window.easelLabs.page !== null);
}

/** Runs a seeded bug of the lab in its panel; the checks follow the Run. */
async function runBug(page: Page, lab: number, stage: string, bug: string): Promise<void> {
  const source = (await seededBugs(lab)).find((b) => b.name === bug)!.source;
  const result = await page.evaluate(({ stage, source }) => window.easelLabs.page!.setCode(stage, source), {
    stage,
    source,
  });
  expect(result).toEqual({ ok: true });
  await expect(page.locator('#lab-checks-summary')).toHaveText(/checks pass/, { timeout: 60_000 });
}

/** The pixel where a check's two pictures differ most, as the page shows them. */
function mostDiffering(page: Page, check: string) {
  return page.evaluate((id) => {
    const canvases = [...document.querySelectorAll<HTMLCanvasElement>(`li[data-check="${id}"] canvas`)];
    const [yours, reference] = canvases.map((c) => c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data);
    const { width, height } = canvases[0];
    let best = -1,
      at = 0;
    for (let i = 0; i < yours.length; i += 4) {
      let d = 0;
      for (let k = 0; k < 3; k++) d += Math.abs(yours[i + k] - reference[i + k]);
      if (d > best) [best, at] = [d, i / 4];
    }
    return { x: at % width, y: Math.floor(at / width), width, height };
  }, check);
}

/** Pixel (x, y) of a check's picture and of its reference, r g b, as the page shows them. */
function shownPixels(page: Page, check: string, x: number, y: number) {
  return page.evaluate(
    ({ id, x, y }) =>
      [...document.querySelectorAll<HTMLCanvasElement>(`li[data-check="${id}"] canvas`)]
        .slice(0, 2)
        .map((c) => [...c.getContext('2d')!.getImageData(x, y, 1, 1).data.slice(0, 3)]),
    { id: check, x, y },
  );
}

/** The pixel the inspector's panel tells. */
async function toldPixel(page: Page): Promise<{ x: number; y: number }> {
  const line = page.locator('.check-inspector .pixel-line').first();
  await expect(line).toContainText('pixel (', { timeout: 60_000 });
  const [, x, y] = /pixel \((\d+), (\d+)\)/.exec((await line.textContent()) ?? '')!;
  return { x: Number(x), y: Number(y) };
}

/** Clicks pixel (x, y) of the picture `which` (0 yours, 1 the reference's, 2 the differences) of a check. */
async function clickPixel(
  page: Page,
  check: string,
  which: number,
  x: number,
  y: number,
  size: { width: number; height: number },
) {
  const canvas = page.locator(`li[data-check="${check}"] canvas`).nth(which);
  await canvas.scrollIntoViewIfNeeded();
  const box = (await canvas.boundingBox())!;
  await page.mouse.click(box.x + ((x + 0.5) * box.width) / size.width, box.y + ((y + 0.5) * box.height) / size.height);
}

/** What the live picture is: its size, camera and the scene its pixels come from. */
async function live(page: Page) {
  return page.evaluate(async () => {
    const canvas = document.querySelector<HTMLCanvasElement>('#view')!;
    const story = await window.easelLabs.page!.inspect(canvas.width >> 1, canvas.height >> 1);
    return {
      width: canvas.width,
      height: canvas.height,
      camera: window.easelLabs.page!.camera(),
      listVertices: story.listVertices,
    };
  });
}

/** The live picture moves: two looks at its canvas a moment apart differ. */
async function moving(page: Page): Promise<boolean> {
  const look = () => page.locator('#view').evaluate((c: HTMLCanvasElement) => c.toDataURL());
  const first = await look();
  await page.waitForTimeout(400);
  return (await look()) !== first;
}

for (const viewport of [
  { width: 1280, height: 720 },
  { width: 1920, height: 1080 },
]) {
  test(`lab 10 at ${viewport.width}x${viewport.height}: a click on a failing check's differences opens the inspector on that pixel of the check's frame`, async ({
    page,
    pageErrors,
  }) => {
    test.setTimeout(180_000);
    await page.setViewportSize(viewport);
    await openLab(page, '10-phong-shading');
    const before = await live(page);
    await runBug(page, 10, 'raster', 'wrong-not-renormalised');
    const diffuse = page.locator('li[data-check="diffuse"]');
    await expect(diffuse).toHaveClass(/fail/);
    await expect(diffuse.locator('.lab-check-hint')).toContainText('Click a pixel');
    await expect(diffuse.locator('canvas.inspectable')).toHaveCount(3);

    // The live inspector is open when the check's picture is clicked: it is left for the check's.
    await page.click('.inspect-button');
    await expect(page.locator('.inspect-button')).toHaveAttribute('aria-pressed', 'true');

    const pixel = await mostDiffering(page, 'diffuse');
    expect(pixel).toMatchObject({ width: 240, height: 150 });
    await clickPixel(page, 'diffuse', 2, pixel.x, pixel.y, pixel);
    const panel = page.locator('.check-inspector');
    await expect(panel).toBeVisible();
    await expect(page.locator('.inspect-button')).toHaveAttribute('aria-pressed', 'false');
    // The pictures are drawn at about half their size, and a click lands on a whole page pixel: two of theirs.
    const told = await toldPixel(page);
    expect(Math.abs(told.x - pixel.x)).toBeLessThanOrEqual(2);
    expect(Math.abs(told.y - pixel.y)).toBeLessThanOrEqual(2);
    await expect(panel.locator('.check-inspector-scene')).toContainText(
      `pixel (${told.x}, ${told.y}) of the 240 × 150 frame`,
    );
    await expect(panel.locator('.beside-reference')).toContainText('made by the raster stage');
    await expect(diffuse.locator('.check-pixel:not([hidden])')).toHaveCount(3);

    // The same story from the automation: the check's frame, its pixels, its scene.
    const story = await page.evaluate(({ x, y }) => window.easelLabs.page!.inspectCheck('diffuse', x, y), told);
    expect([story.x, story.y]).toEqual([told.x, told.y]);
    const [mine, theirs] = await shownPixels(page, 'diffuse', told.x, told.y);
    expect(story.pixel).toEqual(mine);
    expect(story.reference!.pixel).toEqual(theirs);
    expect(mine).not.toEqual(theirs);
    expect(story.firstDifference!.stage).toBe('raster');
    expect(story.listVertices).not.toBe(before.listVertices); // three coarse spheres, not the lab's two tori
    const w = story.coverage.winner!;
    await expect(panel.locator('.winner').first()).toContainText(
      `winner: draw ${w.draw} · triangle ${w.triangle} · object ${w.object}`,
    );

    // The keyboard: the picture has the focus; the arrows move to the next pixel.
    const yours = diffuse.locator('canvas').first();
    await yours.focus();
    await page.keyboard.press('ArrowRight');
    await expect(panel.locator('.pixel-line').first()).toContainText(`pixel (${told.x + 1}, ${told.y})`, {
      timeout: 60_000,
    });
    fs.mkdirSync(shots, { recursive: true });
    await page.screenshot({ path: path.join(shots, `lab-10-${viewport.width}x${viewport.height}.png`) });

    // Esc closes it; the live picture is as it was: its size, camera and scene, moving.
    await page.keyboard.press('Escape');
    await expect(panel).toBeHidden();
    await expect(diffuse.locator('.check-pixel:not([hidden])')).toHaveCount(0);
    expect(await live(page)).toEqual(before);
    expect(await moving(page)).toBe(true);
    expect(pageErrors).toEqual([]);
  });
}

test('Enter on a focused picture opens its first differing pixel; bad input is named', async ({ page, pageErrors }) => {
  test.setTimeout(180_000);
  await page.setViewportSize({ width: 1280, height: 720 });
  await openLab(page, '10-phong-shading');
  const early = await page.evaluate(() =>
    window.easelLabs.page!.inspectCheck('diffuse', 0, 0).catch((e: Error) => e.message),
  );
  expect(early).toBe('inspectCheck: the checks have not run yet: press Check, or Run your code');
  await runBug(page, 10, 'raster', 'wrong-light-reversed');
  await page.locator('li[data-check="picture"] canvas').first().focus();
  await page.keyboard.press('Enter');
  const panel = page.locator('.check-inspector');
  const told = await toldPixel(page);
  const [mine, theirs] = await shownPixels(page, 'picture', told.x, told.y);
  expect(mine).not.toEqual(theirs);
  await expect(page.locator('li[data-check="picture"] .check-pixel:not([hidden])')).toHaveCount(3);
  await expect(panel.locator('.beside-reference')).toContainText('First difference');

  const refusals = await page.evaluate(async () => {
    const p = window.easelLabs.page!;
    const why = (f: () => Promise<unknown>) =>
      f().then(
        () => 'no error',
        (e: Error) => e.message,
      );
    return [
      await why(() => p.inspectCheck('nothing', 0, 0)),
      await why(() => p.inspectCheck('diffuse', 1.5, 0)),
      await why(() => p.inspectCheck('diffuse', 240, 0)),
    ];
  });
  expect(refusals).toEqual([
    'inspectCheck: there is no check "nothing"; the checks are diffuse, highlights, perspective, picture',
    'inspect: x must be a whole number of pixels, not 1.5',
    'inspect: pixel (240, 0) is outside the 240x150 picture',
  ]);
  expect(pageErrors).toEqual([]);
});

test('a picture that is not a frame of the pipeline offers no click, and says why it cannot be inspected', async ({
  page,
  pageErrors,
}) => {
  test.setTimeout(180_000);
  await openLab(page, '06-triangle-rasterization');
  await runBug(page, 6, 'raster', 'wrong-pixel-corners');
  const counted = page
    .locator('li.fail')
    .filter({ has: page.locator('canvas') })
    .first();
  await expect(counted).toBeVisible();
  const id = (await counted.getAttribute('data-check'))!;
  await expect(counted.locator('canvas.inspectable')).toHaveCount(0);
  await counted.locator('canvas').first().click();
  await expect(page.locator('.check-inspector')).toBeHidden();
  const why = await page.evaluate(
    (id) => window.easelLabs.page!.inspectCheck(id, 0, 0).catch((e: Error) => e.message),
    id,
  );
  expect(why).toMatch(
    /^inspectCheck: (the pictures of the check '.*' are not frames of the pipeline|the picture is drawn by the 'dda' raster)/,
  );
  expect(pageErrors).toEqual([]);
});
