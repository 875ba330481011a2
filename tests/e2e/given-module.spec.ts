// A lab's given module in the page (web/src/labs/given.ts): lab 10 shows
// coverage.js in a read-only tab beside the student's own, its starter imports it
// and runs in the render thread, and the solution run through the panel passes
// every check; the module is never edited, saved or exported as the student's.
// The demo and a lab that gives no module refuse a stage that imports it, saying
// what a stage may import. The pages are the built site (dist/ on the static
// server), as a course serves them.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from '@playwright/test';
import { solution } from '../labs/submissions';
import { expect, openEasel, openLabs, test } from './fixtures';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const starter = fs.readFileSync(path.join(root, 'web/src/labs/10-phong-shading/starter.js'), 'utf8');
const given = fs.readFileSync(path.join(root, 'web/src/labs/given/coverage.js'), 'utf8');
const importsCoverage = "import { drawTriangles } from './coverage.js';\nexport default (f) => drawTriangles(f);\n";
const onlyHelpers =
  "importing './coverage.js' is blocked by the site's policy: a stage may import only from './helpers.js' (the helpers tab), with an import declaration";

const givenTab = (page: Page) => page.locator('#code-given-tab-coverage');
const givenText = (page: Page) => page.locator('#code-given .cm-content');

async function openLab(page: Page, site: string, key: string): Promise<void> {
  await openLabs(page, `${site}/labs.html#/${key}`);
  await page.waitForFunction(() => window.easelLabs.page !== null, undefined, { timeout: 60_000 });
}

test('lab 10 shows coverage.js read only, and its starter and solution import it through the panel', async ({
  page,
  pageErrors,
  staticURL,
}) => {
  await openLab(page, staticURL, '10-phong-shading');
  await expect(page.locator('#code-editor .cm-content')).toContainText(
    "import { drawTriangles } from './coverage.js';",
  );

  // The given tab: the module's text, read only, with nothing to run.
  await givenTab(page).click();
  await expect(givenTab(page)).toHaveAttribute('aria-selected', 'true');
  await expect(page.locator('#code-tab-raster')).toHaveAttribute('aria-selected', 'false');
  await expect(givenText(page)).toBeVisible();
  await expect(givenText(page)).toHaveAttribute('aria-readonly', 'true');
  await expect(givenText(page)).toContainText(given.split('\n')[0]);
  await expect(givenText(page)).toContainText('export function drawTriangles(frame, setUp, shadePixel)');
  await expect(page.locator('#code-editor')).toBeHidden();
  await expect(page.locator('#code-run')).toBeHidden();
  await expect(page.locator('#code-status')).toHaveText(
    "coverage.js · read only, given by the lab: your stage imports it from './coverage.js'",
  );
  const shown = await givenText(page).innerText();
  await givenText(page).click();
  await page.keyboard.press('Control+Home');
  await page.keyboard.type('// mine now');
  await page.keyboard.press('Enter');
  expect(await givenText(page).innerText()).toBe(shown);

  // Back to the stage: its starter imports the module and runs in the render thread.
  await page.locator('#code-tab-raster').click();
  await expect(page.locator('#code-editor')).toBeVisible();
  await expect(page.locator('#code-given')).toBeHidden();
  expect(await page.evaluate((s) => window.easelLabs.page!.setCode('raster', s), starter)).toEqual({ ok: true });
  await expect(page.locator('#code-status')).toContainText('running mine');

  // The solution, run through the panel as Run does: every check passes.
  expect(await page.evaluate((s) => window.easelLabs.page!.setCode('raster', s), solution(10))).toEqual({ ok: true });
  await expect(page.locator('#lab-checks-summary')).toHaveText(/^All \d+ checks pass: this lab is done\.$/, {
    timeout: 60_000,
  });

  // Nothing of the given module is the student's: not saved, not exported.
  const stored = await page.evaluate(() => Object.entries(localStorage).flat().join('\n'));
  expect(stored).not.toContain('mine now');
  expect(stored).toContain('shadePixel'); // the student's raster tab is saved
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#code-export')]);
  const exported = JSON.parse(fs.readFileSync((await download.path())!, 'utf8'));
  expect(Object.keys(exported.stages).sort()).toEqual(['helpers', 'object', 'raster', 'screen', 'view', 'world']);
  expect(pageErrors).toEqual([]);
});

test('the demo and a lab that gives no module refuse a stage that imports coverage.js, saying what it may import', async ({
  page,
  staticURL,
}) => {
  await openEasel(page, staticURL);
  await expect(givenTab(page)).toHaveCount(0);
  expect(await page.evaluate((s) => window.easel.student.setCode('raster', s), importsCoverage)).toEqual({
    ok: false,
    error: { message: onlyHelpers, line: 1, column: 1 },
  });

  await openLab(page, staticURL, '13-performance');
  await expect(givenTab(page)).toHaveCount(0);
  expect(await page.evaluate((s) => window.easelLabs.page!.setCode('raster', s), importsCoverage)).toEqual({
    ok: false,
    error: { message: onlyHelpers, line: 1, column: 1 },
  });
});
