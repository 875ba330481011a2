// The model loaders (wasm/src/scene/loaders.cpp, obj.cpp, ply.cpp) through the
// real WebAssembly module: small files built here with exact expected values, the
// real models, and every kind of malformed input, each of which must name the
// place and the reason and leave the mesh loaded before it in place.
import zlib from 'node:zlib';
import { beforeAll, describe, expect, test } from 'vitest';

import { FETCHED_MODELS, hasModel, modelBytes } from './model-files';
import { currentMesh, type EaselModule, loadModelBytes, loadModule, type MeshView } from './module';

let m: EaselModule;
beforeAll(async () => {
  m = await loadModule();
});

const utf8 = (s: string) => new TextEncoder().encode(s);
const gzip = (b: Uint8Array) => new Uint8Array(zlib.gzipSync(b));
const f32 = (values: number[]) => Array.from(Float32Array.from(values));

function load(bytes: Uint8Array): MeshView {
  const mesh = loadModelBytes(m, bytes);
  if ('error' in mesh) throw new Error(mesh.error);
  return mesh;
}

// ---- OBJ ----------------------------------------------------------------------

// Every face form, negative indices, a quad, and the statements that are read past.
const objEveryForm = `# a comment
mtllib cube.mtl
o square
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0 1.0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 2
g front
usemtl red
s off
f 1 2 3
f 1/1 3/3 4/4
f 1//1 2//1 3//1
f 1/1/1 2/2/1 3/3/1 4/4/1
f -4 -2 -1
l 1 2
`;

describe('OBJ', () => {
  test('every face form, negative indices and a quad; mixed forms drop uvs and normals', () => {
    const mesh = load(utf8(objEveryForm));
    expect(mesh.vertices).toBe(4); // 1:1 with the v lines
    expect(mesh.triangles).toBe(6); // 1 + 1 + 1 + 2 (the quad) + 1
    expect(Array.from(mesh.positions)).toEqual(f32([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]));
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 0, 2, 3, 0, 1, 2, 0, 1, 2, 0, 2, 3, 0, 2, 3]);
    expect(mesh.uvs).toBeNull();
    expect(mesh.normals).toBeNull();
  });

  test('v/vt everywhere: one vertex per distinct (v, vt) pair, uvs kept', () => {
    const mesh = load(
      utf8(
        'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0.5 0.25\nf 1/1 2/2 3/3 4/4\nf 1/4 3/3 2/2\n',
      ),
    );
    expect(mesh.vertices).toBe(5); // 4 corners of the quad, and v1 again with another vt
    expect(mesh.triangles).toBe(3);
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 0, 2, 3, 4, 2, 1]);
    expect(Array.from(mesh.uvs!)).toEqual(f32([0, 0, 1, 0, 1, 1, 0.5, 0.25, 0.5, 0.25]));
    expect(Array.from(mesh.positions.slice(12, 15))).toEqual([0, 0, 0]);
  });

  test('v/vt/vn everywhere: uvs and unit normals', () => {
    const mesh = load(
      utf8('v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 5\nvn 3 4 0\nf 1/1/1 2/2/1 3/3/2\n'),
    );
    expect(mesh.vertices).toBe(3);
    expect(Array.from(mesh.uvs!)).toEqual([0, 0, 1, 0, 0, 1]);
    expect(Array.from(mesh.normals!)).toEqual(f32([0, 0, 1, 0, 0, 1, 0.6, 0.8, 0]));
  });

  test('v//vn everywhere: normals without uvs', () => {
    const mesh = load(utf8('v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n'));
    expect(mesh.uvs).toBeNull();
    expect(Array.from(mesh.normals!)).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1]);
  });

  test('a zero-length normal drops the normal stream (the pipeline recomputes it)', () => {
    const mesh = load(utf8('v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n'));
    expect(mesh.normals).toBeNull();
    expect(mesh.triangles).toBe(1);
  });

  test('vertex colours "v x y z r g b", kept only when every vertex has them', () => {
    const colored = load(utf8('v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 0.5\nf 1 2 3\n'));
    expect(Array.from(colored.colors!)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 0.5]);
    const partly = load(utf8('v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n'));
    expect(partly.colors).toBeNull();
  });

  test('CRLF line ends, tabs, exponents, signs', () => {
    const mesh = load(utf8('v\t1e-1 -2.5E+1 +.5\r\nv 0 0 0\r\nv 3. 0 -0\r\nf 1 2 3\r\n'));
    expect(Array.from(mesh.positions)).toEqual(f32([0.1, -25, 0.5, 0, 0, 0, 3, 0, -0]));
  });

  test('numbers round as Math.fround(parseFloat(s)) does, also past the fast path', () => {
    const values = [
      '0.1',
      '3.14159265358979323846264338327950288',
      '1e-40',
      '123456789012345678901234',
      '0.000000000000000000000000001',
      '16777217',
    ];
    const mesh = load(utf8(`v ${values.slice(0, 3).join(' ')}\nv ${values.slice(3).join(' ')}\nv 0 0 0\nf 1 2 3\n`));
    expect(Array.from(mesh.positions.slice(0, 6))).toEqual(f32(values.map(Number)));
  });

  test('gzipped OBJ gives the same mesh', () => {
    expect(load(gzip(utf8(objEveryForm)))).toEqual(load(utf8(objEveryForm)));
  });
});

// ---- PLY ----------------------------------------------------------------------

type PlyType = 'char' | 'uchar' | 'short' | 'ushort' | 'int' | 'uint' | 'float' | 'double';
type PlyFormat = 'ascii' | 'binary_little_endian' | 'binary_big_endian';
interface PlyProperty {
  name: string;
  type: PlyType;
  count?: PlyType; // a list, with this count type
}
interface PlyElement {
  name: string;
  properties: PlyProperty[];
  rows: (number | number[])[][];
  declare?: number; // the count the header claims, when it should lie
}

const sizes: Record<PlyType, number> = { char: 1, uchar: 1, short: 2, ushort: 2, int: 4, uint: 4, float: 4, double: 8 };

function setValue(view: DataView, at: number, type: PlyType, v: number, little: boolean) {
  switch (type) {
    case 'char':
      return view.setInt8(at, v);
    case 'uchar':
      return view.setUint8(at, v);
    case 'short':
      return view.setInt16(at, v, little);
    case 'ushort':
      return view.setUint16(at, v, little);
    case 'int':
      return view.setInt32(at, v, little);
    case 'uint':
      return view.setUint32(at, v, little);
    case 'float':
      return view.setFloat32(at, v, little);
    case 'double':
      return view.setFloat64(at, v, little);
  }
}

function writePly(
  format: PlyFormat,
  elements: PlyElement[],
  comments = ['comment made by the test', 'obj_info none'],
): Uint8Array {
  let header = `ply\nformat ${format} 1.0\n${comments.map((c) => `${c}\n`).join('')}`;
  for (const e of elements) {
    header += `element ${e.name} ${e.declare ?? e.rows.length}\n`;
    for (const p of e.properties)
      header += p.count ? `property list ${p.count} ${p.type} ${p.name}\n` : `property ${p.type} ${p.name}\n`;
  }
  header += 'end_header\n';
  if (format === 'ascii') {
    const lines = elements.flatMap((e) =>
      e.rows.map((row) => row.map((v) => (Array.isArray(v) ? [v.length, ...v].join(' ') : String(v))).join(' ')),
    );
    return utf8(header + lines.map((l) => `${l}\n`).join(''));
  }
  const little = format === 'binary_little_endian';
  let size = 0;
  for (const e of elements)
    for (const row of e.rows)
      e.properties.forEach((p, i) => {
        size += p.count ? sizes[p.count] + (row[i] as number[]).length * sizes[p.type] : sizes[p.type];
      });
  const head = utf8(header);
  const out = new Uint8Array(head.length + size);
  out.set(head);
  const view = new DataView(out.buffer);
  let at = head.length;
  for (const e of elements) {
    for (const row of e.rows) {
      e.properties.forEach((p, i) => {
        if (!p.count) {
          setValue(view, at, p.type, row[i] as number, little);
          at += sizes[p.type];
          return;
        }
        const list = row[i] as number[];
        setValue(view, at, p.count, list.length, little);
        at += sizes[p.count];
        for (const v of list) {
          setValue(view, at, p.type, v, little);
          at += sizes[p.type];
        }
      });
    }
  }
  return out;
}

// A scanner-style file: extra vertex properties (confidence, intensity), every
// stream, a quad, a per-face property after the list, and elements to skip
// before and after the ones that matter.
function samplePly(): PlyElement[] {
  return [
    {
      name: 'camera',
      properties: [
        { name: 'params', type: 'float', count: 'uchar' },
        { name: 'id', type: 'ushort' },
      ],
      rows: [[[1.5, 2, 3], 7]],
    },
    {
      name: 'vertex',
      properties: [
        { name: 'x', type: 'float' },
        { name: 'y', type: 'float' },
        { name: 'z', type: 'float' },
        { name: 'confidence', type: 'float' },
        { name: 'nx', type: 'float' },
        { name: 'ny', type: 'float' },
        { name: 'nz', type: 'float' },
        { name: 'intensity', type: 'double' },
        { name: 'red', type: 'uchar' },
        { name: 'green', type: 'uchar' },
        { name: 'blue', type: 'uchar' },
        { name: 'u', type: 'float' },
        { name: 'v', type: 'float' },
      ],
      rows: [
        [0, 0, 0, 0.5, 0, 0, 2, 0.25, 255, 0, 0, 0, 0],
        [1, 0, 0, 0.5, 3, 4, 0, 0.25, 0, 255, 0, 1, 0],
        [1, 1, -2.25, 0.5, 0, 0, 1, 0.25, 0, 0, 255, 1, 1],
        [0, 1, 3.125, 0.5, 0, 1, 0, 0.25, 51, 102, 204, 0, 1],
        [0.5, 0.5, 0.5, 0.5, 1, 0, 0, 0.25, 0, 0, 0, 0.5, 0.5],
      ],
    },
    {
      name: 'face',
      properties: [
        { name: 'vertex_indices', type: 'int', count: 'uchar' },
        { name: 'flags', type: 'uchar' },
      ],
      rows: [
        [[0, 1, 2, 3], 1],
        [[0, 2, 4], 0],
      ],
    },
    {
      name: 'edge',
      properties: [
        { name: 'vertex1', type: 'int' },
        { name: 'vertex2', type: 'int' },
      ],
      rows: [
        [0, 1],
        [1, 2],
      ],
    },
  ];
}

function expectSample(mesh: MeshView) {
  expect(mesh.vertices).toBe(5);
  expect(mesh.triangles).toBe(3);
  expect(Array.from(mesh.positions)).toEqual(f32([0, 0, 0, 1, 0, 0, 1, 1, -2.25, 0, 1, 3.125, 0.5, 0.5, 0.5]));
  expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 0, 2, 3, 0, 2, 4]);
  expect(Array.from(mesh.normals!)).toEqual(f32([0, 0, 1, 0.6, 0.8, 0, 0, 0, 1, 0, 1, 0, 1, 0, 0]));
  expect(Array.from(mesh.colors!)).toEqual(f32([1, 0, 0, 0, 1, 0, 0, 0, 1, 0.2, 0.4, 0.8, 0, 0, 0]));
  expect(Array.from(mesh.uvs!)).toEqual(f32([0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5]));
}

describe('PLY', () => {
  for (const format of ['ascii', 'binary_little_endian', 'binary_big_endian'] as const) {
    test(`${format}: every stream, extra properties and elements skipped, a quad fanned`, () => {
      expectSample(load(writePly(format, samplePly())));
    });
    test(`${format}, gzipped`, () => {
      expectSample(load(gzip(writePly(format, samplePly()))));
    });
  }

  test('other spellings: vertex_index, s t, float colours, int32/uint8 names, uint count', () => {
    const bytes = writePly('binary_little_endian', [
      {
        name: 'vertex',
        properties: [
          { name: 'x', type: 'double' },
          { name: 'y', type: 'double' },
          { name: 'z', type: 'double' },
          { name: 's', type: 'float' },
          { name: 't', type: 'float' },
          { name: 'red', type: 'float' },
          { name: 'green', type: 'float' },
          { name: 'blue', type: 'float' },
        ],
        rows: [
          [0, 0, 0, 0, 0, 1, 0.5, 0],
          [1, 0, 0, 1, 0, 0, 1, 0],
          [0, 1, 0, 0, 1, 0, 0, 1],
        ],
      },
      { name: 'face', properties: [{ name: 'vertex_index', type: 'uint', count: 'uint' }], rows: [[[0, 1, 2]]] },
    ]);
    const mesh = load(bytes);
    expect(Array.from(mesh.positions)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect(Array.from(mesh.uvs!)).toEqual([0, 0, 1, 0, 0, 1]);
    expect(Array.from(mesh.colors!)).toEqual([1, 0.5, 0, 0, 1, 0, 0, 0, 1]);
    expect(mesh.normals).toBeNull();
    const ascii =
      'ply\nformat ascii 1.0\nelement vertex 3\nproperty float32 x\nproperty float32 y\nproperty float32 z\nelement face 1\nproperty list uint8 int32 vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n';
    expect(load(utf8(ascii)).triangles).toBe(1);
  });

  test('CRLF header and body, blank lines, no newline at the end', () => {
    const text =
      'ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n0 0 0\r\n\r\n1 0 0\r\n0 1 0\r\n3 0 1 2';
    const mesh = load(utf8(text));
    expect(Array.from(mesh.positions)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  });

  test('zero-length normals drop the normal stream', () => {
    const e = samplePly();
    e[1].rows[2][4] = 0;
    e[1].rows[2][6] = 0; // vertex 2's normal is (0, 0, 0)
    const mesh = load(writePly('binary_little_endian', e));
    expect(mesh.normals).toBeNull();
    expect(mesh.colors).not.toBeNull();
  });
});

// ---- Real models ------------------------------------------------------------

const realModels: [string, string, number, number | null, boolean][] = [
  // title, model, triangles, vertices (null: not checked), has uvs
  ['Stanford bunny (OBJ, gzip)', 'bunny', 69451, 35947, false],
  ['Spot (OBJ with vt)', 'spot', 5856, 3225, true],
  ['dragon 11k (ASCII PLY, gzip)', 'dragon-11k', 11102, 5205, false],
  ['dragon 871k (ASCII PLY, gzip)', 'dragon', 871414, 437645, false],
];

describe('real models', () => {
  for (const [name, model, triangles, vertices, uvs] of realModels) {
    // Only a model fetched from the npm registry may be absent (an offline machine).
    const skip = !hasModel(model) && FETCHED_MODELS.includes(model);
    test.skipIf(skip)(
      `${name}: ${triangles} triangles`,
      () => {
        const bytes = modelBytes(model);
        const t0 = performance.now();
        const mesh = load(bytes);
        const ms = performance.now() - t0;
        console.log(`${name}: ${mesh.triangles} triangles, ${mesh.vertices} vertices in ${ms.toFixed(0)} ms`);
        expect(mesh.triangles).toBe(triangles);
        if (vertices !== null) expect(mesh.vertices).toBe(vertices);
        expect(mesh.uvs !== null).toBe(uvs);
        expect(mesh.positions.every(Number.isFinite)).toBe(true);
        expect(Math.max(...mesh.indices.subarray(0, 3000))).toBeLessThan(mesh.vertices);
        expect(ms).toBeLessThan(10_000); // the budget is "a couple of seconds" for the full dragon
      },
      60_000,
    );
  }
});

// ---- Malformed input ----------------------------------------------------------

const goodObj = utf8('v 0 0 0\nv 2 0 0\nv 0 2 0\nf 1 2 3\n');

// Loads a good mesh, then `bytes`: the load must fail with a message matching
// `pattern`, and the good mesh must still be the current one.
function expectRefused(bytes: Uint8Array, pattern: RegExp) {
  const before = load(goodObj);
  const result = loadModelBytes(m, bytes);
  expect('error' in result ? result.error : 'it loaded').toMatch(pattern);
  expect(currentMesh(m)).toEqual(before);
}

const tinyPly = (
  format: PlyFormat,
  vertexRows: number[][],
  faces: number[][],
  declare: { vertex?: number; face?: number } = {},
) =>
  writePly(format, [
    {
      name: 'vertex',
      properties: [
        { name: 'x', type: 'float' },
        { name: 'y', type: 'float' },
        { name: 'z', type: 'float' },
      ],
      rows: vertexRows,
      declare: declare.vertex,
    },
    {
      name: 'face',
      properties: [{ name: 'vertex_indices', type: 'int', count: 'uchar' }],
      rows: faces.map((f) => [f]),
      declare: declare.face,
    },
  ]);
const quad = [
  [0, 0, 0],
  [1, 0, 0],
  [1, 1, 0],
  [0, 1, 0],
];

describe('malformed files are refused with the place and the reason', () => {
  test('empty file', () => {
    expectRefused(new Uint8Array(0), /^the file is empty$/);
    expectRefused(gzip(new Uint8Array(0)), /gzip: the file inflates to nothing/);
  });

  test('truncated: binary PLY shorter than its header promises', () => {
    for (const format of ['binary_little_endian', 'binary_big_endian'] as const) {
      const bytes = tinyPly(format, quad, [
        [0, 1, 2],
        [0, 2, 3],
      ]);
      expectRefused(
        bytes.slice(0, bytes.length - 5),
        /PLY element face 1 \(byte \d+\), property vertex_indices: the list says 3 values, but the file ends after 1 \(truncated\?\)/,
      );
      expectRefused(
        bytes.slice(0, bytes.length - 13),
        /^PLY element face 1: the file ends before it, but the header promises 2 face elements \(truncated\?\)$/,
      );
    }
  });

  test('truncated: ASCII PLY with fewer lines than its counts', () => {
    const text = new TextDecoder().decode(
      tinyPly(
        'ascii',
        quad.map((r) => r.map((v) => v + 0.125)),
        [[0, 1, 2]],
      ),
    );
    const cut = text.split('\n').slice(0, -3).join('\n'); // drops the face and the last vertex
    expectRefused(
      utf8(cut),
      /^PLY element vertex 3: the file ends before it, but the header promises 4 vertex elements \(truncated\?\)$/,
    );
    expectRefused(
      utf8(text.replace('1.125 1.125 0.125\n', '1.125 1.125\n')),
      /^PLY element vertex 2 \(line 14\), property z: the line ends before this value$/,
    );
  });

  test('truncated so far that the counts cannot fit: refused from the header', () => {
    const bin = tinyPly('binary_little_endian', quad, [[0, 1, 2]]);
    const cut = bin.slice(0, bin.length - 13 - 48 + 22); // two vertices and a bit: 22 bytes of 48
    expectRefused(
      cut,
      /^PLY header line 5: element vertex 4 needs at least 12 bytes each, but only 22 bytes follow the header \(a wrong count, or a truncated file\)$/,
    );
    const noFaces = bin.slice(0, bin.length - 13);
    expectRefused(
      noFaces,
      /^PLY header line 9: element face 1 needs at least 1 byte each, but only 0 of the 48 bytes after the header are left for it/,
    );
  });

  test('truncated, or corrupt, gzip', () => {
    const gz = gzip(tinyPly('ascii', quad, [[0, 1, 2]]));
    expectRefused(gz.slice(0, 30), /^gzip: stream truncated after 30 bytes/);
    expectRefused(
      gz.slice(0, gz.length - 3),
      new RegExp(`^gzip: stream truncated after ${gz.length - 3} bytes \\(it ends before the 8-byte trailer\\)`),
    );
    const crc = gz.slice();
    crc[crc.length - 6] ^= 0xff;
    expectRefused(crc, /^gzip: CRC-32 mismatch/);
    const len = gz.slice();
    len[len.length - 1] ^= 0x40;
    expectRefused(len, /^gzip: length mismatch: the data is \d+ bytes, the trailer says [\d,]+/);
    expectRefused(gzip(gz), /gzip: the inflated data is gzip again/);
  });

  test('face lists of 1 or 2 vertices', () => {
    for (const format of ['ascii', 'binary_little_endian'] as const) {
      expectRefused(
        tinyPly(format, quad, [
          [0, 1, 2],
          [0, 1],
        ]),
        /PLY element face 1 \((line|byte) \d+\), property vertex_indices: a face needs at least 3 vertices \(the list has 2\)/,
      );
      expectRefused(
        tinyPly(format, quad, [[3]]),
        /PLY element face 0 .*a face needs at least 3 vertices \(the list has 1\)/,
      );
    }
    expectRefused(utf8('v 0 0 0\nv 1 0 0\nf 1 2\n'), /^OBJ line 3: a face needs at least 3 vertices \(found 2\)$/);
  });

  test('a list count larger than the data', () => {
    const text = new TextDecoder().decode(tinyPly('ascii', quad, [[0, 1, 2]]));
    expectRefused(
      utf8(text.replace(/3 0 1 2\n$/, '5 0 1 2\n')),
      /^PLY element face 0 \(line 16\), property vertex_indices: the list says 5 values, but the line ends after 3$/,
    );
    const bin = tinyPly('binary_little_endian', quad, [[0, 1, 2]]);
    bin[bin.length - 13] = 200; // the count byte of the only face
    expectRefused(
      bin,
      /PLY element face 0 \(byte \d+\), property vertex_indices: the list says 200 values, but the file ends after 3 \(truncated\?\)/,
    );
  });

  test('more data than the header declares', () => {
    const text = new TextDecoder().decode(tinyPly('ascii', quad, [[0, 1, 2]]));
    expectRefused(
      utf8(text.replace('1 0 0\n', '1 0 0 7\n')),
      /^PLY element vertex 1 \(line 13\): more values than the header declares \('7'\)$/,
    );
    expectRefused(
      utf8(`${text}3 0 1 3\n`),
      /^PLY line 17: data follows the last element \(are the header's counts right\?\)/,
    );
    const bin = tinyPly('binary_little_endian', quad, [[0, 1, 2]]);
    expectRefused(new Uint8Array([...bin, 1, 2, 3]), /PLY byte \d+: data follows the last element/);
  });

  test('face index out of range: the index and the valid range', () => {
    expectRefused(
      utf8('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 40\n'),
      /^OBJ line 4: face index 40 is out of range \(the file has 3 vertices before this line: 1..3, or -1..-3 counting back\)$/,
    );
    expectRefused(
      utf8('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n'),
      /^OBJ line 4: face index -4 is out of range \(the file has 3 vertices/,
    );
    expectRefused(
      utf8('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n'),
      /^OBJ line 4: face index 0 is invalid \(OBJ counts from 1\)$/,
    );
    // A vt or vn out of range is not refused: it loads with a warning (obj-robust.test.ts).
    for (const format of ['ascii', 'binary_big_endian'] as const) {
      expectRefused(
        tinyPly(format, quad, [[0, 1, 7]]),
        /PLY element face 0 \((line|byte) \d+\), property vertex_indices: vertex index 7 is out of range \(the file has 4 vertices: 0..3\)/,
      );
      expectRefused(
        tinyPly(format, quad, [[0, -1, 2]]),
        /vertex index -1 is out of range \(the file has 4 vertices: 0..3\)/,
      );
      expectRefused(tinyPly(format, [], [[0, 1, 2]]), /vertex index 0 is out of range \(the file has no vertices\)/);
    }
  });

  test('NaN or infinity, in text and in binary floats', () => {
    for (const word of ['nan', 'NaN', 'inf', '-Infinity', '1.#INF', '-1.#IND']) {
      expectRefused(
        utf8(`v 0 0 0\nv 1 ${word} 0\nv 0 1 0\nf 1 2 3\n`),
        new RegExp(`^OBJ line 2: not a finite number \\('${word.replace(/[.#]/g, '\\$&')}'\\)$`),
      );
    }
    const text = new TextDecoder().decode(tinyPly('ascii', quad, [[0, 1, 2]]));
    expectRefused(
      utf8(text.replace('1 1 0\n', '1 nan 0\n')),
      /^PLY element vertex 2 \(line 14\), property y: not a finite number \('nan'\)$/,
    );
    for (const [value, shown] of [
      [NaN, 'nan'],
      [Infinity, 'inf'],
      [-Infinity, '-inf'],
    ] as const) {
      for (const format of ['binary_little_endian', 'binary_big_endian'] as const) {
        const rows = quad.map((r) => [...r]);
        rows[3][2] = value;
        expectRefused(
          tinyPly(format, rows, [[0, 1, 2]]),
          new RegExp(`^PLY element vertex 3 \\(byte \\d+\\), property z: not a finite number \\(${shown}\\)$`),
        );
      }
    }
    expectRefused(
      utf8('v 0 0 1e39\nv 1 0 0\nv 0 1 0\nf 1 2 3\n'),
      /^OBJ line 1: too large for a 32-bit float \('1e39'\)$/,
    );
    expectRefused(utf8('v 0 0 1e999\nv 1 0 0\nv 0 1 0\nf 1 2 3\n'), /^OBJ line 1: out of range \('1e999'\)$/);
  });

  test('NaN in a property that is read past is harmless', () => {
    const e = samplePly();
    e[1].rows[0][3] = NaN; // confidence
    e[0].rows[0][0] = [Infinity, NaN]; // a list in an element that is read past
    expectSample(load(writePly('binary_little_endian', e)));
    expectSample(load(writePly('ascii', e)));
  });

  test('non-numeric tokens', () => {
    expectRefused(utf8('v 1 2 x\n'), /^OBJ line 1: not a number \('x'\)$/);
    expectRefused(utf8('v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5 abc\n'), /^OBJ line 4: not a number \('abc'\)$/);
    expectRefused(
      utf8('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3x\n'),
      /^OBJ line 4: bad face vertex '3x' \(expected v, v\/vt, v\/\/vn or v\/vt\/vn\)$/,
    );
    expectRefused(utf8('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2/1/1/1 3\n'), /^OBJ line 4: bad face vertex '2\/1\/1\/1'/);
    expectRefused(utf8('v 1 2\n'), /^OBJ line 1: a vertex is x y z, x y z w or x y z r g b \(found 2 numbers\)$/);
    expectRefused(utf8('v 1 2 3 0.5 0.5 2\n'), /^OBJ line 1: colour 2 is outside 0..1$/);
    const text = new TextDecoder().decode(tinyPly('ascii', quad, [[0, 1, 2]]));
    expectRefused(
      utf8(text.replace('1 1 0\n', '1 abc 0\n')),
      /^PLY element vertex 2 \(line 14\), property y: not a number \('abc'\)$/,
    );
    expectRefused(
      utf8(text.replace('3 0 1 2', '3 0 1.5 2')),
      /^PLY element face 0 \(line 16\), property vertex_indices: not an integer \('1.5'\)$/,
    );
    expectRefused(
      utf8(text.replace('3 0 1 2', '300 0 1 2')),
      /^PLY element face 0 \(line 16\), property vertex_indices: out of range \('300'\) for uchar$/,
    );
  });

  test('absurd counts are refused before anything is allocated', () => {
    expectRefused(
      tinyPly('ascii', quad, [[0, 1, 2]], { vertex: 4000000000 }),
      /^PLY header line 5: element vertex 4000000000 needs at least 6 bytes each, but only \d+ bytes follow the header/,
    );
    expectRefused(
      tinyPly('binary_little_endian', quad, [[0, 1, 2]], { face: 4000000000 }),
      /^PLY header line 9: element face 4000000000 needs at least 1 byte each/,
    );
    // A body that could hold them, but more vertices than a model may have: 2^24 + 1
    // vertices of three 1-byte coordinates, 48 MiB of zeros (a 50 KB gzip).
    const n = 2 ** 24 + 1;
    const header = utf8(
      `ply\nformat binary_little_endian 1.0\nelement vertex ${n}\nproperty char x\nproperty char y\nproperty char z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n`,
    );
    const body = new Uint8Array(header.length + 3 * n);
    body.set(header);
    expectRefused(
      gzip(body),
      /^PLY header line 3: element vertex 16777217 is more than the 16777216 vertices a model may have$/,
    );
  });

  test('a file with no triangles', () => {
    expectRefused(
      utf8('# only vertices\nv 0 0 0\nv 1 0 0\nv 0 1 0\n'),
      /^OBJ: the file has no faces \('f' lines\), so no triangles$/,
    );
    expectRefused(tinyPly('ascii', quad, []), /^PLY: element face is empty, so the file has no triangles$/);
    const noFace =
      'ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n';
    expectRefused(utf8(noFace), /^PLY header: no element face, so the file has no triangles$/);
  });

  test('unknown PLY formats, types, keywords; headers that break the rules', () => {
    const text = new TextDecoder().decode(tinyPly('ascii', quad, [[0, 1, 2]]));
    expectRefused(
      utf8(text.replace('format ascii 1.0', 'format binary_middle_endian 1.0')),
      /^PLY header line 2: unknown format 'binary_middle_endian'/,
    );
    expectRefused(
      utf8(text.replace('format ascii 1.0', 'format ascii 2.0')),
      /^PLY header line 2: unsupported version '2.0' \(only 1.0\)$/,
    );
    expectRefused(
      utf8(text.replace('property float y', 'property flaot y')),
      /^PLY header line 7: unknown property type 'flaot'$/,
    );
    expectRefused(
      utf8(text.replace('list uchar int', 'list float int')),
      /^PLY header line 10: list count type 'float' is not an integer type$/,
    );
    expectRefused(
      utf8(text.replace('list uchar int', 'list uchar float')),
      /^PLY header line 10: property vertex_indices has type float; indices must be integers$/,
    );
    expectRefused(
      utf8(text.replace('comment made', 'commentary made')),
      /^PLY header line 3: unknown keyword 'commentary'$/,
    );
    expectRefused(
      utf8(text.replace('property float z', 'property float w')),
      /^PLY header line 5: element vertex needs scalar properties x, y and z$/,
    );
    expectRefused(
      utf8(text.replace('element vertex 4', 'element vertex four')),
      /^PLY header line 5: element vertex has count 'four', not a count$/,
    );
    expectRefused(
      utf8(text.replace('property float z', 'property float y')),
      /^PLY header line 8: a second property y in element vertex$/,
    );
    expectRefused(
      utf8(text.replace('end_header\n', 'end_headr\n').split('\n').slice(0, 11).join('\n')),
      /^PLY header line 11: unknown keyword 'end_headr'$/,
    );
    expectRefused(utf8(text.split('end_header')[0]), /^PLY header: the file ends before 'end_header' \(truncated\?\)$/);
    expectRefused(utf8(text.replace('format ascii 1.0\n', '')), /^PLY header: no 'format' line before 'end_header'$/);
    const shortColour = samplePly();
    shortColour[1].properties[8].type = 'short';
    expectRefused(
      writePly('ascii', shortColour),
      /^PLY header line \d+: colour property red is short; colours must be uchar \(0..255\) or float \(0..1\)$/,
    );
  });

  test('binary that is neither gzip nor PLY', () => {
    expectRefused(
      new Uint8Array([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13]),
      /^unknown format: the data is binary, but neither gzip nor PLY/,
    );
  });

  test('gzip that inflates beyond the cap (a zip bomb)', () => {
    expectRefused(zipBomb(600 << 20), /^gzip: the data inflates to more than 512 MiB, the limit/);
  }, 60_000);
});

// 600 MiB of zeros in 3 MB: one fixed-Huffman DEFLATE block, a zero byte, then
// matches of 258 bytes at distance 1, 13 bits each (RFC 1951 3.2.6).
function zipBomb(bytes: number): Uint8Array {
  const matches = Math.ceil((bytes - 1) / 258);
  const out = new Uint8Array(10 + Math.ceil((3 + 8 + 13 * matches + 7) / 8) + 8);
  out.set([0x1f, 0x8b, 8, 0, 0, 0, 0, 0, 0, 3]);
  let bit = 80;
  const put = (value: number, count: number) => {
    for (let i = 0; i < count; ++i, ++bit) if ((value >>> i) & 1) out[bit >> 3] |= 1 << (bit & 7);
  };
  const code = (c: number, length: number) => {
    for (let i = length - 1; i >= 0; --i, ++bit) if ((c >>> i) & 1) out[bit >> 3] |= 1 << (bit & 7);
  };
  put(1, 1); // final block
  put(1, 2); // fixed codes
  code(0x30, 8); // literal 0
  for (let i = 0; i < matches; ++i) {
    code(0xc5, 8); // length 258 (symbol 285)
    code(0, 5); // distance 1
  }
  code(0, 7); // end of block
  new DataView(out.buffer).setUint32(out.length - 4, (1 + 258 * matches) >>> 0, true);
  return out;
}
