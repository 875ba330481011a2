// The model manifest against DESIGN.md, against the files that models/fetch.mjs put in
// web/public/models/, and against what the real loaders (the WebAssembly module) read.
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { beforeAll, describe, expect, test } from 'vitest';

import { type EaselModule, loadModelBytes, loadModule, loadShape, root } from './module';

interface Source {
  path?: string;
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
interface IndexEntry {
  name: string;
  url: string;
  triangles: number;
  vertices?: number;
  texture?: string;
  source: string;
}

// The model names of DESIGN.md ("The automation surface").
const designNames = [
  'tetrahedron', 'cube', 'cylinder', 'cone', 'sphere', 'torus', 'teapot',
  'bunny', 'spot', 'dragon', 'dragon-202k', 'dragon-48k', 'dragon-11k',
];

const manifest = JSON.parse(fs.readFileSync(path.join(root, 'models/manifest.json'), 'utf8'));
const models: ManifestModel[] = manifest.models;
const byName = new Map(models.map((m) => [m.name, m]));
const publicDir = path.join(root, 'web/public');
const indexPath = path.join(publicDir, 'models/index.json');
const index: IndexEntry[] = fs.existsSync(indexPath) ? JSON.parse(fs.readFileSync(indexPath, 'utf8')) : [];
const resolveSource = (p: string) => (path.isAbsolute(p) ? p : path.resolve(root, p));
const sha256 = (file: string) => crypto.createHash('sha256').update(fs.readFileSync(file)).digest('hex');

describe('manifest', () => {
  test('names every model of DESIGN.md, once', () => {
    expect(models.map((m) => m.name).sort()).toEqual([...designNames].sort());
    expect(byName.size).toBe(models.length);
  });

  test('agrees with the model names in DESIGN.md, where it is present', () => {
    const design = path.resolve(root, '../shared/DESIGN.md');
    if (!fs.existsSync(design)) return;
    const text = fs.readFileSync(design, 'utf8');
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
        expect(Boolean(s.path) !== Boolean(s.npm), `${m.name}: path or npm`).toBe(true);
        if (s.npm) expect(manifest.packages?.[s.npm]?.integrity, s.npm).toMatch(/^sha512-/);
      }
      for (const s of m.sources!) expect(Number.isInteger(s.triangles), m.name).toBe(true);
    }
  });

  test('records the paper\'s triangle counts', () => {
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
  test('index.json exists and lists only file models of the manifest', () => {
    expect(fs.existsSync(indexPath), 'run node models/fetch.mjs').toBe(true);
    for (const e of index) {
      const m = byName.get(e.name);
      expect(m?.file, e.name).toBeDefined();
      expect(e.url).toBe(`models/${m!.file}`);
    }
  });

  test('lists every model whose local source is here', () => {
    for (const m of models) {
      const local = m.sources?.find((s) => s.path && fs.existsSync(resolveSource(s.path)));
      if (local) expect(index.map((e) => e.name), m.name).toContain(m.name);
    }
  });

  test.each(index.map((e) => [e.name, e] as const))('%s: files exist and match the manifest', (_, e) => {
    const m = byName.get(e.name)!;
    const file = path.join(publicDir, e.url);
    expect(fs.existsSync(file), file).toBe(true);
    const sum = sha256(file);
    const src = m.sources!.find((s) => s.sha256 === sum);
    expect(src, `${e.url}: sha256 ${sum} is none of the manifest's`).toBeDefined();
    expect(e.triangles).toBe(src!.triangles);
    if (m.texture) {
      expect(e.texture).toBe(`models/${m.texture.file}`);
      const tsum = sha256(path.join(publicDir, e.texture!));
      expect(m.texture.sources.map((s) => s.sha256)).toContain(tsum);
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

  test.each(index.map((e) => [e.name, e] as const))(
    '%s (file)',
    (_, e) => {
      const bytes = new Uint8Array(fs.readFileSync(path.join(publicDir, e.url)));
      const mesh = loadModelBytes(m, bytes);
      if ('error' in mesh) throw new Error(`${e.url}: ${mesh.error}`);
      expect(mesh.triangles).toBe(e.triangles);
      expect(mesh.indices.length).toBe(e.triangles * 3);
    },
    180_000,
  );
});
