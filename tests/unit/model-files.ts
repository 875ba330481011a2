// The model files as the site serves them: web/public/models/, listed in its
// index.json by models/fetch.mjs. A test that needs a model asks for it by name and
// fails with that name when the model is not there, never with a TypeError.
import fs from 'node:fs';
import path from 'node:path';

import { root } from './module';

export const modelsDir = path.join(root, 'web/public/models');

export interface ModelEntry {
  name: string;
  url: string;
  triangles: number;
  vertices?: number;
  texture?: string;
  source: string;
}

const indexPath = path.join(modelsDir, 'index.json');

/** The models index.json lists, or none when the models script has not run. */
export function modelIndex(): ModelEntry[] {
  return fs.existsSync(indexPath) ? JSON.parse(fs.readFileSync(indexPath, 'utf8')) : [];
}

/** The models the offline machine may lack: they come from the npm registry. */
export const FETCHED_MODELS = ['dragon', 'dragon-202k', 'dragon-48k', 'dragon-11k'];

export function hasModel(name: string): boolean {
  return modelIndex().some((e) => e.name === name);
}

/** The index entry of `name`; throws, naming it, when it is missing. */
export function modelEntry(name: string): ModelEntry {
  const entry = modelIndex().find((e) => e.name === name);
  if (!entry) throw new Error(`model '${name}' is missing from web/public/models/index.json: run npm run models`);
  return entry;
}

/** The served file of `name` (or of its texture), as the site serves it. */
export function modelPath(name: string, part: 'mesh' | 'texture' = 'mesh'): string {
  const entry = modelEntry(name);
  const url = part === 'mesh' ? entry.url : entry.texture;
  if (!url) throw new Error(`model '${name}' has no texture in web/public/models/index.json`);
  return path.join(modelsDir, '..', url);
}

export function modelBytes(name: string, part: 'mesh' | 'texture' = 'mesh'): Uint8Array {
  return new Uint8Array(fs.readFileSync(modelPath(name, part)));
}
