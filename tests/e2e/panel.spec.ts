// The student-code panel in the page: nothing typed is lost (autosave across a
// reload, export and import), nothing saved or imported runs by itself, and a
// syntax error is shown at its line before anything is sent.
import fs from 'node:fs';
import type { Page } from '@playwright/test';
import { expect, openEasel, test } from './fixtures';

const editor = (page: Page) => page.locator('#code-editor .cm-content');

/** A tab's whole text, as the editor holds it (the DOM has only the lines in view). */
async function editorText(page: Page, tab: string): Promise<string> {
  return page.evaluate((t) => window.easel.student.getCode(t as any), tab);
}

/** Types at the start of the shown tab, on a line of its own. */
async function typeAtTop(page: Page, text: string): Promise<void> {
  await editor(page).click();
  await page.keyboard.press('Control+Home');
  await page.keyboard.type(text);
  await page.keyboard.press('Enter');
}

async function openTab(page: Page, tab: string): Promise<void> {
  await page.click(`#code-tab-${tab}`);
  await expect(page.locator(`#code-tab-${tab}`)).toHaveAttribute('aria-selected', 'true');
}

test.beforeEach(async ({ page }) => {
  await openEasel(page);
  await expect(page.locator('#code-panel')).toBeVisible();
});

test('every tab starts from its starter code, on the reference', async ({ page, pageErrors }) => {
  for (const tab of ['object', 'world', 'view', 'screen', 'raster', 'helpers']) {
    await openTab(page, tab);
    const text = await editorText(page, tab);
    expect(text.length).toBeGreaterThan(300);
    if (tab !== 'helpers') {
      expect(text).toContain('export default function');
      await expect(page.locator('#code-status')).toHaveText(/^reference · the starter code is in the editor/);
    }
  }
  expect(pageErrors).toEqual([]);
});

test('autosave: text typed and reloaded at once is still there, and does not run', async ({ page, pageErrors }) => {
  await openTab(page, 'view');
  const mark = `// autosave ${Date.now()}`;
  await typeAtTop(page, mark);
  await page.reload(); // at once: no time for the 300 ms save; the page's pagehide flush keeps it
  await openEasel(page);
  await openTab(page, 'view');
  expect((await editorText(page, 'view')).startsWith(`${mark}\n`)).toBe(true);
  await expect(page.locator('#code-editor .cm-line').first()).toHaveText(mark);
  await expect(page.locator('#code-status')).toHaveText(
    'reference · your saved code is in the editor; it runs only when you press Run',
  );
  await expect(page.locator('#code-tab-view')).toHaveAttribute('data-mode', 'reference');
  // The other tabs were not touched, and are not marked as saved.
  await openTab(page, 'world');
  await expect(page.locator('#code-status')).toHaveText(/^reference · the starter code/);
  expect(pageErrors).toEqual([]);
});

test('export, clear, import: the same code comes back, and does not run', async ({ page, pageErrors }) => {
  await openTab(page, 'raster');
  await typeAtTop(page, '// my raster, exported');
  const raster = await editorText(page, 'raster');
  await openTab(page, 'helpers');
  await typeAtTop(page, '// my helpers');
  const helpers = await editorText(page, 'helpers');

  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#code-export')]);
  expect(download.suggestedFilename()).toMatch(/^easel-demo-code-\d{4}-\d\d-\d\d\.json$/);
  const file = await download.path();
  const saved = JSON.parse(fs.readFileSync(file, 'utf8'));
  expect(saved).toMatchObject({ format: 'easel-code', version: 1, lab: 'demo', stages: { raster, helpers } });
  expect(Object.keys(saved.stages).sort()).toEqual(['helpers', 'object', 'raster', 'screen', 'view', 'world']);

  // Clear: the editors empty, the storage too, and the page reloaded.
  for (const tab of ['raster', 'helpers']) {
    await openTab(page, tab);
    await editor(page).click();
    await page.keyboard.press('Control+A');
    await page.keyboard.press('Delete');
    expect(await editorText(page, tab)).toBe('');
  }
  await page.evaluate(() => localStorage.clear());
  await page.reload();
  await openEasel(page);
  await openTab(page, 'raster');
  expect(await editorText(page, 'raster')).not.toContain('// my raster, exported');

  await page.setInputFiles('#code-import-file', file);
  await expect(page.locator('#code-note')).toContainText('Imported object, world, view, screen, raster, helpers');
  expect(await editorText(page, 'raster')).toBe(raster);
  await expect(page.locator('#code-status')).toHaveText(
    'reference · the imported code is in the editor; it runs only when you press Run',
  );
  await openTab(page, 'helpers');
  expect(await editorText(page, 'helpers')).toBe(helpers);

  // Imported code is saved like typed code: a reload keeps it.
  await page.reload();
  await openEasel(page);
  await openTab(page, 'raster');
  expect(await editorText(page, 'raster')).toBe(raster);
  expect(pageErrors).toEqual([]);
});

test('import says exactly what it could not read, and keeps that code', async ({ page }) => {
  await openTab(page, 'raster');
  const before = await editorText(page, 'raster');
  const file = {
    format: 'easel-code',
    version: 1,
    lab: 'demo',
    savedAt: new Date().toISOString(),
    stages: { raster: 42, view: '// imported view\nexport default function view(frame) {}\n' },
  };
  await page.setInputFiles('#code-import-file', {
    name: 'mixed.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(file)),
  });
  await expect(page.locator('#code-note')).toHaveText(
    'Imported view from mixed.json; press Run to use it. stages.raster is not text (it is the number 42); kept your current raster code.',
  );
  expect(await editorText(page, 'raster')).toBe(before);
  await openTab(page, 'view');
  expect(await editorText(page, 'view')).toBe(file.stages.view);

  await page.setInputFiles('#code-import-file', {
    name: 'notes.txt',
    mimeType: 'text/plain',
    buffer: Buffer.from('not json at all'),
  });
  await expect(page.locator('#code-note')).toContainText('The file is not JSON');
  await expect(page.locator('#code-note')).toContainText('kept all your current code');
});

test('a syntax error shows at its line and column, and nothing is sent', async ({ page, pageErrors }) => {
  await openTab(page, 'raster');
  // The start of line 4 (a line element per line of text, however it wraps).
  await page
    .locator('#code-editor .cm-line')
    .nth(3)
    .click({ position: { x: 1, y: 2 } });
  await page.keyboard.type('const broken = ;');
  await page.keyboard.press('Enter');
  await page.keyboard.press('Control+Enter');

  await expect(page.locator('#code-message')).toHaveText('Syntax error, line 4, column 16: Unexpected token');
  await expect(page.locator('#code-status')).toHaveText(
    'syntax error at line 4, column 16: nothing sent, still on the reference',
  );
  await expect(page.locator('#code-tab-raster')).toHaveAttribute('data-mode', 'error');
  // The line is marked: tinted, its number red, the token underlined.
  await expect(page.locator('.cm-line.cm-error-line')).toHaveText('const broken = ;');
  await expect(page.locator('.cm-gutterElement.cm-error-gutter')).toHaveText('4');
  await expect(page.locator('.cm-lintRange-error')).toHaveCount(1);
  expect(await page.evaluate(() => window.easel.student.active())).toEqual([]);

  // Fixed and run again: the marks go, and the stage runs.
  await page.locator('.cm-line.cm-error-line').click({ position: { x: 1, y: 2 } });
  await page.keyboard.press('End'); // the line is short: no wrapping
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.type('1');
  await page.click('#code-run');
  await expect(page.locator('#code-status')).toHaveText('running mine');
  await expect(page.locator('.cm-line.cm-error-line')).toHaveCount(0);
  await expect(page.locator('#code-message')).toBeHidden();
  expect(await page.evaluate(() => window.easel.student.active())).toEqual(['raster']);
  expect(pageErrors).toEqual([]);
});

test('completion after frame. lists the fields with their docs; hovering one shows its doc', async ({ page }) => {
  await openTab(page, 'raster');
  await editor(page).click();
  await page.keyboard.press('Control+End');
  await page.keyboard.press('Enter');
  await page.keyboard.type('export const probe = (frame) => frame.screenX');
  const list = page.locator('.cm-tooltip-autocomplete');
  await expect(list).toBeVisible();
  await expect(list).toContainText('screenXY');
  await expect(page.locator('.cm-completionInfo')).toContainText('24.8 fixed point');

  await page.keyboard.press('Escape');
  await page.keyboard.press('Control+Home'); // the top, where the stage uses frame.drawCount
  await page.locator('#code-editor .cm-content').getByText('drawCount', { exact: true }).first().hover();
  await expect(page.locator('.cm-tooltip-hover')).toContainText('StageFrame.drawCount: number');
});

test('the starters run in the render thread; the raster starter draws what the reference draws', async ({
  page,
  pageErrors,
}) => {
  await page.evaluate(() => window.easel.set({ shading: 'flat' }));
  await openTab(page, 'raster');
  await page.click('#code-run');
  await expect(page.locator('#code-status')).toHaveText('running mine');
  await expect(page.locator('#code-tab-raster')).toHaveAttribute('data-mode', 'mine');
  await page.click('#code-compare-button');
  await expect(page.locator('#code-compare')).toBeVisible();
  await expect(page.locator('#compare-count')).toHaveText('identical: 0 pixels differ');
  // The profiler marks the stage that runs student code, and shows the reference's time too.
  await expect(page.locator('.profile-mine:visible')).toHaveCount(1);
  await expect(page.locator('#code-profile')).toContainText('your code in raster');
  await expect(page.locator('.profile-value.ref:visible').first()).toContainText('ref ');
  // With the reference in object, world and view, they run as one pass, timed as view.
  const objectTime = page.locator('.profile-values[data-row="object"]');
  await expect(objectTime).toContainText('in view’s pass');

  // Every other starter runs too, with the helpers they import.
  for (const tab of ['object', 'world', 'view', 'screen']) {
    await openTab(page, tab);
    await page.click('#code-mode-mine + label');
    await expect(page.locator('#code-status')).toHaveText('running mine');
  }
  // A student's object stage: stage by stage, each timed on its own.
  await expect(objectTime).toContainText(' ms · ');
  expect((await page.evaluate(() => window.easel.student.active())).sort()).toEqual([
    'object',
    'raster',
    'screen',
    'view',
    'world',
  ]);
  // All five: colours a level apart here and there (doubles against floats), no more.
  const all = await page.evaluate(async () => {
    const p = await window.easel.student.compare();
    return { differing: p.differing, pixels: p.width * p.height };
  });
  expect(all.differing).toBeLessThan(0.002 * all.pixels);

  // Stop: every stage back on the reference; the code stays.
  const view = await editorText(page, 'view');
  await page.click('#code-stop');
  await expect(page.locator('#code-status')).toHaveText('reference · stopped: press Run to use your code again');
  expect(await page.evaluate(() => window.easel.student.active())).toEqual([]);
  expect(await editorText(page, 'view')).toBe(view);
  expect(pageErrors).toEqual([]);
});

test('on a static host without cross-origin isolation the panel works the same', async ({
  page,
  staticURL,
  pageErrors,
}) => {
  await openEasel(page, `${staticURL}/`);
  expect(await page.evaluate(() => self.crossOriginIsolated)).toBe(false);
  await openTab(page, 'screen');
  await page.keyboard.press('Control+Enter'); // the tab has the focus: the panel runs it
  await expect(page.locator('#code-status')).toHaveText('running mine');
  await typeAtTop(page, '// kept on the static host');
  await page.reload();
  await openEasel(page, `${staticURL}/`);
  await openTab(page, 'screen');
  expect((await editorText(page, 'screen')).startsWith('// kept on the static host\n')).toBe(true);
  await expect(page.locator('#code-status')).toHaveText(/^reference · your saved code/);
  expect(await page.evaluate(() => window.easel.student.active())).toEqual([]);
  expect(pageErrors).toEqual([]);
});

test('reset to starter asks first, and undo brings the text back', async ({ page }) => {
  await openTab(page, 'world');
  const starter = await editorText(page, 'world');
  await typeAtTop(page, '// my world');
  const mine = await editorText(page, 'world');

  page.once('dialog', (d) => void d.dismiss());
  await page.click('#code-reset');
  expect(await editorText(page, 'world')).toBe(mine); // said no: nothing changed

  let asked = '';
  page.once('dialog', (d) => ((asked = d.message()), void d.accept()));
  await page.click('#code-reset');
  expect(asked).toMatch(/Replace your world stage code with the starter code\?/);
  expect(await editorText(page, 'world')).toBe(starter);
  await expect(page.locator('#code-note')).toContainText('back to the starter code');

  await editor(page).click();
  await page.keyboard.press('Control+z');
  expect(await editorText(page, 'world')).toBe(mine);
});
