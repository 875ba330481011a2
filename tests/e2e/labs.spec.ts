// The labs end to end: the index, a lab's page with its text typeset, its scene
// running, a student's code run through the panel and checked after the Run, the
// progress saved and shown on the index; a runaway stage failing its checks without
// stopping the page; and the grader on a folder of submissions. Each lab in use is
// saved as a picture in test-results/labs/. The pages are the built site (dist/ on
// the static server), as the grader and a course's host serve them.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from '@playwright/test';
import { labFolders, otherSolutions, seededBugs, solution, solutionStage, testedLabs } from '../labs/submissions';
import { expect, test } from './fixtures';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const shots = path.join(root, 'test-results/labs');
const broken = (name: string) => fs.readFileSync(path.join(root, 'tests/labs/broken', name), 'utf8');

const LABS = labFolders().map(({ number, key }) => ({ number, key, stage: solutionStage(number) }));

async function openLab(page: Page, site: string, key: string): Promise<void> {
  await page.goto(`${site}/labs.html#/${key}`);
  await page.waitForFunction(() => window.easelLabs?.page !== undefined && window.easelLabs.page !== null, undefined, {
    timeout: 60_000,
  });
}

/** Runs code in the lab's panel as the Run button does; the checks follow by themselves. */
async function runAndCheck(page: Page, stage: string, source: string): Promise<void> {
  const result = await page.evaluate(({ stage, source }) => window.easelLabs.page!.setCode(stage, source), {
    stage,
    source,
  });
  expect(result).toEqual({ ok: true });
  await expect(page.locator('#lab-check')).toHaveText('Check', { timeout: 60_000 });
  await expect(page.locator('#lab-checks-summary')).not.toHaveText(/Running|Not checked/, { timeout: 60_000 });
}

for (const lab of LABS) {
  test(`lab ${lab.number}: the solution, run in the panel, passes every check, and the index shows it`, async ({
    page,
    pageErrors,
    staticURL,
  }) => {
    await openLab(page, staticURL, lab.key);
    await expect(page.locator('#lab-text .katex').first()).toBeVisible();
    await expect(page.locator('#lab-text img').first()).toBeVisible();
    const checks = await page.evaluate((n) => window.easelLabs.checks(n).length, lab.number);
    expect(checks).toBeGreaterThan(2);
    await expect(page.locator('.lab-check')).toHaveCount(checks);
    await runAndCheck(page, lab.stage, solution(lab.number));
    await expect(page.locator('#lab-checks-summary')).toHaveText(`All ${checks} checks pass: this lab is done.`);
    await expect(page.locator('.lab-check.pass')).toHaveCount(checks);
    // The picture runs the student's stage.
    await expect(page.locator('#code-status')).toContainText('running mine');
    fs.mkdirSync(shots, { recursive: true });
    await page.screenshot({ path: path.join(shots, `${String(lab.number).padStart(2, '0')}.png`) });

    await page.goto(`${staticURL}/labs.html`);
    const card = page.locator(`.lab-card[data-lab="${lab.key}"]`);
    await expect(card).toHaveAttribute('data-done', 'true');
    await expect(card.locator('.lab-state')).toHaveText('done');
    expect(pageErrors).toEqual([]);
  });

  test(`lab ${lab.number}: a seeded bug fails its check, with the numbers`, async ({ page, staticURL }) => {
    const [bug] = await seededBugs(lab.number);
    await openLab(page, staticURL, lab.key);
    await runAndCheck(page, lab.stage, bug.source);
    const row = page.locator(`.lab-check[data-check="${bug.caughtBy[0]}"]`);
    await expect(row).toHaveClass(/fail/);
    await expect(row.locator('.lab-check-detail')).toContainText(/\d/);
    await row.scrollIntoViewIfNeeded();
    await page.screenshot({ path: path.join(shots, `${String(lab.number).padStart(2, '0')}-failing.png`) });
  });
}

/** A hash of the picture on the canvas now. */
const canvasHash = (page: Page) =>
  page.evaluate(() => {
    const canvas = document.querySelector<HTMLCanvasElement>('#view')!;
    const { data } = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height);
    let h = 0;
    for (let i = 0; i < data.length; i += 4) h = (Math.imul(h, 31) + data[i] + 7 * data[i + 1] + 13 * data[i + 2]) | 0;
    return h;
  });

test('a stage that never returns fails its checks, and the lab page goes on', async ({ page, staticURL }) => {
  // Lab 8: a spinning teapot, and four checks, each stopped after a frame's time.
  const lab = LABS[7];
  await openLab(page, staticURL, lab.key);
  // The live picture's watchdog stops it in the render thread, the checker's in the check thread.
  await runAndCheck(page, lab.stage, broken('hangs.js'));
  await expect(page.locator('.lab-check.fail')).toHaveCount(
    await page.evaluate((n) => window.easelLabs.checks(n).length, lab.number),
  );
  await expect(page.locator('.lab-check-detail').first()).toContainText('without finishing');
  // The render thread was started again with the lab's scene, which still moves.
  await expect(page.locator('#code-banner')).toBeVisible();
  const before = await canvasHash(page);
  await expect.poll(() => canvasHash(page), { timeout: 5000 }).not.toBe(before);
});

test('the tabs of the stages a lab does not ask for hold no answers to other labs, and Run there says what is missing', async ({
  page,
  staticURL,
}) => {
  // The demo's starters are working stages: the labs page must not even load them.
  const scripts: Promise<string>[] = [];
  page.on('response', (r) => void (r.url().endsWith('.js') && scripts.push(r.text())));
  await openLab(page, staticURL, LABS[5].key); // lab 6 asks for the raster stage only
  const code = await Promise.all(scripts);
  expect(code.length).toBeGreaterThan(2);
  for (const starter of ['The view stage (A4, A8)', 'The screen stage (A5, A9)', 'The raster stage (A6, A7)']) {
    expect(
      code.some((text) => text.includes(starter)),
      starter,
    ).toBe(false);
  }
  await page.click('#code-tab-view');
  const editor = page.locator('#code-editor .cm-content');
  await expect(editor).toContainText('Lab 6 runs the reference view stage: there is nothing to write here.');
  await expect(editor).not.toContainText('cullBackFaces');
  await page.click('#code-run');
  await expect(page.locator('#code-tab-view')).toHaveAttribute('data-mode', 'error');
  await expect(page.locator('#code-message')).toContainText('The stage must be the default export');
  // The lab's own tab still has its starter.
  await page.click('#code-tab-raster');
  await expect(editor).toContainText('export default function raster');
});

test("lab 2: after a Run the picture shows the student's own shapes; one that throws brings the lab's sphere back, saying why", async ({
  page,
  pageErrors,
  staticURL,
}) => {
  await openLab(page, staticURL, LABS[1].key);
  const note = page.locator('#picture-note');
  await expect(note).toHaveText(
    "The picture shows the lab's sphere; your shapes take its place once your object stage runs.",
  );
  const sphere = await canvasHash(page); // the lab's sphere turns, but slowly: a few frames keep most of it

  const right = solution(2);
  await runAndCheck(page, 'object', right);
  await expect(note).toHaveText('The picture shows your shapes, turning: cube(), cylinder(24), cone(24), sphere(16).');
  await expect.poll(() => canvasHash(page)).not.toBe(sphere);
  await page.locator('.lab-picture').screenshot({ path: path.join(shots, '02-shapes.png') });

  const throws = right.replace(/export function cone\(segments\) \{/, '$&\n  throw new Error("not yet");');
  expect(throws).not.toBe(right);
  await runAndCheck(page, 'object', throws);
  await expect(note).toContainText(
    /^The picture shows the lab's sphere, because your cone\(24\) threw at line \d+: not yet\.$/,
  );

  // Back on the reference: the lab's scene, and the note as at the start.
  await runAndCheck(page, 'object', right);
  await expect(note).toContainText('your shapes');
  await page.locator('#code-stop').click();
  await expect(note).toHaveText(
    "The picture shows the lab's sphere; your shapes take its place once your object stage runs.",
  );
  expect(pageErrors).toEqual([]);
});

test("lab 5: dragging the picture turns the camera by the student's orbit(), and by the page's where theirs fails", async ({
  page,
  pageErrors,
  staticURL,
}) => {
  const LAB5 = LABS[4];
  await openLab(page, staticURL, LAB5.key);
  const note = page.locator('#picture-note');
  const azimuth = () =>
    page.evaluate(() => {
      const { eye, target } = window.easelLabs.page!.camera();
      return (Math.atan2(eye[0] - target[0], eye[2] - target[2]) * 180) / Math.PI;
    });
  const box = (await page.locator('#view').boundingBox())!;
  const dragRight = async (px: number) => {
    const before = await azimuth();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + px, box.y + box.height / 2, { steps: 5 });
    await page.mouse.up();
    return before;
  };
  const turnedBy = async (px: number, degrees: number) => {
    const before = await dragRight(px);
    await expect.poll(async () => Math.round(((await azimuth()) - before) * 1e6) / 1e6).toBe(degrees);
  };
  await expect(note).toContainText("the page's orbit; yours takes over once your screen stage runs");

  // The solution's orbit turns the camera as the page's would: 0.5 degrees a pixel, back.
  const right = solution(5);
  await runAndCheck(page, 'screen', right);
  await turnedBy(40, -20);
  await expect(note).toHaveText('Dragging the picture turns the camera by your orbit().');

  // An orbit that keeps the camera where it was: the drag is theirs, so nothing turns.
  const still = right.replace(/export function orbit\(camera, dx, dy\) \{/, '$&\n  return camera;');
  expect(still).not.toBe(right);
  await runAndCheck(page, 'screen', still);
  await turnedBy(40, 0);
  await expect(note).toHaveText('Dragging the picture turns the camera by your orbit().');

  // One that throws: the page's orbit turns the camera, and the note says why and where.
  const throws = right.replace(/export function orbit\(camera, dx, dy\) \{/, '$&\n  throw new Error("no turning");');
  await runAndCheck(page, 'screen', throws);
  await turnedBy(30, -15);
  await expect(note).toContainText(/because your orbit\(\) threw at line \d+: no turning/);
  expect(pageErrors).toEqual([]);
});

/** The grader run on `args`, as a teacher's script runs it. */
const grade = (args: string[], timeout = 230_000) =>
  spawnSync(process.execPath, ['scripts/grade.mjs', ...args], { cwd: root, encoding: 'utf8', timeout });

/** A new folder of submissions: file name (a path within it) → text. */
function folderOf(files: Record<string, string>): string {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'easel-grade-'));
  for (const [name, text] of Object.entries(files)) {
    fs.mkdirSync(path.dirname(path.join(dir, name)), { recursive: true });
    fs.writeFileSync(path.join(dir, name), text);
  }
  return dir;
}

interface GradedLab {
  lab: number;
  submissions: { submission: string; passed: number; total: number; checks: { id: string; pass: boolean }[] }[];
}

test("the grader grades every lab's folder in one run, a page per core: each correct answer passes, each seeded bug fails its requirement's checks", async () => {
  test.setTimeout(600_000);
  const files: Record<string, string> = {};
  const bugs = new Map<string, string[]>();
  for (const lab of testedLabs()) {
    const dir = String(lab).padStart(2, '0');
    files[`${dir}/solution.js`] = solution(lab);
    for (const other of await otherSolutions(lab)) files[`${dir}/${other.name}.js`] = other.source;
    for (const bug of await seededBugs(lab)) {
      files[`${dir}/${bug.name}.js`] = bug.source;
      bugs.set(`${dir}/${bug.name}.js`, bug.caughtBy);
    }
  }
  const course = folderOf(files);
  const started = Date.now();
  const run = grade([course, '--out', fs.mkdtempSync(path.join(os.tmpdir(), 'easel-grades-')), '--json'], 580_000);
  const seconds = (Date.now() - started) / 1000;
  expect(run.status, run.stderr).toBe(1);
  // Progress as it goes: a line per submission on standard error.
  expect(run.stderr.split('\n').filter((l) => /^\d\d\/[\w-]+\.js: \d+\/\d+/.test(l))).toHaveLength(
    Object.keys(files).length,
  );
  const { labs } = JSON.parse(run.stdout) as { labs: GradedLab[] };
  expect(labs.map((l) => l.lab)).toEqual(testedLabs());
  const verdicts: string[] = [];
  for (const { lab, submissions } of labs) {
    const dir = String(lab).padStart(2, '0');
    expect(submissions.map((s) => `${dir}/${s.submission}`).sort()).toEqual(
      Object.keys(files)
        .filter((f) => f.startsWith(`${dir}/`))
        .sort(),
    );
    for (const s of submissions) {
      const name = `${dir}/${s.submission}`;
      const caughtBy = bugs.get(name);
      const failed = s.checks.filter((c) => !c.pass).map((c) => c.id);
      if (caughtBy) expect(failed, `${name} fails ${caughtBy.join(', ')}`).toEqual(expect.arrayContaining(caughtBy));
      else expect(failed, `${name} is correct`).toEqual([]);
      verdicts.push(name);
    }
  }
  console.log(
    `grader: ${verdicts.length} submissions over ${labs.length} labs in one run, ${seconds.toFixed(0)} s (${(seconds / verdicts.length).toFixed(2)} s each)`,
  );
});

const LAB1_CHECKS = [
  'scale',
  'rotate-x',
  'rotate-y',
  'rotate-z',
  'translate',
  'rotation-order',
  'composition',
  'animation',
  'picture',
];

test('the grader grades a folder: solutions, seeded bugs, a hang, a throw, a syntax error; its exit code says whether all passed', async () => {
  test.setTimeout(240_000);
  // Passing submissions only, one of them in the panel's export format as a student
  // downloads it: exit code 0, and with --json the JSON alone on standard output.
  const exported = {
    format: 'easel-code',
    version: 1,
    lab: '01-transformations',
    savedAt: new Date().toISOString(),
    stages: { object: solution(1) },
  };
  const passing = folderOf({ 'solution.js': solution(1), 'exported.json': JSON.stringify(exported) });
  const pass = grade(['--lab', '1', passing, '--out', path.join(passing, 'out'), '--workers', '2', '--json']);
  expect(pass.status, pass.stderr).toBe(0);
  const all = JSON.parse(pass.stdout);
  expect(all.lab).toBe(1);
  expect(
    all.submissions.map(
      (r: { submission: string; passed: number; total: number }) => `${r.submission} ${r.passed}/${r.total}`,
    ),
  ).toEqual(['exported.json 9/9', 'solution.js 9/9']);
  expect(pass.stderr).toContain('solution.js: 9/9  all pass');

  // Failing ones: exit code 1, a line each with the checks failed, a CSV and a JSON each.
  const bugs = (await seededBugs(1)).slice(0, 2);
  const failing = folderOf({
    ...Object.fromEntries(bugs.map((bug) => [`${bug.name}.js`, bug.source])),
    ...Object.fromEntries(['hangs-on-load.js', 'throws.js', 'syntax-error.js'].map((name) => [name, broken(name)])),
  });
  const out = path.join(failing, 'out');
  const run = grade(['--lab', '1', failing, '--out', out, '--workers', '2']);
  expect(run.status, run.stderr).toBe(1);
  const lines = run.stdout.trim().split('\n');
  for (const bug of bugs)
    for (const id of bug.caughtBy) expect(lines.find((l) => l.startsWith(`${bug.name}.js:`))).toContain(id);
  expect(lines).toContain(`hangs-on-load.js: 0/9  failed: ${LAB1_CHECKS.join(', ')}`);
  expect(lines.find((l) => l.startsWith('throws.js:'))).toMatch(/^throws\.js: 0\/9/);
  expect(lines.find((l) => l.startsWith('syntax-error.js:'))).toMatch(/^syntax-error\.js: 0\/9/);

  const csv = fs.readFileSync(path.join(out, 'lab-01.csv'), 'utf8').trim().split('\n');
  expect(csv[0]).toBe(`submission,score,passed,total,${LAB1_CHECKS.join(',')},reason`);
  expect(csv).toHaveLength(1 + 5);
  const hang = JSON.parse(fs.readFileSync(path.join(out, 'hangs-on-load.json'), 'utf8'));
  expect(hang.checks[0].detail).toMatch(/ran for \d+ ms without finishing/);
  expect(hang.checks[0].failure).toBe('stopped');
  const syntax = JSON.parse(fs.readFileSync(path.join(out, 'syntax-error.json'), 'utf8'));
  // One sentence, and no comparison claimed.
  expect(syntax.checks[0].detail).toMatch(
    /^your object stage did not load: Unexpected token \(the stage, line 3, column \d+\)$/,
  );
  expect(syntax.checks[0].compared).toBe('');
  expect(syntax.checks[0].failure).toBe('load');

  // A lab that does not exist is a mistake in the command: exit code 2, saying so.
  const unknown = grade(['--lab', '99', path.join(passing, 'solution.js'), '--out', out]);
  expect(unknown.status, unknown.stderr).toBe(2);
  expect(unknown.stderr).toContain(
    `grade: there is no lab 99; the labs are ${LABS.map((l) => l.number).join(', ')}\nusage: npm run grade`,
  );
});
