// Stage bodies a student might write, for the property test (student-property.test.ts):
// fast-check arbitraries for a body (actions on the frame, then an ending), the body
// as the source text of a stage module, and a stand-in frame made of copies of the
// real frame's streams, for the same module to run on, so that the test knows what
// the body wrote without reading it back from the engine.
import fc from 'fast-check';
import type { StageName } from '../../web/src/engine/core';
import type { StageFrame } from '../../web/src/engine/worker/stage-frame';

/** The frame's arrays a body may write into, as StageFrame names them: the streams,
 * the triangle list (read only, by its documentation) and the framebuffer. */
export const FIELDS = [
  'positions',
  'normals',
  'colors',
  'uvs',
  'tangents',
  'faceColors',
  'visible',
  'screenXY',
  'screenZ',
  'screenInvW',
  'drawTris',
  'drawIds',
  'listPositions',
  'listNormals',
  'listColors',
  'listUVs',
  'indices',
  'color',
  'depth',
] as const;
export type Field = (typeof FIELDS)[number];
type Arrays = { [F in Field]: StageFrame[F] };

/** Where a write goes: a fraction of the way into the array, k past its end, or a
 * fixed index (negative, fractional, huge, NaN). */
type Index = { at: number } | { past: number } | { fixed: number };
/** A new count: the current one scaled (shrink below 1, grow above), or fixed junk. */
type Count = { scale: number } | { fixed: number };
// The frame's resizes, and the count each scales (addVertices: of 8 new vertices).
const RESIZES = { setDrawCount: 'drawCount', setVisibleCount: 'visibleCount', addVertices: null } as const;
type Resize = keyof typeof RESIZES;

/** Reorderings of the drawn triangles as a student might write them, and a view of
 * half of them put in the field (which resizes nothing). */
const REORDERS = {
  reverse: 'f.drawTris.reverse();',
  sort: 'f.drawTris.sort();',
  shift: 'f.drawTris.copyWithin(0, 1);',
  'reverse ids': 'f.drawIds.reverse();',
  'narrow the view': 'f.drawTris = f.drawTris.subarray(0, f.drawTris.length >> 1);',
};

export type Action =
  { write: Field; index: Index; value: number } | { resize: Resize; count: Count } | { reorder: keyof typeof REORDERS };

const GAVE_UP = 'the stage gave up';

/** Whether a body's throw came from its ending, not from the frame's methods (which throw Errors). */
export function thrownByEnding(error: unknown): boolean {
  return !(error instanceof Error) || error.message === GAVE_UP;
}

/** How a body ends, the message a throw must be reported with, and how often: an
 * ending that returns lets the contract check judge what the body wrote. */
export const ENDINGS = {
  'falls off the end': { line: '', thrown: null, weight: 4 },
  'returns a number': { line: 'return 42;', thrown: null, weight: 2 },
  'returns a string': { line: "return 'done';", thrown: null, weight: 2 },
  'returns an object': { line: 'return { pixels: f.color };', thrown: null, weight: 2 },
  'returns undefined': { line: 'return undefined;', thrown: null, weight: 2 },
  'returns null': { line: 'return null;', thrown: null, weight: 2 },
  'throws an Error': { line: `throw new Error('${GAVE_UP}');`, thrown: GAVE_UP, weight: 1 },
  'throws a string': { line: `throw '${GAVE_UP}';`, thrown: `uncaught "${GAVE_UP}"`, weight: 1 },
  'throws an object': { line: 'throw { code: 7 };', thrown: 'uncaught [object Object]', weight: 1 },
  'throws an object with no prototype': {
    line: 'throw Object.create(null);',
    thrown: 'uncaught [object Object]',
    weight: 1,
  },
  'returns a resolved promise': { line: 'return Promise.resolve(f);', thrown: null, weight: 1 },
  'returns a rejected promise': { line: "return Promise.reject(new Error('later'));", thrown: null, weight: 1 },
} as const;
export type Ending = keyof typeof ENDINGS;

export interface Body {
  actions: Action[];
  ending: Ending;
}

// Values a careless or hostile stage writes: every float edge case, and integers
// out of the range of every index stream.
const SPECIAL = [NaN, Infinity, -Infinity, 1e300, -1e300, -0, 5e-324, 1e-40, 3.4028235e38, 1e30, 1e-30];
const OUT_OF_RANGE = [-1, -(2 ** 31), 2 ** 31, 2 ** 32, 2 ** 32 + 7, 2 ** 53, 1.5, 0, 1];
const value = fc.oneof(
  fc.constantFrom(...SPECIAL, ...OUT_OF_RANGE),
  fc.double(),
  fc.integer({ min: -(2 ** 33), max: 2 ** 33 }),
  fc.double({ min: -2, max: 2, noNaN: true }),
);
const fraction = fc.double({ min: 0, max: 1, maxExcluded: true, noNaN: true });
const index: fc.Arbitrary<Index> = fc.oneof(
  { weight: 6, arbitrary: fraction.map((at) => ({ at })) },
  fc.integer({ min: 0, max: 3 }).map((past) => ({ past })),
  fc.constantFrom(-1, -7, 1.5, 2 ** 32, 1e300, NaN).map((fixed) => ({ fixed })),
);
const count: fc.Arbitrary<Count> = fc.oneof(
  { weight: 4, arbitrary: fc.double({ min: 0, max: 2, noNaN: true }).map((scale) => ({ scale })) },
  // Past the limit by one: refused before anything is allocated (2 ** 27 itself would take 512 MB).
  fc.constantFrom(-1, 0.5, 1.5, NaN, 2 ** 27 + 1, 2 ** 32 + 1).map((fixed) => ({ fixed })),
);

/** What each stage writes (docs/design.md, The frame's streams): half of a body's
 * writes go there, half anywhere. */
const OWN: Record<StageName, Field[]> = {
  object: ['positions', 'normals'],
  world: ['positions', 'normals', 'tangents'],
  view: ['positions', 'normals', 'tangents', 'colors', 'faceColors', 'visible'],
  screen: ['screenXY', 'screenZ', 'screenInvW', 'drawTris', 'drawIds'],
  raster: ['color', 'depth'],
};

const ending = fc.oneof(
  ...Object.entries(ENDINGS).map(([name, e]) => ({ weight: e.weight, arbitrary: fc.constant(name as Ending) })),
);

/** A body for `stage`: writes anywhere (its own streams half the time), resizes and reorders less often. */
export function body(stage: StageName): fc.Arbitrary<Body> {
  const field = fc.oneof(fc.constantFrom(...OWN[stage]), fc.constantFrom(...FIELDS));
  const action: fc.Arbitrary<Action> = fc.oneof(
    { weight: 8, arbitrary: fc.record({ write: field, index, value }) },
    { weight: 1, arbitrary: fc.record({ resize: fc.constantFrom(...(Object.keys(RESIZES) as Resize[])), count }) },
    {
      weight: 1,
      arbitrary: fc.record({ reorder: fc.constantFrom(...(Object.keys(REORDERS) as (keyof typeof REORDERS)[])) }),
    },
  );
  return fc.record({
    actions: fc.array(action, { maxLength: 6 }),
    ending,
  });
}

function literal(x: number): string {
  return Object.is(x, -0) ? '-0' : String(x);
}

function indexText(field: Field, i: Index): string {
  if ('at' in i) return `Math.floor(${literal(i.at)} * f.${field}.length)`;
  if ('past' in i) return `f.${field}.length + ${i.past}`;
  return literal(i.fixed);
}

function countText(method: Resize, c: Count): string {
  if ('fixed' in c) return literal(c.fixed);
  const current = RESIZES[method];
  return current ? `Math.floor(f.${current} * ${literal(c.scale)})` : `Math.floor(8 * ${literal(c.scale)})`;
}

function actionText(a: Action): string {
  if ('write' in a) return `f.${a.write}[${indexText(a.write, a.index)}] = ${literal(a.value)};`;
  if ('resize' in a) return `f.${a.resize}(${countText(a.resize, a.count)});`;
  return REORDERS[a.reorder];
}

/** The body as a stage module's text: one action a line, then its ending. */
export function sourceOf(b: Body): string {
  const lines = [...b.actions.map(actionText), ENDINGS[b.ending].line].filter((l) => l);
  return `export default function stage(f) {\n${lines.map((l) => `  ${l}\n`).join('')}}\n`;
}

/** Where a body ending in 'throws an Error' makes its Error, line and column from 1,
 * as its stack says. */
export function throwAt(b: Body): { line: number; column: number } {
  return { line: 2 + b.actions.length, column: 3 + ENDINGS['throws an Error'].line.indexOf('new Error') };
}

export type Snapshot = Arrays & { width: number; height: number };

/** The frame's arrays copied as they are now (list and framebuffer too). */
export function snapshot(f: StageFrame): Snapshot {
  const copy = Object.fromEntries(FIELDS.map((name) => [name, f[name]?.slice() ?? null])) as Arrays;
  return { ...copy, width: f.width, height: f.height };
}

const LIMIT = 2 ** 27; // the most elements a stream may be resized to (api.cpp)
type Stream = Float32Array | Uint32Array | Int32Array;

/**
 * The frame a body runs on to say what it wrote: copies of the streams before the
 * stage, resized as the module resizes them (a count is taken as the module's
 * 32-bit parameter takes it; growing keeps what was there and adds zeros; past the
 * limit, it throws and the stream stays as it was). As on the real frame, a field
 * the body assigns is the body's own: the stream behind it is what a resize made
 * last (`streams`), and only a resize puts it back in the field.
 */
export class StandInFrame {
  [key: string]: unknown;
  readonly streams: Record<Field, Stream | null>;
  readonly width: number;
  readonly height: number;

  constructor(before: Snapshot) {
    this.width = before.width;
    this.height = before.height;
    this.streams = Object.fromEntries(FIELDS.map((name) => [name, before[name]?.slice() ?? null])) as Record<
      Field,
      Stream | null
    >;
    for (const name of FIELDS) this[name] = this.streams[name];
  }

  get vertexCount(): number {
    return this.field('positions').length / 3;
  }
  get triangleCount(): number {
    return this.field('indices').length / 3;
  }
  get visibleCount(): number {
    return this.field('visible').length;
  }
  get drawCount(): number {
    return this.field('drawIds').length;
  }

  addVertices(n: number): number {
    const first = this.vertexCount;
    for (const [name, width] of [
      ['positions', 3],
      ['normals', 3],
      ['colors', 3],
      ['uvs', 2],
      ['tangents', 3],
    ] as const)
      if (this.streams[name]!.length > 0 || name === 'positions') this.resize(name, (first + n) * width);
    return first;
  }

  setVisibleCount(n: number): void {
    this.resize('visible', n);
  }

  setDrawCount(n: number): void {
    const v = this.vertexCount;
    this.resize('screenXY', 2 * v);
    this.resize('screenZ', v);
    this.resize('screenInvW', v);
    this.resize('drawTris', 3 * n);
    this.resize('drawIds', n);
  }

  private field(name: Field): Stream {
    return this[name] as Stream;
  }

  private resize(name: Field, n: number): void {
    const count = n >>> 0;
    if (count > LIMIT) throw new Error(`resize: ${count} elements is more than the limit of 2^27`);
    const old = this.streams[name]!;
    const grown = new (old.constructor as new (n: number) => Stream)(count);
    grown.set(old.subarray(0, count));
    this.streams[name] = this[name] = grown;
  }
}
