// models/fetch.mjs run for real on a copy of models/ in a temporary folder: a
// repository file that is truncated or altered stops it with the file's name and
// both checksums, and web/public/models/ keeps no half-written or unchecked file.
import { spawnSync } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { afterEach, beforeEach, describe, expect, test } from 'vitest';

import { root } from './module';

const sha256 = (bytes: Buffer) => crypto.createHash('sha256').update(bytes).digest('hex');

let tree = '';
const served = () => path.join(tree, 'web/public/models');
const fetchModels = () => spawnSync(process.execPath, [path.join(tree, 'models/fetch.mjs')], { encoding: 'utf8' });

/** A tree holding the fetch script and Spot only (no npm package: nothing to download). */
beforeEach(() => {
  tree = fs.mkdtempSync(path.join(os.tmpdir(), 'easel-models-'));
  fs.mkdirSync(path.join(tree, 'models'));
  fs.copyFileSync(path.join(root, 'models/fetch.mjs'), path.join(tree, 'models/fetch.mjs'));
  for (const f of ['spot.obj', 'spot_texture.png'])
    fs.copyFileSync(path.join(root, 'models', f), path.join(tree, 'models', f));
  const manifest = JSON.parse(fs.readFileSync(path.join(root, 'models/manifest.json'), 'utf8'));
  manifest.models = manifest.models.filter((m: { name: string }) => m.name === 'spot');
  fs.writeFileSync(path.join(tree, 'models/manifest.json'), JSON.stringify(manifest));
});

afterEach(() => fs.rmSync(tree, { recursive: true, force: true }));

describe('models/fetch.mjs', () => {
  test('places Spot and its texture, then finds them in place', () => {
    const first = fetchModels();
    expect(first.status, first.stderr).toBe(0);
    expect(fs.readdirSync(served()).sort()).toEqual(['index.json', 'spot.obj', 'spot_texture.png']);
    const index = JSON.parse(fs.readFileSync(path.join(served(), 'index.json'), 'utf8'));
    expect(index).toEqual([expect.objectContaining({ name: 'spot', url: 'models/spot.obj', triangles: 5856 })]);
    const again = fetchModels();
    expect(again.stdout).toMatch(/1 file models, cached/);
  });

  test('stops on a truncated file, naming it and both checksums, and places nothing', () => {
    const file = path.join(tree, 'models/spot.obj');
    const whole = fs.readFileSync(file);
    const cut = whole.subarray(0, whole.length >> 1);
    fs.writeFileSync(file, cut);
    const r = fetchModels();
    expect(r.status).toBe(1);
    expect(r.stderr).toContain('models/spot.obj');
    expect(r.stderr).toContain(`expected sha256 ${sha256(whole)}`);
    expect(r.stderr).toContain(`actual ${sha256(cut)}`);
    expect(fs.readdirSync(served())).toEqual([]);
  });

  test('replaces nothing already served when a file is altered, and leaves no temporary file', () => {
    expect(fetchModels().status).toBe(0);
    const before = fs.readFileSync(path.join(served(), 'spot.obj'));
    const texture = path.join(tree, 'models/spot_texture.png');
    const altered = Buffer.from(fs.readFileSync(texture));
    altered[100] ^= 0xff;
    fs.writeFileSync(texture, altered);
    const r = fetchModels();
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(/models\/spot_texture\.png: expected sha256 [0-9a-f]{64}, actual [0-9a-f]{64}/);
    expect(fs.readFileSync(path.join(served(), 'spot.obj')).equals(before)).toBe(true);
    expect(fs.readdirSync(served()).filter((f) => f.includes('.tmp-'))).toEqual([]);
  });

  test('refuses a source outside the repository', () => {
    const manifest = JSON.parse(fs.readFileSync(path.join(tree, 'models/manifest.json'), 'utf8'));
    manifest.models[0].sources[0].repo = '../elsewhere/spot.obj';
    fs.writeFileSync(path.join(tree, 'models/manifest.json'), JSON.stringify(manifest));
    const r = fetchModels();
    expect(r.status).toBe(1);
    expect(r.stderr).toContain('../elsewhere/spot.obj is not a path inside the repository');
  });
});
