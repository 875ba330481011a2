// The model manifest against docs/design.md, against the files that models/fetch.mjs
// put in web/public/models/, and against what the real loaders (the WebAssembly
// module) read. Every file model of the manifest is a test of its own: a model
// missing from the index fails by name (the dragons, fetched from the npm registry,
// are the one allowed skip), so no suite shrinks when a model is absent.
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { beforeAll, describe, expect, test } from 'vitest';

import { FETCHED_MODELS, hasModel, modelEntry, modelIndex, modelPath, modelsDir } from './model-files';
import { type EaselModule, loadModelBytes, loadModule, loadShape, root } from './module';

interface Source {
  repo?: string;
  npm?: string;
  entry?: string;
  sha256: string;
  triangles?: number;
  vertices?: number;
}
interface ManifestModel {
  name: string;
  source?: 'generated';
  tessellation?: number;
  triangles?: number | null;
  file?: string;
  sources?: Source[];
  texture?: { file: string; sources: Source[] };
}

// The model names of docs/design.md ("The automation surface").
const designNames = [
  'tetrahedron',
  'cube',
  'cylinder',
  'cone',
  'sphere',
  'torus',
  'teapot',
  'bunny',
  'spot',
  'dragon',
  'dragon-202k',
  'dragon-48k',
  'dragon-11k',
];

const manifest = JSON.parse(fs.readFileSync(path.join(root, 'models/manifest.json'), 'utf8'));
const models: ManifestModel[] = manifest.models;
const byName = new Map(models.map((m) => [m.name, m]));
const fileModels = models.filter((m) => m.sources);
const sha256 = (file: string) => crypto.createHash('sha256').update(fs.readFileSync(file)).digest('hex');
/** A test per file model; only one fetched from the npm registry may be skipped when absent. */
const perFileModel = (title: string, fn: (m: ManifestModel) => void, timeout?: number) => {
  for (const m of fileModels) {
    const skip = !hasModel(m.name) && FETCHED_MODELS.includes(m.name);
    test.skipIf(skip)(`${m.name}: ${title}`, () => fn(m), timeout);
  }
};

describe('manifest', () => {
  test('names every model of docs/design.md, once', () => {
    expect(models.map((m) => m.name).sort()).toEqual([...designNames].sort());
    expect(byName.size).toBe(models.length);
  });

  test('agrees with the model names in docs/design.md', () => {
    const text = fs.readFileSync(path.join(root, 'docs/design.md'), 'utf8');
    const line = /Model names:([\s\S]*?)Stream names:/.exec(text)?.[1] ?? '';
    const named = [...line.matchAll(/`([a-z0-9-]+)`/g)].map((m) => m[1]);
    expect(named.length).toBeGreaterThan(0);
    for (const name of named) expect(byName.has(name), name).toBe(true);
  });

  test('every file model has a file name and checked sources', () => {
    for (const m of models) {
      if (m.source === 'generated') {
        expect(m.sources, m.name).toBeUndefined();
        continue;
      }
      expect(m.file, m.name).toMatch(/^[a-z0-9-]+\.(obj|ply)(\.gz)?$/);
      expect(m.sources!.length, m.name).toBeGreaterThan(0);
      for (const s of [...m.sources!, ...(m.texture?.sources ?? [])]) {
        expect(s.sha256, m.name).toMatch(/^[0-9a-f]{64}$/);
        expect(Boolean(s.repo) !== Boolean(s.npm), `${m.name}: repo or npm`).toBe(true);
        if (s.repo) expect(sha256(path.join(root, s.repo)), `${s.repo} as committed`).toBe(s.sha256);
        if (s.npm) expect(manifest.packages?.[s.npm]?.integrity, s.npm).toMatch(/^sha512-/);
      }
      for (const s of m.sources!) expect(Number.isInteger(s.triangles), m.name).toBe(true);
    }
  });

  test('keeps every model the offline machine cannot fetch in the repository', () => {
    for (const m of fileModels) {
      if (FETCHED_MODELS.includes(m.name))
        expect(
          m.sources!.every((s) => s.npm),
          m.name,
        ).toBe(true);
      else
        expect(
          m.sources!.every((s) => s.repo),
          m.name,
        ).toBe(true);
    }
  });

  test("records the paper's triangle counts", () => {
    expect(byName.get('teapot')!.triangles).toBe(2256);
    expect(byName.get('bunny')!.sources![0].triangles).toBe(69451);
    expect(byName.get('spot')!.sources![0].triangles).toBe(5856);
    expect(byName.get('dragon')!.sources![0].triangles).toBe(871414);
    expect(byName.get('dragon-202k')!.sources![0].triangles).toBe(202520);
    expect(byName.get('dragon-48k')!.sources![0].triangles).toBe(47794);
    expect(byName.get('dragon-11k')!.sources![0].triangles).toBe(11102);
  });
});

describe('web/public/models', () => {
  test('index.json lists only file models of the manifest', () => {
    const index = modelIndex();
    expect(index.length, 'web/public/models/index.json is missing or empty: run npm run models').toBeGreaterThan(0);
    for (const e of index) {
      const m = byName.get(e.name);
      expect(m?.file, e.name).toBeDefined();
      expect(e.url).toBe(`models/${m!.file}`);
    }
  });

  test('holds nothing but the listed files and the index', () => {
    const listed = modelIndex()
      .flatMap((e) => [e.url, e.texture])
      .filter(Boolean)
      .map((u) => path.basename(u!));
    expect(fs.readdirSync(modelsDir).sort()).toEqual(['index.json', ...listed].sort());
  });

  perFileModel('its files are served and match the manifest', (m) => {
    const e = modelEntry(m.name);
    const sum = sha256(modelPath(m.name));
    const src = m.sources!.find((s) => s.sha256 === sum);
    expect(src, `${e.url}: sha256 ${sum} is none of the manifest's`).toBeDefined();
    expect(e.triangles).toBe(src!.triangles);
    if (m.texture) {
      expect(e.texture).toBe(`models/${m.texture.file}`);
      expect(m.texture.sources.map((s) => s.sha256)).toContain(sha256(modelPath(m.name, 'texture')));
    }
  });
});

describe('triangle counts agree with the loaders', () => {
  let m: EaselModule;
  beforeAll(async () => {
    m = await loadModule();
  });

  const generated = models.filter((g) => g.source === 'generated');
  test.each(generated.map((g) => [g.name, g] as const))('%s (generated)', (_, g) => {
    const mesh = loadShape(m, g.name, g.tessellation ?? 0);
    expect(mesh.triangles).toBeGreaterThan(0);
    if (g.triangles != null) expect(mesh.triangles).toBe(g.triangles);
  });

  perFileModel(
    'the loaders read its triangle count',
    (g) => {
      const e = modelEntry(g.name);
      const mesh = loadModelBytes(m, new Uint8Array(fs.readFileSync(modelPath(g.name))));
      if ('error' in mesh) throw new Error(`${e.url}: ${mesh.error}`);
      expect(mesh.triangles).toBe(e.triangles);
      expect(mesh.indices.length).toBe(e.triangles * 3);
    },
    180_000,
  );
});
