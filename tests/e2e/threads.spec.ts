// The raster stage on several threads, end to end in Chromium: where the page is
// cross-origin isolated it draws on every core (at most 8) in bands of rows, each
// frame the same to the bit as on one thread, in every shading mode, debug view and
// raster variant; set({ threads }) and the settings panel pin the count, and set()
// refuses one the page cannot have, saying why; the frame bar says how many drew.
// Without isolation there is one. The panel's switch picks the depth form too.
import type { Page } from '@playwright/test';
import { expect, openEasel, test } from './fixtures';

type Frame = { rgba: number[]; threads: number };

/** The picture drawn with these options, as numbers, and the threads that drew it. */
async function drawn(page: Page, options: Record<string, unknown>): Promise<Frame> {
  return page.evaluate(async (o) => {
    const easel = window.easel;
    easel.set(o);
    await easel.frame();
    const { rgba } = await easel.pixels();
    return {
      rgba: Array.from(new Uint32Array(rgba.buffer, rgba.byteOffset, rgba.length / 4)),
      threads: easel.stats().threads,
    };
  }, options);
}

/** How many pixels of two pictures differ, and the first of them. */
function differing(a: number[], b: number[]): { count: number; first: number } {
  let count = 0;
  let first = -1;
  for (let i = 0; i < a.length; i++) {
    if (a[i] === b[i]) continue;
    if (count++ === 0) first = i;
  }
  return { count, first };
}

const LOOKS = [
  { shading: 'flat', raster: 'halfspace', debug: 'none' },
  { shading: 'gouraud', raster: 'halfspace', debug: 'none' },
  { shading: 'phong', raster: 'halfspace', debug: 'none' },
  { shading: 'textured', raster: 'halfspace', debug: 'none' },
  { shading: 'bump', raster: 'halfspace', debug: 'none' },
  { shading: 'gouraud', raster: 'dda', debug: 'none' },
  { shading: 'phong', raster: 'dda', debug: 'none' },
  { shading: 'gouraud', raster: 'halfspace', debug: 'overdraw' },
  { shading: 'gouraud', raster: 'halfspace', debug: 'depth' },
  { shading: 'gouraud', raster: 'dda', debug: 'triangles' },
] as const;

test.describe('threads, on the cross-origin isolated page', () => {
  test.beforeEach(async ({ page }) => openEasel(page));

  test('every mode on several threads draws the one-thread picture to the bit', async ({ page, pageErrors }) => {
    const most = await page.evaluate(() => window.easel.availableThreads());
    const cores = await page.evaluate(() => navigator.hardwareConcurrency);
    expect(most).toBe(Math.min(cores, 8));
    test.skip(most < 2, 'this machine has one core: there is no second thread to draw on');
    for (const model of ['spot', 'bunny']) {
      await page.evaluate((m) => window.easel.load(m), model);
      // An odd height, so that the bands are not all the same number of rows.
      const size = { width: 401, height: 301 };
      for (const look of LOOKS) {
        const one = await drawn(page, { ...size, ...look, threads: 1 });
        const many = await drawn(page, { ...size, ...look, threads: most });
        const what = `${model} ${look.shading} ${look.raster} debug=${look.debug}`;
        expect(one.threads, what).toBe(1);
        expect(many.threads, what).toBe(most);
        const d = differing(one.rgba, many.rgba);
        expect(d, `${what}: the first differing pixel is (${d.first % 401}, ${Math.floor(d.first / 401)})`).toEqual({
          count: 0,
          first: -1,
        });
      }
    }
    expect(pageErrors).toEqual([]);
  });

  test('draws on every core unless pinned, and the frame bar says how many', async ({ page }) => {
    const most = await page.evaluate(() => window.easel.availableThreads());
    test.skip(most < 2, 'this machine has one core');
    await page.evaluate(() => window.easel.frame());
    expect(await page.evaluate(() => window.easel.stats().threads)).toBe(most);
    await expect(page.locator('#frame-bar')).toContainText(`${most} threads`);
    await drawn(page, { threads: 1 });
    await expect(page.locator('#frame-bar')).not.toContainText('threads');
  });

  test('a count the page cannot have is refused, saying why, and the picture goes on', async ({ page }) => {
    const most = await page.evaluate(() => window.easel.availableThreads());
    const refusal = (threads: unknown) =>
      page.evaluate((t) => {
        try {
          window.easel.set({ threads: t as number });
          return null;
        } catch (error) {
          return (error as Error).message;
        }
      }, threads);
    expect(await refusal(most + 1)).toBe(
      `set: threads: ${most + 1} is more than ${most} (the page can draw on ${most})`,
    );
    expect(await refusal(0)).toBe('set: threads: 0 is not a whole number from 1');
    expect(await refusal(1.5)).toBe('set: threads: 1.5 is not a whole number from 1');
    expect(await refusal('2')).toBe("set: threads: '2' is not a whole number from 1");
    const after = await drawn(page, {});
    expect(after.threads).toBe(most);
  });
});

test('the settings panel picks the threads and the depth form, and shows what set() picked', async ({ page }) => {
  await openEasel(page);
  const most = await page.evaluate(() => window.easel.availableThreads());
  test.skip(most < 2, 'this machine has one core');
  const depthForm = () =>
    page.evaluate(async () => {
      const easel = window.easel;
      await easel.load('sphere');
      await easel.frame();
      const { width, height } = await easel.pixels();
      return (await easel.inspect(Math.floor(width / 2), Math.floor(height / 2))).depthForm;
    });
  const threads = () => page.evaluate(() => window.easel.frame().then(() => window.easel.stats().threads));
  await expect(page.locator('#threads')).toHaveValue(String(most));
  await expect(page.locator('#reversed')).toBeChecked();
  expect(await depthForm()).toBe('reversed');

  await page.locator('#threads').selectOption('1');
  expect(await threads()).toBe(1);
  await page.locator('label[for="reversed"]').click();
  await expect(page.locator('#reversed')).not.toBeChecked();
  expect(await depthForm()).toBe('standard');

  // set() moves the panel's controls with it; without a z-buffer the depth form is moot.
  await page.evaluate((n) => window.easel.set({ threads: n, depth: 'reversed' }), most);
  await expect(page.locator('#threads')).toHaveValue(String(most));
  await expect(page.locator('#reversed')).toBeChecked();
  expect(await threads()).toBe(most);
  await page.evaluate(() => window.easel.set({ zbuffer: false }));
  await expect(page.locator('#reversed')).toBeDisabled();
});

test('without cross-origin isolation the page draws on one thread and says so when asked for more', async ({
  page,
  staticURL,
  pageErrors,
}) => {
  await openEasel(page, `${staticURL}/`);
  expect(await page.evaluate(() => crossOriginIsolated)).toBe(false);
  expect(await page.evaluate(() => window.easel.availableThreads())).toBe(1);
  const message = await page.evaluate(() => {
    try {
      window.easel.set({ threads: 2 });
      return null;
    } catch (error) {
      return (error as Error).message;
    }
  });
  expect(message).toBe('set: threads: 2 is more than 1 (the page is not cross-origin isolated, so it draws on one)');
  const frame = await drawn(page, { shading: 'phong' });
  expect(frame.threads).toBe(1);
  await expect(page.locator('#threads')).toBeDisabled();
  await expect(page.getByText('One thread: the page is not cross-origin isolated')).toBeVisible();
  expect(pageErrors).toEqual([]);
});
