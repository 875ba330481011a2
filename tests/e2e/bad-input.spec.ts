// Bad input on every path a person can take, through the real page at a laptop's
// size: model files chosen with "Open OBJ/PLY…" or dropped (empty, too big, an
// image, another format, an OBJ without its .mtl, more triangles than a model may
// have), code files imported into the panel (not JSON, another tool's JSON, too
// big), a browser that will not keep the code (storage full, storage off), and
// sizes and cameras from window.easel.set that cannot be drawn. Each case checks
// that the page says what was wrong and where, that nothing is lost (the previous
// model still draws the same picture, the code stays in the editor), that no page
// error happened, and that frames keep coming. Screenshots of some of the messages
// go to test-results/bad-input/.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from '@playwright/test';
import { expect, openEasel, openLabs, test } from './fixtures';

const shots = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../test-results/bad-input');
const MiB = 2 ** 20;

test.use({ viewport: { width: 1280, height: 720 } });

type FileSpec = { name: string; mimeType: string; buffer: Buffer };
const text = (name: string, body: string): FileSpec => ({ name, mimeType: 'text/plain', buffer: Buffer.from(body) });
const bytes = (name: string, body: Buffer): FileSpec => ({ name, mimeType: 'application/octet-stream', buffer: body });

/** The canvas now (a frame showing every change so far): its size, a fingerprint, the model's triangles. */
async function shown(page: Page) {
  return page.evaluate(async () => {
    const { width, height, rgba } = await window.easel.pixels();
    let hash = 0;
    for (let i = 0; i < rgba.length; i++) hash = (Math.imul(hash, 31) + rgba[i]) | 0;
    return { width, height, hash, triangles: window.easel.stats().trianglesIn };
  });
}

async function framesKeepComing(page: Page): Promise<void> {
  const presented = () => page.evaluate(() => window.easel.stats().presentedFrames);
  const before = await presented();
  await expect.poll(presented, { timeout: 5_000 }).toBeGreaterThan(before + 2);
}

/** Clicks `button` and picks `file` in the file chooser it opens. */
async function choose(page: Page, button: string, file: FileSpec | string): Promise<void> {
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click(button)]);
  await chooser.setFiles(file);
}

/** Drags `file` over the element at `selector` and drops it there. */
async function drop(page: Page, selector: string, file: FileSpec): Promise<void> {
  const dataTransfer = await page.evaluateHandle(
    ({ name, mimeType, base64 }) => {
      const dt = new DataTransfer();
      dt.items.add(new File([Uint8Array.from(atob(base64), (c) => c.charCodeAt(0))], name, { type: mimeType }));
      return dt;
    },
    { name: file.name, mimeType: file.mimeType, base64: file.buffer.toString('base64') },
  );
  for (const type of ['dragenter', 'dragover', 'drop']) await page.dispatchEvent(selector, type, { dataTransfer });
}

/** Unfolds the settings panel (folded at first in a window this narrow). */
async function showSettings(page: Page): Promise<void> {
  if (await page.locator('.app.folded-settings').count()) await page.click('.fold-settings');
  await expect(page.locator('#model')).toBeVisible();
}

/** The error box says `title` and every one of `parts`; then it is dismissed, as a person would. */
async function expectError(page: Page, title: string, ...parts: (string | RegExp)[]): Promise<void> {
  await expect(page.locator('#error strong')).toHaveText(title);
  for (const part of parts) await expect(page.locator('#error-message')).toContainText(part);
}

async function dismissError(page: Page): Promise<void> {
  await page.click('#error .close');
  await expect(page.locator('#error')).toBeHidden();
}

/** A binary PLY of one triangle whose header claims `faces` faces, with `faceBytes` bytes for them. */
function ply(faces: number, faceBytes: Buffer): Buffer {
  const header = [
    'ply',
    'format binary_little_endian 1.0',
    'element vertex 3',
    'property float x',
    'property float y',
    'property float z',
    `element face ${faces}`, // line 7
    'property list uchar int vertex_indices',
    'end_header',
    '',
  ].join('\n');
  const vertices = Buffer.from(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).buffer);
  return Buffer.concat([Buffer.from(header), vertices, faceBytes]);
}
const ONE_FACE = Buffer.from([3, 0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0]);
const MAX_TRIANGLES = 2 ** 24; // kMaxTriangles, wasm/src/scene/formats.h

const PNG = Buffer.from(
  'iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+M9QDwADhgGAWjR9awAAAABJRU5ErkJggg==',
  'base64',
);
// A binary glTF header: "glTF", version 2, length 12.
const GLB = Buffer.from([0x67, 0x6c, 0x54, 0x46, 2, 0, 0, 0, 12, 0, 0, 0]);
const FORMATS = 'it reads OBJ and PLY (.obj, .ply), plain or gzip-compressed (.obj.gz, .ply.gz)';

test('model files that are empty, too big, not models, without their .mtl, or with too many triangles', async ({
  page,
  pageErrors,
}, testInfo) => {
  await openEasel(page);
  await showSettings(page); // where "Open OBJ/PLY…" is
  const model = await page.locator('#model').inputValue();
  const info = await page.locator('#model-info').textContent();
  const before = await shown(page);
  expect(before.triangles).toBeGreaterThan(0);
  /** The model from before the bad file is on the canvas still, the same picture, and frames keep coming. */
  const kept = async () => {
    expect(await shown(page)).toEqual(before);
    await expect(page.locator('#model')).toHaveValue(model);
    await expect(page.locator('#model-info')).toHaveText(info!);
    await framesKeepComing(page);
  };

  await test.step('1. a 0-byte file', async () => {
    await choose(page, '#open-file', text('empty.obj', ''));
    await expectError(page, 'Could not load empty.obj', 'empty.obj: the file is empty');
    await kept();
    await dismissError(page);
  });

  await test.step('2. a file just over the 512 MiB a model file may be', async () => {
    const file = testInfo.outputPath('too-big.obj');
    fs.mkdirSync(path.dirname(file), { recursive: true });
    fs.writeFileSync(file, '');
    fs.truncateSync(file, 512 * MiB + 1); // sparse: it takes no disk, and the page never reads it
    await choose(page, '#open-file', file);
    await expectError(
      page,
      'Could not load too-big.obj',
      'too-big.obj is 536,870,913 bytes, more than the 512 MiB (536,870,912 bytes) a model file may be',
    );
    await kept();
    await dismissError(page);
  });

  await test.step('3. a PNG and a .glb, dropped and chosen where a model goes', async () => {
    await drop(page, 'canvas#view', bytes('photo.png', PNG));
    await expectError(
      page,
      'Could not load photo.png',
      `photo.png is a PNG image, not a model format this page reads: ${FORMATS}`,
    );
    await kept();
    fs.mkdirSync(shots, { recursive: true });
    await page.screenshot({ path: path.join(shots, 'not-a-model.png') });
    await dismissError(page);

    await choose(page, '#open-file', bytes('scene.glb', GLB));
    await expectError(
      page,
      'Could not load scene.glb',
      `scene.glb is binary glTF (.glb), not a model format this page reads: ${FORMATS}`,
    );
    await kept();
    await dismissError(page);

    // A near miss of the canvas, on the settings beside it, is read the same (the
    // browser would otherwise leave the page to show the file).
    await drop(page, '.settings-panel .brand', bytes('scene.glb', GLB));
    await expectError(page, 'Could not load scene.glb', 'scene.glb is binary glTF (.glb), not a model format');
    await kept();
    await dismissError(page);
  });

  await test.step('5. more triangles than a model may have, and a header that claims 10^7 faces', async () => {
    // The smallest file over the limit: one byte (an empty list) for each face, 16 MiB
    // of zeros written as a sparse file.
    const many = testInfo.outputPath('many.ply');
    const start = ply(MAX_TRIANGLES + 1, Buffer.alloc(0));
    fs.writeFileSync(many, start);
    fs.truncateSync(many, start.length + MAX_TRIANGLES + 1);
    await choose(page, '#open-file', many);
    await expectError(
      page,
      'Could not load many.ply',
      'many.ply: PLY header line 7: element face 16777217 is more than the 16777216 triangles a model may have',
    );
    await kept();
    await dismissError(page);

    // 10^7 is under the limit, and a file that held them would be 130 MB: this one holds one.
    await drop(page, 'canvas#view', bytes('claims.ply', ply(10_000_000, ONE_FACE)));
    await expectError(
      page,
      'Could not load claims.ply',
      /claims\.ply: PLY header line 7: element face 10000000 needs at least 1 byte each, but only .* \(a wrong count, or a truncated file\)/,
    );
    await kept();
    await dismissError(page);
  });

  await test.step('4. an OBJ that names a .mtl it was not given loads, and says so', async () => {
    const obj = ['# one triangle', 'mtllib missing.mtl', 'v 0 0 0', 'v 1 0 0', 'v 0 1 0', 'usemtl x', 'f 1 2 3', ''];
    await drop(page, 'canvas#view', text('no-materials.obj', obj.join('\n')));
    await expect(page.locator('#model-info')).toHaveText('1 triangles · 3 vertices');
    await expect(page.locator('#model-note')).toHaveText(
      'Materials not drawn: line 2 names missing.mtl, a material file this page was not given (it reads one file); the model is drawn in the page’s own material.',
    );
    await expect(page.locator('#error')).toBeHidden();
    const now = await shown(page);
    expect(now.triangles).toBe(1);
    expect(now.hash).not.toBe(before.hash);
    await framesKeepComing(page);
    await page.screenshot({ path: path.join(shots, 'material-note.png') });
    // The note is about that file: the next model has none.
    await page.selectOption('#model', 'teapot');
    await expect(page.locator('#model-info')).toContainText('triangles');
    await expect(page.locator('#model-note')).toBeHidden();
  });
  expect(pageErrors).toEqual([]);
});

/** What window.easel.set throws for `options`, or 'no error'. */
async function setError(page: Page, options: unknown): Promise<string> {
  return page.evaluate((o) => {
    try {
      window.easel.set(o as never);
      return 'no error';
    } catch (error) {
      return (error as Error).message;
    }
  }, options);
}

test('sizes and cameras from window.easel.set that cannot be drawn are refused at once', async ({
  page,
  pageErrors,
}) => {
  await openEasel(page);
  await page.evaluate(() => window.easel.load('teapot'));
  const before = await shown(page);

  await test.step('8. the canvas at 1×1 draws; 8192×8192 and 0 are refused with the range', async () => {
    expect(await setError(page, { width: 1, height: 1 })).toBe('no error');
    expect(await shown(page)).toMatchObject({ width: 1, height: 1 });
    await expect(page.locator('#size option:checked')).toHaveText('1 × 1');
    await framesKeepComing(page);
    for (const [options, message] of [
      [{ width: 8192, height: 8192 }, 'set: width: 8192 is not a whole number of pixels from 1 to 4096'],
      [{ width: 0 }, 'set: width: 0 is not a whole number of pixels from 1 to 4096'],
      [{ height: 4097 }, 'set: height: 4097 is not a whole number of pixels from 1 to 4096'],
    ] as const) {
      expect(await setError(page, options)).toBe(message);
    }
    expect(await shown(page)).toMatchObject({ width: 1, height: 1 }); // nothing was sent
    await expect(page.locator('#size option:checked')).toHaveText('1 × 1');
    await expect(page.locator('#error')).toBeHidden();
    await framesKeepComing(page);
    // The size control offers only sizes that draw.
    await showSettings(page);
    await page.selectOption('#size', '640x480');
    expect(await shown(page)).toMatchObject({ width: 640, height: 480 });
    // Back at the size from before: the same picture as before.
    await page.evaluate(({ width, height }) => window.easel.set({ width, height }), before);
    expect(await shown(page)).toEqual(before);
  });

  await test.step('9. cameras with NaN, infinities, the eye on the target: refused, the camera kept', async () => {
    const refused: Array<[unknown, string]> = [
      [{ eye: [Number.NaN, 0, 3], target: [0, 0, 0] }, 'camera.eye: [NaN, 0, 3] is not three finite numbers [x, y, z]'],
      [
        { eye: [0, 0, 3], target: [0, Number.POSITIVE_INFINITY, 0] },
        'camera.target: [0, Infinity, 0] is not three finite numbers [x, y, z]',
      ],
      [
        { eye: [0, 0, 3], target: [0, 0, 0], up: [0, Number.NEGATIVE_INFINITY, 0] },
        'camera.up: [0, -Infinity, 0] is not three finite numbers [x, y, z]',
      ],
      [{ eye: [0, 0, 3], target: [0, 0, 0], fovY: Number.NaN }, 'camera.fovY: NaN is not a finite number'],
      [
        { eye: [0, 0, 3], target: [0, 0, 0], far: Number.POSITIVE_INFINITY },
        'camera.far: Infinity is not a finite number',
      ],
      [
        { eye: [1e39, 0, 0], target: [0, 0, 0] },
        'camera.eye: [1e+39, 0, 0] is not three numbers [x, y, z] within ±3.4e38 (the range of a 32-bit float)',
      ],
      [
        { eye: [0, 0, 3], target: [0, 0, 3] },
        'camera.target: [0, 0, 3] is the same point as camera.eye; the target must be a point other than the eye',
      ],
      [
        { eye: [0, 3, 0], target: [0, 0, 0] },
        'camera.up: [0, 1, 0] (the default) is zero or parallel to the view direction from camera.eye to camera.target; up must point across it',
      ],
    ];
    for (const [camera, message] of refused) expect(await setError(page, { camera })).toBe(`set: ${message}`);
    expect(await shown(page)).toEqual(before);
    await expect(page.locator('#error')).toBeHidden();
    await framesKeepComing(page);
    // The mouse carries on from the camera kept: a drag turns the teapot, still in view.
    const box = (await page.locator('canvas#view').boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 80, box.y + box.height / 2 + 10, { steps: 5 });
    await page.mouse.up();
    await expect.poll(async () => (await shown(page)).hash).not.toBe(before.hash);
    expect(await page.evaluate(() => window.easel.stats().trianglesDrawn)).toBeGreaterThan(0);
  });
  expect(pageErrors).toEqual([]);
});

// ---- the code panel -----------------------------------------------------------------

const codeOf = (page: Page, tab: string) => page.evaluate((t) => window.easel.student.getCode(t as never), tab);

async function typeAtTop(page: Page, line: string): Promise<void> {
  await page.locator('#code-editor .cm-content').click();
  await page.keyboard.press('Control+Home');
  await page.keyboard.type(line);
  await page.keyboard.press('Enter');
}

test('imports that are not code files, and storage that is full, keep the code in the editor', async ({
  page,
  pageErrors,
}, testInfo) => {
  await openEasel(page);
  await typeAtTop(page, '// mine, typed before the imports');
  const saved = () => page.evaluate(() => localStorage.getItem('easel.code.demo.raster'));
  const code = await codeOf(page, 'raster');
  await expect.poll(saved).toBe(code);
  const kept = async () => {
    expect(await codeOf(page, 'raster')).toBe(code);
    expect(await saved()).toBe(code);
    await expect(page.locator('#code-status')).toHaveText(/^reference · /);
  };

  await test.step('6. malformed JSON, another tool’s JSON, a 50 MB file', async () => {
    await choose(page, '#code-import', text('broken.json', '{"format": "easel-code", "stages": {"raster": "x"'));
    await expect(page.locator('#code-note')).toHaveText(
      /^Nothing imported from broken\.json\. The file is not JSON \(.+\); kept all your current code\.$/,
    );
    await kept();

    const pkg = {
      name: 'my-app',
      version: '1.0.0',
      scripts: { build: 'vite build' },
      dependencies: { three: '^0.170.0' },
    };
    await choose(page, '#code-import', text('package.json', JSON.stringify(pkg, null, 2)));
    await expect(page.locator('#code-note')).toHaveText(
      'Nothing imported from package.json. The file is not an Easel code file (format is missing, expected "easel-code"); kept all your current code.',
    );
    await kept();

    // A code file in form, 50 MB of it: refused by its size, before it is read.
    const huge = testInfo.outputPath('huge.json');
    fs.mkdirSync(path.dirname(huge), { recursive: true });
    const head = '{"format":"easel-code","version":1,"lab":"demo","stages":{"raster":"//';
    const tail = '"}}';
    fs.writeFileSync(huge, head + 'x'.repeat(50 * MiB - head.length - tail.length) + tail);
    await choose(page, '#code-import', huge);
    await expect(page.locator('#code-note')).toHaveText(
      'Could not read huge.json: it is 52,428,800 bytes, more than the 16 MiB (16,777,216 bytes) a code file may be; kept all your current code.',
    );
    await kept();
    fs.mkdirSync(shots, { recursive: true });
    await page.screenshot({ path: path.join(shots, 'import-too-big.png') });
  });

  await test.step('7a. storage full: the code stays, the panel says saving is off and how to export', async () => {
    // Filled for real, in chunks that halve until not one more character fits.
    const filled = await page.evaluate(() => {
      let chunk = 'x'.repeat(2 ** 20);
      let keys = 0;
      while (chunk.length) {
        try {
          localStorage.setItem(`fill.${keys}`, chunk);
          keys++;
        } catch {
          chunk = chunk.slice(0, chunk.length >> 1);
        }
      }
      return keys;
    });
    expect(filled).toBeGreaterThan(0);
    await typeAtTop(page, '// typed while the storage is full');
    const saving = page.locator('#code-saving');
    await expect(saving).toHaveText(
      'Could not save your raster code: this browser’s storage for the site is full (over its quota). Saving is off: your code stays in the editor while this page is open, but is not kept in this browser. Export it to a file (the Export button below the editor) to keep it.',
    );
    const typed = await codeOf(page, 'raster');
    expect(typed.startsWith('// typed while the storage is full\n')).toBe(true);
    expect(await saved()).toBe(code); // what was saved before stays saved
    await page.screenshot({ path: path.join(shots, 'storage-full.png') });
    // Export, as it says, keeps what was typed.
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#code-export')]);
    expect(JSON.parse(fs.readFileSync(await download.path(), 'utf8')).stages.raster).toBe(typed);
    // Room again: the next save goes through, and the warning goes.
    await page.evaluate((n) => {
      for (let i = 0; i <= n; i++) localStorage.removeItem(`fill.${i}`);
    }, filled);
    await typeAtTop(page, '// typed with room again');
    await expect(saving).toBeHidden();
    await expect.poll(saved).toBe(await codeOf(page, 'raster'));
    await framesKeepComing(page);
  });
  expect(pageErrors).toEqual([]);
});

test('7c. site data blocked on a static host: the demo and the labs start, on the transfer path, saying why', async ({
  page,
  staticURL,
  pageErrors,
}) => {
  // Reading window.localStorage or sessionStorage throws, as with site data blocked;
  // without session storage the one reload that isolates the page cannot be marked.
  await page.addInitScript(() => {
    const refuse = () => {
      throw new DOMException('Access is denied for this document.', 'SecurityError');
    };
    for (const name of ['localStorage', 'sessionStorage']) Object.defineProperty(window, name, { get: refuse });
  });
  await openEasel(page, `${staticURL}/`);
  expect(await page.evaluate(() => window.easel.stats().path)).toBe('transfer');
  await expect(page.locator('#path')).toHaveAttribute(
    'title',
    /not isolated: the browser keeps no session storage for the site, so the page cannot reload to be isolated/,
  );
  await framesKeepComing(page);
  await openLabs(page, `${staticURL}/labs.html`);
  await expect(page.locator('.lab-card')).not.toHaveCount(0);
  await openLabs(page, `${staticURL}/labs.html#/01-transformations`);
  await expect(page.locator('#lab-checks-summary')).not.toHaveText(/Running/, { timeout: 60_000 });
  await expect(page.locator('.lab-check').first()).toBeVisible();
  expect(pageErrors).toEqual([]);
});

test('7b. storage off: the page starts, the code stays, and the panel says saving is off', async ({
  page,
  pageErrors,
}) => {
  // Stubbed Storage methods; with ?blocked, what Chromium does with site data
  // blocked: reading window.localStorage (and sessionStorage) itself throws.
  await page.addInitScript(() => {
    const refuse = () => {
      throw new DOMException('Access is denied for this document.', 'SecurityError');
    };
    if (location.search.includes('blocked')) {
      for (const name of ['localStorage', 'sessionStorage']) Object.defineProperty(window, name, { get: refuse });
    } else {
      for (const name of ['getItem', 'setItem', 'removeItem'] as const) Storage.prototype[name] = refuse;
    }
  });
  const off =
    'Saving is off: this browser does not let the site store anything (SecurityError). Your code stays in the editor while this page is open, but is not kept in this browser. Export it to a file (the Export button below the editor) to keep it.';
  for (const url of ['/', '/?blocked']) {
    await test.step(url, async () => {
      await openEasel(page, url);
      await expect(page.locator('#code-saving')).toHaveText(off);
      await expect(page.locator('#code-status')).toHaveText(/^reference · the starter code is in the editor/);
      await typeAtTop(page, '// typed with storage off');
      await expect(page.locator('#code-saving')).toHaveText(
        /^Could not save your raster code: this browser does not let the site store anything \(SecurityError\)\. Saving is off: .*Export it to a file \(the Export button below the editor\) to keep it\.$/,
      );
      expect((await codeOf(page, 'raster')).startsWith('// typed with storage off\n')).toBe(true);
      const [download] = await Promise.all([page.waitForEvent('download'), page.click('#code-export')]);
      expect(JSON.parse(fs.readFileSync(await download.path(), 'utf8')).stages.raster).toBe(
        await codeOf(page, 'raster'),
      );
      // The side panels still fold (for this visit), and the picture runs.
      await page.click('.fold-code');
      await expect(page.locator('.app')).toHaveClass(/folded-code/);
      await page.click('.fold-code');
      await framesKeepComing(page);
    });
  }
  expect(pageErrors).toEqual([]);
});
