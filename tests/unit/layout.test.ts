// The layout says where code runs (docs/design.md, Layout): web/src/engine/ holds
// what both threads share, engine/worker/ the render and check threads' side,
// engine/page/ the main thread's, engine/baselines/ the page's other renderers
// (run in the render thread). This test reads every import and fails on one that
// runs the wrong way:
// - nothing in engine/ imports from ui/, panel/ or labs/ (the engine is the floor);
// - page code and worker code import each other's values never (types are erased,
//   and may cross).
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { root } from './module';

const src = path.join(root, 'web/src');

function sources(dir: string): string[] {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) return sources(p);
    return /\.(ts|js)$/.test(e.name) && !e.name.endsWith('.d.ts') ? [p] : [];
  });
}

interface Import {
  from: string;
  to: string;
  typeOnly: boolean;
}

/** Every relative import of a file, resolved to a path under web/src. */
function importsOf(file: string): Import[] {
  const text = fs.readFileSync(file, 'utf8');
  const found: Import[] = [];
  const pattern =
    /^\s*(import|export)\s+(type\s+)?([^'";]*?)\s*from\s*'(\.[^']+)'|import\(\s*'(\.[^']+)'\s*\)|new URL\(\s*'(\.[^']+)',\s*import\.meta\.url/gm;
  for (const m of text.matchAll(pattern)) {
    const spec = m[4] ?? m[5] ?? m[6];
    const names = m[3] ?? '';
    const allTypes =
      !!m[2] ||
      (/^\{[^}]*\}$/.test(names.trim()) &&
        names
          .replace(/[{}\s]/g, '')
          .split(',')
          .filter(Boolean)
          .every((n) => n.startsWith('type')));
    found.push({
      from: path.relative(src, file),
      to: path.relative(src, path.resolve(path.dirname(file), spec)),
      typeOnly: m[4] !== undefined && allTypes,
    });
  }
  return found;
}

const all = sources(src).flatMap(importsOf);
const under = (p: string, dir: string) => p === dir || p.startsWith(`${dir}/`);

describe('the layout', () => {
  it('reads the imports of every source file', () => {
    expect(all.length).toBeGreaterThan(300);
    expect(all.some((i) => i.from === 'engine/page/renderer.ts' && i.to.startsWith('engine/worker/worker'))).toBe(true);
  });

  it('has the engine import nothing from ui, panel or labs', () => {
    const upward = all.filter((i) => under(i.from, 'engine') && !under(i.to, 'engine'));
    expect(upward.map((i) => `${i.from} imports ${i.to}`)).toEqual([]);
  });

  it("has page code and worker code import none of each other's values", () => {
    const worker = (p: string) => under(p, 'engine/worker') || under(p, 'engine/baselines');
    const page = (p: string) => under(p, 'engine/page');
    // The page starts the render thread by its module's address: a URL, not an import.
    const crossing = all.filter(
      (i) =>
        !i.typeOnly &&
        ((page(i.from) && worker(i.to) && !i.to.endsWith('worker/worker.ts')) || (worker(i.from) && page(i.to))),
    );
    expect(crossing.map((i) => `${i.from} imports ${i.to}`)).toEqual([]);
  });
});
