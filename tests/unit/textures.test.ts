// The procedural textures (checker, bricks, noise), made by the real WebAssembly
// module and read back: RGBA8 with R in the low byte, opaque, the right pattern.
import { beforeAll, describe, expect, it } from 'vitest';
import { lastError, loadModule, withString, type EaselModule } from './module';

interface TextureView {
  width: number;
  height: number;
  texels: Uint32Array; // RGBA8, R in the low byte, row 0 first
}

function makeTexture(m: EaselModule, name: string, size: number): TextureView {
  const rc = withString(m, name, (p) => m._easel_make_texture(p, size));
  if (rc !== 0) throw new Error(lastError(m));
  const width = m._easel_texture_width(),
    height = m._easel_texture_height();
  const texels = new Uint32Array(m.HEAPU32.buffer, m._easel_texture_texels(), width * height).slice();
  return { width, height, texels };
}

const red = (c: number) => c & 0xff;
const green = (c: number) => (c >>> 8) & 0xff;
const blue = (c: number) => (c >>> 16) & 0xff;
const alpha = (c: number) => c >>> 24;
const luminance = (c: number) => (0.2126 * red(c) + 0.7152 * green(c) + 0.0722 * blue(c)) / 255;

let m: EaselModule;
beforeAll(async () => {
  m = await loadModule();
});

describe.each(['checker', 'bricks', 'noise'])('%s', (name) => {
  it('is size x size opaque texels, at any size', () => {
    for (const size of [1, 7, 64, 100]) {
      const t = makeTexture(m, name, size);
      expect([t.width, t.height, t.texels.length]).toEqual([size, size, size * size]);
      expect(t.texels.every((c) => alpha(c) === 255)).toBe(true);
    }
  });

  it('comes out the same every time', () => {
    const a = makeTexture(m, name, 64).texels;
    makeTexture(m, name === 'noise' ? 'checker' : 'noise', 32);
    expect(makeTexture(m, name, 64).texels).toEqual(a);
  });

  it('tiles: the step across the wrap is no bigger than steps inside', () => {
    const t = makeTexture(m, name, 128);
    const step = (a: number, b: number) => Math.abs(luminance(t.texels[a]) - luminance(t.texels[b]));
    let inside = 0,
      across = 0;
    for (let y = 0; y < 128; y++) {
      for (let x = 0; x + 1 < 128; x++) inside = Math.max(inside, step(y * 128 + x, y * 128 + x + 1));
      across = Math.max(across, step(y * 128 + 127, y * 128));
    }
    expect(across).toBeLessThanOrEqual(inside + 1e-9);
  });
});

describe('checker', () => {
  it('has 8 x 8 squares of two distinct colours', () => {
    const t = makeTexture(m, 'checker', 64);
    const a = t.texels[0],
      b = t.texels[8];
    expect(a).not.toBe(b);
    for (let y = 0; y < 64; y++)
      for (let x = 0; x < 64; x++) expect(t.texels[y * 64 + x]).toBe(((x >> 3) + (y >> 3)) & 1 ? b : a);
  });
});

describe('bricks', () => {
  const size = 256;
  const t = () => makeTexture(m, 'bricks', size);

  it('has a mortar joint across the whole texture once per brick row, 8 rows', () => {
    const tex = t();
    const mortar = tex.texels[0]; // the bottom-left corner is a joint
    const fullRows: number[] = [];
    const row = (y: number) => tex.texels.subarray(y * size, (y + 1) * size);
    for (let y = 0; y < size; y++) if (row(y).every((c) => c === mortar)) fullRows.push(y);
    const starts = fullRows.filter((y, k) => k === 0 || fullRows[k - 1] !== y - 1);
    expect(starts).toEqual([0, 32, 64, 96, 128, 160, 192, 224]);
  });

  it('shifts every other row by half a brick', () => {
    const tex = t();
    const mortar = tex.texels[0];
    const joints = (y: number) => {
      const xs: number[] = [];
      const isMortar = (x: number) => tex.texels[y * size + ((x + size) % size)] === mortar;
      for (let x = 0; x < size; x++) if (isMortar(x) && !isMortar(x - 1)) xs.push(x);
      return xs;
    };
    const row0 = joints(16),
      row1 = joints(48); // the middle of the first two brick rows
    expect(row0.length).toBe(4);
    expect(row1.length).toBe(4);
    expect(row1).toEqual(row0.map((x) => (x + size / 8) % size).sort((p, q) => p - q));
  });

  it('has red bricks (R in the low byte)', () => {
    const brick = t().texels[16 * size + 40];
    expect(red(brick)).toBeGreaterThan(blue(brick) + 40);
    expect(red(brick)).toBeGreaterThan(green(brick) + 20);
  });
});

describe('noise', () => {
  const size = 256;

  it('varies: a real spread of values', () => {
    const l = Array.from(makeTexture(m, 'noise', size).texels, luminance);
    const mean = l.reduce((s, x) => s + x, 0) / l.length;
    const sd = Math.sqrt(l.reduce((s, x) => s + (x - mean) ** 2, 0) / l.length);
    expect(sd).toBeGreaterThan(0.08);
    expect(Math.max(...l) - Math.min(...l)).toBeGreaterThan(0.4);
  });

  it('is smooth: neighbours differ far less than random texels do', () => {
    const l = Array.from(makeTexture(m, 'noise', size).texels, luminance);
    let neighbour = 0,
      far = 0;
    for (let y = 0; y < size; y++)
      for (let x = 0; x < size; x++) {
        neighbour += Math.abs(l[y * size + x] - l[y * size + ((x + 1) % size)]);
        far += Math.abs(l[y * size + x] - l[((y + 97) % size) * size + ((x + 131) % size)]);
      }
    expect(neighbour).toBeLessThan(far / 8);
  });

  it('has detail finer than its coarsest lattice (several octaves)', () => {
    // Within one lattice cell, value noise runs monotonically along a row, so one
    // octave of 4 cells turns (rises then falls, or back) at most 4 times a row.
    // Finer octaves add turns: count them, steps that round to zero skipped.
    const t = makeTexture(m, 'noise', size).texels;
    let turns = 0;
    for (const y of [0, 64, 128, 192]) {
      let last = 0;
      for (let x = 0; x < size; x++) {
        const step = luminance(t[y * size + ((x + 1) % size)]) - luminance(t[y * size + x]);
        if (step === 0) continue;
        if (step * last < 0) turns++;
        last = step;
      }
    }
    expect(turns / 4).toBeGreaterThan(16);
  });
});

describe('errors', () => {
  it('an unknown name throws with a message naming it', () => {
    expect(() => makeTexture(m, 'marble', 64)).toThrow(/marble/);
  });

  it.each([0, -1, 4097])('size %i throws', (size) => {
    expect(() => makeTexture(m, 'checker', size)).toThrow(/size/);
  });

  it('a failed call keeps the current texture', () => {
    const before = makeTexture(m, 'bricks', 16);
    expect(() => makeTexture(m, 'nope', 16)).toThrow();
    expect(m._easel_texture_width()).toBe(16);
    const texels = new Uint32Array(m.HEAPU32.buffer, m._easel_texture_texels(), 256).slice();
    expect(texels).toEqual(before.texels);
  });
});
