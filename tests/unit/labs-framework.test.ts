// What every lab shares, without the module: the comparisons checks are made of,
// the seeded inputs, the registry (every folder a lab, no list written by hand),
// the lab texts (every formula typesets, every figure exists),
// submissions as the grader reads them, and progress as the index reads it.
import { describe, expect, it } from 'vitest';
import fs from 'node:fs';
import path from 'node:path';
import { compareNumbers, numbersFinding, pictureFinding } from '../../web/src/labs/lab-check';
import { seeded } from '../../web/src/labs/seeded.js';
import { poseAt } from '../../web/src/engine/lab-scene';
import { BUILT } from '../../web/src/labs/catalog';
import { LABS, LAB_CHECKS } from '../../web/src/labs/checks';
import { labsFromFolders, type LabDefinition } from '../../web/src/labs/define-lab';
import { renderInstructions } from '../../web/src/labs/page/markdown';
import { loadProgress, progressOf, saveProgress } from '../../web/src/labs/progress';
import { readSubmission } from '../../web/src/labs/submission';
import { solution, testedLabs } from '../labs/submissions';
import { writeCodeFile } from '../../web/src/panel/code-file';
import { root } from './module';

describe('comparisons', () => {
  it('finds the worst element beyond the tolerance, NaN worst of all', () => {
    const m = compareNumbers([1, 2, 3, 4], [1, 2.5, NaN, 4.00001], 1e-3);
    expect(m).toMatchObject({ count: 4, beyond: 2, index: 2 });
    expect(Number.isNaN(m.worst)).toBe(true);
    const ok = compareNumbers([1, 2], [1.00001, 2], 1e-3);
    expect(ok.beyond).toBe(0);
    expect(numbersFinding('x', ok, 1e-3, String).pass).toBe(true);
  });

  it('says which element, both values and the tolerance when it fails', () => {
    const f = numbersFinding('the corners', compareNumbers([0, 5], [0, 4], 1e-4), 1e-4, (i) => `vertex ${i}`);
    expect(f.pass).toBe(false);
    expect(f.detail).toBe(
      "1 of 2 numbers differ; the worst is vertex 1: yours 5, the reference's 4 (difference 1, allowed 1.0e-4)",
    );
  });

  it('marks the pixels that differ in a picture', () => {
    const a = new Uint8ClampedArray(4 * 4).fill(255),
      b = a.slice();
    b[4] = 0;
    const f = pictureFinding('p', 2, 2, a, b);
    expect(f.pass).toBe(false);
    expect(f.picture!.differing).toBe(1);
    expect([...f.picture!.diff.slice(4, 8)]).toEqual([255, 0, 0, 255]);
  });

  it('draws the same inputs from the same seed', () => {
    const a = seeded(7),
      b = seeded(7);
    const xs = Array.from({ length: 5 }, a);
    expect(Array.from({ length: 5 }, b)).toEqual(xs);
    expect(new Set(xs).size).toBe(5);
    for (const x of xs) expect(x >= 0 && x < 1).toBe(true);
  });

  it('poses a moving object the same way at the same time', () => {
    const m = {
      translate: [1, 0, 0] as [number, number, number],
      spin: [0, 90, 0] as [number, number, number],
      pulse: { amount: 0.5, period: 2 },
    };
    expect(poseAt(m, 0.5)).toEqual({
      scale: [1.5, 1.5, 1.5],
      rotate: [0, 45, 0],
      translate: [1, 0, 0],
      worldRotate: [0, 0, 0],
      worldTranslate: [0, 0, 0],
    });
  });
});

describe('the registry', () => {
  const folders = fs
    .readdirSync(path.join(root, 'web/src/labs'), { withFileTypes: true })
    .filter((d) => d.isDirectory() && /^\d\d-/.test(d.name))
    .map((d) => d.name)
    .sort();

  it('lists exactly the lab folders there are, each keyed by its folder name, in order', () => {
    expect(folders.length).toBeGreaterThan(0);
    expect(LABS.map((lab) => lab.key)).toEqual(folders);
    expect(BUILT.map((lab) => lab.key)).toEqual(folders);
    expect(LABS.map((lab) => lab.number)).toEqual(folders.map((f) => Number(f.slice(0, 2))));
    expect([...LAB_CHECKS.keys()]).toEqual(LABS.map((lab) => lab.number));
  });

  it('has test material in tests/labs/NN/ for every lab', () => {
    expect(testedLabs()).toEqual(LABS.map((lab) => lab.number));
  });

  const definition: LabDefinition = {
    number: 7,
    title: 'Z-buffer',
    summary: 'the depth test',
    stages: ['raster'],
    checks: [],
    scene: { shape: 'cube', objects: [] },
    view: {},
  };
  const refusal = (modules: Record<string, { default?: LabDefinition }>) => () => labsFromFolders(modules);

  it('refuses a definition its folder contradicts, naming the folder', () => {
    expect(refusal({ './08-z-buffer/lab.ts': { default: definition } })).toThrow(
      'web/src/labs/08-z-buffer/lab.ts says number: 7, but its folder is numbered 08',
    );
    expect(refusal({ './07-z-buffer/lab.ts': { default: { ...definition, stages: ['pixels'] as never } } })).toThrow(
      "web/src/labs/07-z-buffer/lab.ts names stages 'pixels'; the stages are object, world, view, screen, raster",
    );
    expect(refusal({ './07-z-buffer/lab.ts': {} })).toThrow('web/src/labs/07-z-buffer/lab.ts has no default export');
    expect(refusal({ './7-z-buffer/lab.ts': { default: definition } })).toThrow(
      "web/src/labs/7-z-buffer: a lab's folder is named NN-name",
    );
    expect(
      refusal({ './07-z-buffer/lab.ts': { default: definition }, './07-depth/lab.ts': { default: definition } }),
    ).toThrow('web/src/labs/07-depth: lab 7 is also web/src/labs/07-z-buffer');
  });
});

describe('the lab texts', () => {
  for (const lab of BUILT) {
    it(`lab ${lab.number}: every formula typesets and every figure is in its folder`, () => {
      const folder = path.join(root, 'web/src/labs', lab.key);
      const html = renderInstructions(lab.instructions, (name) =>
        fs.existsSync(path.join(folder, 'figures', name)) ? `found/${name}` : undefined,
      );
      expect(html).toContain('class="katex"');
      expect(html).not.toContain('katex-error');
      expect(html).not.toMatch(/\$[^<]*\$/); // no math left untypeset
      const images = [...html.matchAll(/<img src="([^"]+)"/g)].map((m) => m[1]);
      expect(images.length).toBeGreaterThan(0);
      for (const src of images) expect(src).toMatch(/^found\//);
      // The text names every check the lab has (as far as its first comma or colon).
      const text = html.replace(/&#39;/g, "'").replace(/\s+/g, ' ').toLowerCase();
      for (const c of lab.checks) expect(text, c.title).toContain(c.title.split(/[,:]/)[0].toLowerCase());
    });
  }
});

describe('submissions', () => {
  const lab = { stages: ['object'], key: '01-transformations' };

  it("reads a single stage file as the lab's stage, with the starter helpers", () => {
    const s = readSubmission('export default function object(frame) {}\n', lab);
    expect(s.ok && s.code.stages.object).toMatch(/export default/);
    expect(s.ok && s.code.helpers).toMatch(/export function transformPoint/);
  });

  it('reads an exported code file, its helpers too', () => {
    const file = writeCodeFile('01-transformations', {
      object: 'export default () => {};',
      helpers: 'export const x = 1;',
    });
    expect(readSubmission(file, lab)).toEqual({
      ok: true,
      code: { stages: { object: 'export default () => {};' }, helpers: 'export const x = 1;' },
      notes: [],
    });
  });

  it('says what is missing when the file has no stage of the lab, and what it holds', () => {
    const file = writeCodeFile('01-transformations', { raster: 'export default () => {};' });
    expect(readSubmission(file, lab)).toEqual({
      ok: false,
      error: 'the file has no object stage, which lab 01-transformations checks; it holds the raster stage',
    });
    const fromLab7 = writeCodeFile('07-z-buffer', {
      raster: 'export default () => {};',
      helpers: 'export const x = 1;',
    });
    expect(readSubmission(fromLab7, lab)).toEqual({
      ok: false,
      error:
        'the file has no object stage, which lab 01-transformations checks; it holds the raster stage (The file was saved from lab "07-z-buffer"; its code goes into this lab ("01-transformations"))',
    });
  });

  it('tells a stage file of another lab which stage it exports and which the lab checks', () => {
    expect(readSubmission(solution(7), lab)).toEqual({
      ok: false,
      error:
        'the file exports a raster stage (export default function raster), and lab 01-transformations checks the object stage: is it the file of another lab?',
    });
    // A default export named otherwise is the lab's stage, whatever its name.
    expect(readSubmission('export default function transform(frame) {}\n', lab).ok).toBe(true);
    expect(readSubmission(solution(1), lab).ok).toBe(true);
  });
});

describe('progress', () => {
  it('is saved per lab and read back; a broken record reads as none', () => {
    const store = new Map<string, string>();
    const kv = {
      getItem: (k: string) => store.get(k) ?? null,
      setItem: (k: string, v: string) => void store.set(k, v),
      removeItem: (k: string) => void store.delete(k),
    };
    const results = [
      { id: 'a', pass: true },
      { id: 'b', pass: false },
    ].map((r) => ({ ...r, title: r.id, compared: '', detail: '', numbers: {} }));
    saveProgress(kv, '01-transformations', progressOf(results, new Date('2026-01-01T00:00:00Z')));
    expect(loadProgress(kv, '01-transformations')).toEqual({
      checks: { a: true, b: false },
      passed: 1,
      total: 2,
      at: '2026-01-01T00:00:00.000Z',
    });
    store.set('easel.progress.03-world-space', '{not json');
    expect(loadProgress(kv, '03-world-space')).toBeNull();
  });
});
