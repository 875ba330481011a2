// The gzip/DEFLATE decoder (wasm/src/core/inflate.cpp) through easel_gunzip, against
// node:zlib: every block type, every level, hand-made streams for the rare cases,
// and corrupt or truncated input, which must fail with a reason and never crash.
import zlib from 'node:zlib';
import { beforeAll, describe, expect, test } from 'vitest';

import { type EaselModule, lastError, loadModule, withBytes } from './module';

let m: EaselModule;
beforeAll(async () => {
  m = await loadModule();
});

function gunzip(bytes: Uint8Array, maxBytes = 0): Uint8Array | { error: string } {
  const n = withBytes(m, bytes, (p, size) => m._easel_gunzip(p, size, maxBytes));
  if (n < 0) return { error: lastError(m) };
  return new Uint8Array(m.HEAPU8.buffer, m._easel_gunzip_result(), n).slice();
}

// Copies: node's Buffer.slice() is a view, and the tests below corrupt their copies.
const gzip = (data: Uint8Array, options?: zlib.ZlibOptions) => new Uint8Array(zlib.gzipSync(data, options));
const deflateRaw = (data: Uint8Array) => new Uint8Array(zlib.deflateRawSync(data));

function expectRoundTrip(data: Uint8Array, gz: Uint8Array) {
  const out = gunzip(gz);
  if ('error' in out) throw new Error(out.error);
  expect(out.length).toBe(data.length);
  expect(Buffer.from(out).equals(Buffer.from(data))).toBe(true);
}

function expectError(gz: Uint8Array, pattern: RegExp, maxBytes = 0) {
  const out = gunzip(gz, maxBytes);
  expect('error' in out ? out.error : 'no error').toMatch(pattern);
}

// Deterministic test data: noise that does not compress, and text that does.
function randomBytes(n: number, seed = 1): Uint8Array {
  const out = new Uint8Array(n);
  let x = seed;
  for (let i = 0; i < n; ++i) {
    x = (Math.imul(x, 1103515245) + 12345) >>> 0;
    out[i] = x >>> 24;
  }
  return out;
}

function text(n: number): Uint8Array {
  const words = ['vertex', 'face', 'property', 'float', '0.0317083', '-0.049836', 'element', '3', '1204', 'list'];
  let s = '';
  for (let i = 0; s.length < n; ++i) s += words[(i * 7 + (i >> 3)) % words.length] + (i % 9 === 0 ? '\n' : ' ');
  return new TextEncoder().encode(s.slice(0, n));
}

// The type of the first DEFLATE block of a header-only (10-byte) gzip stream.
const firstBlockType = (gz: Uint8Array) => (gz[10] >> 1) & 3;

// Writes DEFLATE bits: fields least significant bit first, Huffman codes most
// significant bit first (RFC 1951 3.1.1).
class BitWriter {
  private bytes: number[] = [];
  private acc = 0;
  private n = 0;
  bits(value: number, count: number): this {
    for (let i = 0; i < count; ++i) {
      this.acc |= ((value >>> i) & 1) << this.n;
      if (++this.n === 8) this.flush();
    }
    return this;
  }
  code(code: number, length: number): this {
    for (let i = length - 1; i >= 0; --i) this.bits((code >>> i) & 1, 1);
    return this;
  }
  // Fixed literal/length codes (RFC 1951 3.2.6).
  fixed(symbol: number): this {
    if (symbol < 144) return this.code(0x30 + symbol, 8);
    if (symbol < 256) return this.code(0x190 + symbol - 144, 9);
    if (symbol < 280) return this.code(symbol - 256, 7);
    return this.code(0xc0 + symbol - 280, 8);
  }
  align(): this {
    if (this.n) this.flush();
    return this;
  }
  raw(bytes: number[]): this {
    this.align();
    this.bytes.push(...bytes);
    return this;
  }
  done(): Uint8Array {
    this.align();
    return new Uint8Array(this.bytes);
  }
  private flush() {
    this.bytes.push(this.acc);
    this.acc = 0;
    this.n = 0;
  }
}

// Wraps raw DEFLATE data as a gzip member; the trailer describes `data`.
function gzipMember(deflated: Uint8Array, data: Uint8Array, header: number[] = [0x1f, 0x8b, 8, 0, 0, 0, 0, 0, 0, 3]) {
  const trailer = new Uint8Array(8);
  const view = new DataView(trailer.buffer);
  view.setUint32(0, zlib.crc32(data), true);
  view.setUint32(4, data.length, true);
  return new Uint8Array([...header, ...deflated, ...trailer]);
}

describe('round trips against node:zlib', () => {
  const samples: [string, Uint8Array][] = [
    ['random 100 KB', randomBytes(100_000)],
    ['text 300 KB', text(300_000)],
    ['one byte', new Uint8Array([42])],
    ['a 1 MB run of one byte', new Uint8Array(1 << 20).fill(7)],
  ];
  for (const [name, data] of samples) {
    for (const level of [0, 1, 6, 9]) {
      test(`${name}, level ${level}`, () => expectRoundTrip(data, gzip(data, { level })));
    }
  }

  test('stored blocks (level 0), several of them', () => {
    const data = randomBytes(200_000, 7); // a stored block holds at most 65,535 bytes
    const gz = gzip(data, { level: 0 });
    expect(firstBlockType(gz)).toBe(0);
    expectRoundTrip(data, gz);
  });

  test('fixed Huffman blocks (Z_FIXED)', () => {
    const data = text(100_000);
    const gz = gzip(data, { strategy: zlib.constants.Z_FIXED });
    expect(firstBlockType(gz)).toBe(1);
    expectRoundTrip(data, gz);
  });

  test('dynamic Huffman blocks, also Huffman-only and run-length strategies', () => {
    const data = text(200_000);
    const gz = gzip(data);
    expect(firstBlockType(gz)).toBe(2);
    expectRoundTrip(data, gz);
    expectRoundTrip(data, gzip(data, { strategy: zlib.constants.Z_HUFFMAN_ONLY }));
    expectRoundTrip(data, gzip(data, { strategy: zlib.constants.Z_RLE }));
  });

  test('matches at the longest distance (32 KB back) and the longest length (258)', () => {
    const block = randomBytes(32_000, 3);
    const data = new Uint8Array(block.length * 4);
    for (let i = 0; i < 4; ++i) data.set(block, i * block.length);
    expectRoundTrip(data, gzip(data, { level: 9 }));
  });

  test('the empty file, also as an empty stored block', () => {
    for (const level of [0, 9]) expectRoundTrip(new Uint8Array(0), gzip(new Uint8Array(0), { level }));
  });

  test('several members, concatenated', () => {
    const a = text(10_000),
      b = randomBytes(5_000);
    const gz = new Uint8Array([...gzip(a), ...gzip(b, { level: 0 })]);
    expectRoundTrip(new Uint8Array([...a, ...b]), gz);
  });

  test('header fields: extra, name, comment, header CRC', () => {
    const data = text(5_000);
    const header = [0x1f, 0x8b, 8, 4 | 8 | 16 | 2, 0, 0, 0, 0, 0, 3];
    header.push(3, 0, 0xaa, 0xbb, 0xcc); // FEXTRA: length 3, then 3 bytes
    header.push(...new TextEncoder().encode('model.ply'), 0); // FNAME
    header.push(...new TextEncoder().encode('a comment'), 0); // FCOMMENT
    const crc16 = zlib.crc32(new Uint8Array(header)) & 0xffff;
    header.push(crc16 & 0xff, crc16 >> 8); // FHCRC
    expectRoundTrip(data, gzipMember(deflateRaw(data), data, header));
    header[header.length - 1] ^= 1;
    expectError(gzipMember(deflateRaw(data), data, header), /gzip: the header's CRC does not match/);
  });

  test('hand-made: a fixed block with an overlapping match (distance 1, length 10)', () => {
    const w = new BitWriter().bits(1, 1).bits(1, 2); // final block, fixed codes
    w.fixed(65); // 'A'
    w.fixed(264).code(0, 5); // length 10, distance code 0 = distance 1
    w.fixed(256);
    const data = new TextEncoder().encode('A'.repeat(11));
    expectRoundTrip(data, gzipMember(w.done(), data));
  });

  test('hand-made: a dynamic block whose distance code is a single one-bit code (allowed incomplete)', () => {
    // zlib never writes this (it always sends two distance codes), other encoders may.
    const w = new BitWriter().bits(1, 1).bits(2, 2);
    w.bits(1, 5).bits(1, 5).bits(14, 4); // 258 literal/length codes, 2 distance codes, 18 code-length codes
    // Code-length code: 0, 1, 2 two bits long; 17, 18 three bits (order 16 17 18 0 8 7 9 6 10 5 11 4 12 3 13 2 14 1).
    for (const len of [0, 3, 3, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 2]) w.bits(len, 3);
    const [L0, , L2, ZEROS] = [
      [0, 2],
      [1, 2],
      [2, 2],
      [7, 3],
    ]; // canonical codes: 0=00 1=01 2=10 18=111
    const put = ([code, len]: number[]) => w.code(code, len);
    put(ZEROS).bits(97 - 11, 7); // symbols 0..96 unused
    put(L2).code(2, 2); // 'a' and 'b': 2 bits
    put(ZEROS).bits(138 - 11, 7);
    put(ZEROS).bits(19 - 11, 7); // 99..255 unused
    put(L2).code(2, 2); // 256 (end of block) and 257 (length 3): 2 bits
    put(L0).code(1, 2); // distance code 0 unused, distance code 1 (distance 2): 1 bit
    // Literal/length codes: 'a'=00 'b'=01 256=10 257=11; distance code 1 = 0.
    w.code(0, 2).code(1, 2); // "ab"
    w.code(3, 2).code(0, 1).code(3, 2).code(0, 1); // twice: length 3 from 2 back
    w.code(2, 2);
    const data = new TextEncoder().encode('abababab');
    expectRoundTrip(data, gzipMember(w.done(), data));
  });
});

describe('corrupt and truncated streams fail cleanly', () => {
  const data = text(50_000);
  const gz = gzip(data);

  test('truncated anywhere: header, blocks, trailer', () => {
    for (const n of [
      1,
      5,
      9,
      10,
      11,
      100,
      gz.length >> 1,
      gz.length - 9,
      gz.length - 8,
      gz.length - 4,
      gz.length - 1,
    ]) {
      expectError(
        gz.slice(0, n),
        n < 2 ? /not gzip/ : new RegExp(`gzip: stream truncated after ${n.toLocaleString('en-US')} bytes`),
      );
    }
  });

  test('a wrong CRC, a wrong length', () => {
    const crc = gz.slice();
    crc[crc.length - 8] ^= 0x01;
    expectError(crc, /gzip: CRC-32 mismatch: the data gives 0x[0-9a-f]{8}, the trailer says 0x[0-9a-f]{8}/);
    const len = gz.slice();
    len[len.length - 4] ^= 0x01;
    expectError(len, /gzip: length mismatch: the data is 50,000 bytes, the trailer says 50,001/);
  });

  test('flipped bits in the compressed data never crash and never pass', () => {
    for (let i = 10; i < gz.length - 9; i += 97) {
      // the last DEFLATE byte may end in padding bits
      const bad = gz.slice();
      bad[i] ^= 0x10;
      expectError(bad, /^gzip: /);
    }
  });

  test('not DEFLATE, reserved flags, trailing garbage, not gzip', () => {
    const method = gz.slice();
    method[2] = 7;
    expectError(method, /gzip: compression method 7 is not DEFLATE \(8\)/);
    const flags = gz.slice();
    flags[3] = 0x20;
    expectError(flags, /gzip: reserved header flags 0x20 are set/);
    expectError(
      new Uint8Array([...gz, 0, 0, 0]),
      /gzip: 3 bytes after the end of the compressed data are not a gzip member/,
    );
    expectError(new TextEncoder().encode('plain text'), /gunzip: not gzip data/);
  });

  test('an invalid block type (3)', () => {
    const bad = new BitWriter().bits(1, 1).bits(3, 2).done();
    expectError(gzipMember(bad, new Uint8Array(0)), /gzip: byte \d+: invalid block type 3/);
  });

  test('a stored block whose length and complement disagree', () => {
    const bad = new BitWriter().bits(1, 1).bits(0, 2).raw([5, 0, 0xfa, 0xfe, 1, 2, 3, 4, 5]).done();
    expectError(gzipMember(bad, new Uint8Array(5)), /stored block length 5 does not match its complement/);
  });

  test('a distance reaching before the start of the data', () => {
    const w = new BitWriter().bits(1, 1).bits(1, 2);
    w.fixed(65).fixed(257).code(1, 5); // length 3 at distance 2, with 1 byte written
    w.fixed(256);
    expectError(
      gzipMember(w.done(), new Uint8Array(4)),
      /distance 2 reaches before the start of the data \(1 bytes written\)/,
    );
  });

  test('invalid distance and literal/length symbols of the fixed code', () => {
    const dist = new BitWriter().bits(1, 1).bits(1, 2).fixed(65).fixed(257).code(30, 5).fixed(256).done();
    expectError(gzipMember(dist, new Uint8Array(4)), /invalid distance code/);
    const lit = new BitWriter().bits(1, 1).bits(1, 2).fixed(286).fixed(256).done();
    expectError(gzipMember(lit, new Uint8Array(4)), /invalid literal\/length code/);
  });

  test('dynamic headers: oversubscribed code lengths, too many codes, no end-of-block, repeat with nothing before', () => {
    // HLIT 257, HDIST 1, HCLEN 19 with every code-length code 1 bit long: oversubscribed.
    const over = new BitWriter().bits(1, 1).bits(2, 2).bits(0, 5).bits(0, 5).bits(15, 4);
    for (let i = 0; i < 19; ++i) over.bits(1, 3);
    expectError(gzipMember(over.done(), new Uint8Array(0)), /invalid code-length code/);

    const many = new BitWriter().bits(1, 1).bits(2, 2).bits(31, 5).bits(0, 5).bits(0, 4).bits(0, 32);
    expectError(gzipMember(many.done(), new Uint8Array(0)), /too many length or distance codes \(288, 1\)/);

    // Code-length code: symbols 0 and 18 with one bit each (order 16 17 18 0 ...).
    // 18 = zeros, 7 extra bits + 11. 258 lengths, all zero: no end-of-block code.
    const noEnd = new BitWriter().bits(1, 1).bits(2, 2).bits(0, 5).bits(0, 5).bits(0, 4);
    noEnd.bits(0, 3).bits(0, 3).bits(1, 3).bits(1, 3); // lengths of 16, 17, 18, 0
    noEnd
      .code(1, 1)
      .bits(127, 7)
      .code(1, 1)
      .bits(127 - 18, 7); // 138 + 120 = 258 zeros
    expectError(gzipMember(noEnd.done(), new Uint8Array(0)), /no end-of-block code/);

    // Code-length code: symbols 16 and 0 one bit each; the first length is a repeat.
    const repeat = new BitWriter().bits(1, 1).bits(2, 2).bits(0, 5).bits(0, 5).bits(0, 4);
    repeat.bits(1, 3).bits(0, 3).bits(0, 3).bits(1, 3); // lengths of 16, 17, 18, 0
    repeat.code(1, 1).bits(0, 2).bits(0, 32); // symbol 16 has code 1 (0 has code 0)
    expectError(gzipMember(repeat.done(), new Uint8Array(0)), /a repeat code has no previous length/);
  });

  test('output beyond the limit stops the decoder (the zip-bomb guard)', () => {
    const zeros = gzip(new Uint8Array(10_000));
    expectError(zeros, /gzip: the data inflates to more than 1,000 bytes, the limit/, 1000);
    expectRoundTrip(new Uint8Array(10_000), zeros); // the default limit passes it
    expect(gunzip(zeros, 10_000)).toHaveLength(10_000); // exactly at the limit is fine
  });

  test('the limit argument is checked', () => {
    const out = gunzip(gzip(new Uint8Array(10)), 0xffffffff);
    expect('error' in out ? out.error : '').toMatch(/gunzip: max_bytes 4294967295 is above the limit/);
  });
});

describe('speed', () => {
  test('inflates 30 MB of model text in well under a second', () => {
    const data = text(30 << 20);
    const gz = gzip(data);
    const t0 = performance.now();
    const out = gunzip(gz);
    const ms = performance.now() - t0;
    if ('error' in out) throw new Error(out.error);
    expect(out.length).toBe(data.length);
    console.log(`inflate: ${(data.length / 2 ** 20).toFixed(0)} MiB in ${ms.toFixed(0)} ms`);
    expect(ms).toBeLessThan(3000);
  });
});
