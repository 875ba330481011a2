// A model file picked or dropped, looked at in the page before its bytes go to the
// render thread: its size, whether it is a model format at all, and whether it names
// a material file the page was not given. What the file holds is the loaders'
// business (wasm/src/scene/); this says only what the page can tell at a glance,
// each time naming the file.
import { formatCount } from './dom';

/** The most a model file may be: what the loaders inflate a gzip file to at most
 * (kMaxInflatedBytes, wasm/src/core/inflate.h), so one limit holds either way. */
export const MAX_MODEL_BYTES = 512 * 2 ** 20;

export const MODEL_FORMATS = 'OBJ and PLY (.obj, .ply), plain or gzip-compressed (.obj.gz, .ply.gz)';

// Files a person may well drop instead of a model, by the bytes they start with ...
const SIGNATURES: ReadonlyArray<readonly [string, readonly number[]]> = [
  ['a PNG image', [0x89, 0x50, 0x4e, 0x47]],
  ['a JPEG image', [0xff, 0xd8, 0xff]],
  ['a GIF image', [0x47, 0x49, 0x46, 0x38]],
  ['binary glTF (.glb)', [0x67, 0x6c, 0x54, 0x46]], // "glTF"
  ['a ZIP archive', [0x50, 0x4b, 0x03, 0x04]],
  ['a PDF document', [0x25, 0x50, 0x44, 0x46]],
];

// ... and by name, for formats whose first bytes say less.
const BY_EXTENSION: Readonly<Record<string, string>> = {
  gltf: 'glTF',
  glb: 'binary glTF (.glb)',
  fbx: 'FBX',
  stl: 'STL',
  '3ds': '3DS',
  dae: 'COLLADA',
  blend: 'a Blender file',
  usdz: 'USDZ',
  '3mf': '3MF',
  mtl: 'an OBJ material library (.mtl)',
  json: 'JSON (an exported code file goes to the code panel’s Import)',
};

/** Why `file` cannot be a model the page reads, as a sentence naming it; null when it may be one. */
export async function modelFileProblem(file: File): Promise<string | null> {
  if (file.size > MAX_MODEL_BYTES) {
    return `${file.name} is ${formatCount(file.size)} bytes, more than the 512 MiB (${formatCount(MAX_MODEL_BYTES)} bytes) a model file may be`;
  }
  const head = new Uint8Array(await file.slice(0, 8).arrayBuffer());
  const kind =
    SIGNATURES.find(([, magic]) => magic.every((b, i) => head[i] === b))?.[0] ?? BY_EXTENSION[extension(file.name)];
  return kind ? `${file.name} is ${kind}, not a model format this page reads: it reads ${MODEL_FORMATS}` : null;
}

function extension(name: string): string {
  const dot = name.lastIndexOf('.');
  return dot < 0 ? '' : name.slice(dot + 1).toLowerCase();
}

// Where an OBJ names its material library: looked for in the first MiB, where
// exporters write it (a gzip file is not looked into).
const MTL_SCAN_BYTES = 2 ** 20;

/**
 * For an OBJ that names a material library (mtllib): a note that the page was given
 * one file, so those materials are not drawn. The geometry loads all the same, as
 * three.js and tinyobjloader load it, with a warning. '' when there is nothing to say.
 */
export function materialNote(bytes: Uint8Array): string {
  if (bytes[0] === 0x1f && bytes[1] === 0x8b) return '';
  const text = new TextDecoder().decode(bytes.subarray(0, MTL_SCAN_BYTES));
  if (text.startsWith('ply')) return '';
  const found = /^[ \t]*mtllib[ \t]+([^\r\n]+)/m.exec(text);
  if (!found) return '';
  const line = text.slice(0, found.index).split('\n').length;
  return `Materials not drawn: line ${line} names ${found[1].trim()}, a material file this page was not given (it reads one file); the model is drawn in the page’s own material.`;
}
