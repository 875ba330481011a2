// An OBJ whose faces name normals the file never defines loads, through the real
// page, and the loader's warning shows under the model picker beside the page's own
// note; window.easel.load's result carries the warnings of a load (none for a shape).
import { expect, openEasel, test } from './fixtures';

test('an OBJ naming undefined normals loads, and the note under the picker says so', async ({ page, pageErrors }) => {
  await openEasel(page);
  if (await page.locator('.app.folded-settings').count()) await page.click('.fold-settings');
  const obj = ['mtllib missing.mtl', 'v 0 0 0', 'v 1 0 0', 'v 1 1 0', 'v 0 1 0', 'f 1//5 2//5 3//5 4//5', ''];
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('#open-file')]);
  await chooser.setFiles({ name: 'no-normals.obj', mimeType: 'text/plain', buffer: Buffer.from(obj.join('\n')) });
  await expect(page.locator('#model-info')).toHaveText('2 triangles · 4 vertices');
  const notes = page.locator('#model-note > div');
  await expect(notes).toHaveCount(2);
  await expect(notes.nth(0)).toContainText('Materials not drawn: line 1 names missing.mtl');
  await expect(notes.nth(1)).toHaveText(
    'OBJ line 6: normal index 5 is out of range (the file has no normals before this line); its normals are computed from the faces instead',
  );
  await expect(page.locator('#error')).toBeHidden();
  const result = await page.evaluate(() => window.easel.load('cube'));
  expect(result.warnings).toEqual([]);
  await expect(page.locator('#model-note')).toBeHidden();
  expect(pageErrors).toEqual([]);
});
