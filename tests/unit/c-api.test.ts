// The C API is declared once (wasm/src/api.h) and typed once for TypeScript
// (web/src/engine/easel-module.ts): the header, the interface and the built
// module's exports must name the same functions with the same numbers of
// arguments, and every enumeration of the header must number its names as the
// TypeScript lists that turn names into those numbers do.
import fs from 'node:fs';
import path from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { SCENE_PARTS, STAGES } from '../../web/src/engine/core';
import {
  CORE_RASTERS,
  DEBUG_VIEWS,
  LIGHT_KINDS,
  PROJECTIONS,
  DEPTH_MODES,
  SHADINGS,
  TEXTURE_FILTERS,
  TEXTURE_WRAPS,
} from '../../web/src/engine/options';
import { FRAME_STREAM_NUMBERS } from '../../web/src/engine/worker/stage-frame';
import { type EaselModule, loadModule, root } from './module';

const header = fs.readFileSync(path.join(root, 'wasm/src/api.h'), 'utf8');
const typed = fs.readFileSync(path.join(root, 'web/src/engine/easel-module.ts'), 'utf8');

/** The arguments of a parameter list, written on one line or several (with a trailing comma). */
const argumentCount = (params: string) =>
  params.split(',').filter((p) => p.trim() !== '' && p.trim() !== 'void').length;

/** Function name → number of arguments, as the header declares them. */
function headerFunctions(): Map<string, number> {
  return new Map(
    [...header.matchAll(/^[\w\s*]+?\b(easel_\w+)\(([^)]*)\);$/gm)].map((m) => [m[1], argumentCount(m[2])]),
  );
}

/** Enumeration name → its names in number order (without the count), as the header declares them. */
function headerEnums(): Map<string, string[]> {
  return new Map(
    [...header.matchAll(/enum (easel_\w+) \{([^}]*)\}/g)].map((m) => {
      const prefix = `${m[1].toUpperCase()}_`;
      const names = m[2]
        .split(',')
        .map((n) => n.trim())
        .filter(Boolean);
      expect(names.at(-1), `${m[1]} ends in its count`).toBe(`${prefix}COUNT`);
      expect(
        names.every((n) => n.startsWith(prefix) && !n.includes('=')),
        `${m[1]}: every name starts ${prefix} and takes its place's number`,
      ).toBe(true);
      return [m[1], names.slice(0, -1).map((n) => n.slice(prefix.length))];
    }),
  );
}

/** Function name → number of arguments, as the TypeScript interface types them. */
function typedFunctions(): Map<string, number> {
  return new Map([...typed.matchAll(/^ {2}_(easel_\w+)\(([^)]*)\): /gm)].map((m) => [m[1], argumentCount(m[2])]));
}

/**
 * The number of arguments of an export of the module. Emscripten wraps each
 * export in a function of no declared arguments that calls the WebAssembly
 * function (Module["asm"]["h"]) it names; that function's length is its arity.
 */
function arity(m: EaselModule, fn: (...args: unknown[]) => unknown): number {
  const key = /Module\["asm"\]\["([\w$]+)"\]/.exec(fn.toString())?.[1];
  const asm = (m as unknown as { asm: Record<string, (...args: unknown[]) => unknown> }).asm;
  return key ? asm[key].length : fn.length;
}

/** A name as the header spells it (SCREEN_INV_W) and as TypeScript does (screenInvW), alike. */
const same = (name: string) => name.replace(/_/g, '').toLowerCase();

let module: EaselModule;
beforeAll(async () => {
  module = await loadModule();
});

describe('the C API', () => {
  it('is declared in api.h, typed in easel-module.ts and exported by the module, the same functions with the same arguments', () => {
    const declared = headerFunctions(),
      types = typedFunctions();
    const exported = new Map(
      Object.entries(module as unknown as Record<string, unknown>)
        .filter(([k, v]) => k.startsWith('_easel_') && typeof v === 'function')
        .map(([k, v]) => [k.slice(1), arity(module, v as (...args: unknown[]) => unknown)]),
    );
    console.log(`C API: ${declared.size} functions declared, ${types.size} typed, ${exported.size} exported`);
    expect(declared.size).toBeGreaterThan(80);
    expect([...types.keys()].sort()).toEqual([...declared.keys()].sort());
    expect([...exported.keys()].sort()).toEqual([...declared.keys()].sort());
    for (const [name, count] of declared) {
      expect(types.get(name), `${name}: arguments typed`).toBe(count);
      expect(exported.get(name), `${name}: arguments exported`).toBe(count);
    }
  });

  it('numbers every enumeration as the TypeScript lists do', () => {
    const lists: Record<string, readonly string[]> = {
      easel_stage: STAGES,
      easel_shading: SHADINGS,
      easel_raster: CORE_RASTERS,
      easel_debug: DEBUG_VIEWS,
      easel_projection: PROJECTIONS,
      easel_depth: DEPTH_MODES,
      easel_filter: TEXTURE_FILTERS,
      easel_wrap: TEXTURE_WRAPS,
      easel_light_kind: LIGHT_KINDS,
      easel_scene_part: SCENE_PARTS,
      easel_stream: Object.entries(FRAME_STREAM_NUMBERS)
        .sort((a, b) => a[1] - b[1])
        .map(([name]) => name),
    };
    const enums = headerEnums();
    expect([...enums.keys()].sort()).toEqual(Object.keys(lists).sort());
    for (const [name, list] of Object.entries(lists)) expect(enums.get(name)!.map(same), name).toEqual(list.map(same));
    // Stream numbers are their places: none missing, none twice.
    expect(Object.values(FRAME_STREAM_NUMBERS).sort((a, b) => a - b)).toEqual(
      Object.keys(FRAME_STREAM_NUMBERS).map((_, i) => i),
    );
  });
});
