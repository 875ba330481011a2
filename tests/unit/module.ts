// Loads the real WebAssembly module (the browser build) in Node, as the tests use it.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import type { EaselModule } from '../../web/src/engine/easel-module';

const here = path.dirname(fileURLToPath(import.meta.url));
export const root = path.resolve(here, '../..');
export const wasmDir = path.join(root, 'web/public/wasm');

export type { EaselModule };

export async function loadModule(): Promise<EaselModule> {
  const { default: factory } = await import(path.join(wasmDir, 'easel.mjs'));
  return factory({ wasmBinary: fs.readFileSync(path.join(wasmDir, 'easel.wasm')) });
}

/** Copies bytes into the module's heap, calls fn(ptr, size), frees them. */
export function withBytes<T>(m: EaselModule, bytes: Uint8Array, fn: (ptr: number, size: number) => T): T {
  const ptr = m._malloc(Math.max(bytes.length, 1));
  m.HEAPU8.set(bytes, ptr);
  try {
    return fn(ptr, bytes.length);
  } finally {
    m._free(ptr);
  }
}

export function withString<T>(m: EaselModule, s: string, fn: (ptr: number) => T): T {
  const n = m.lengthBytesUTF8(s) + 1;
  const ptr = m._malloc(n);
  m.stringToUTF8(s, ptr, n);
  try {
    return fn(ptr);
  } finally {
    m._free(ptr);
  }
}

export function lastError(m: EaselModule): string {
  return m.UTF8ToString(m._easel_last_error());
}

export interface MeshView {
  vertices: number;
  triangles: number;
  positions: Float32Array;
  normals: Float32Array | null;
  colors: Float32Array | null;
  uvs: Float32Array | null;
  indices: Uint32Array;
}

/** Copies out the scene's first mesh (views would detach when memory grows). */
export function currentMesh(m: EaselModule): MeshView {
  const v = m._easel_mesh_vertex_count();
  const t = m._easel_mesh_triangle_count();
  const f32 = (ptr: number, n: number) => (ptr ? new Float32Array(m.HEAPF32.buffer, ptr, n).slice() : null);
  return {
    vertices: v,
    triangles: t,
    positions: f32(m._easel_mesh_positions(), v * 3)!,
    normals: f32(m._easel_mesh_normals(), v * 3),
    colors: f32(m._easel_mesh_colors(), v * 3),
    uvs: f32(m._easel_mesh_uvs(), v * 2),
    indices: new Uint32Array(m.HEAPU32.buffer, m._easel_mesh_indices(), t * 3).slice(),
  };
}

export function loadShape(m: EaselModule, name: string, tessellation = 0): MeshView {
  const rc = withString(m, name, (p) => m._easel_load_shape(p, tessellation));
  if (rc !== 0) throw new Error(lastError(m));
  return currentMesh(m);
}

/** Loads model bytes; returns the mesh, or the loader's error message. */
export function loadModelBytes(m: EaselModule, bytes: Uint8Array): MeshView | { error: string } {
  const rc = withBytes(m, bytes, (p, n) => m._easel_load_model(p, n));
  return rc === 0 ? currentMesh(m) : { error: lastError(m) };
}
