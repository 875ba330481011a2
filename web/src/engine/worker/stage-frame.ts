// The frame a stage written in JavaScript receives: every stream a typed array over
// the module's own memory (no copies), the frame's matrices, camera and lights, and
// the framebuffer. Both styles of the paper work on it: direct array access
// (frame.positions[3 * v + 1]) and accessor helpers (frame.getTriangleCoords(t, out)).
//
// One StageFrame lives as long as the module. Before each stage it is refreshed in
// place: views are re-taken only when memory grew or a stream moved, so a steady
// scene allocates nothing per frame (house rule 1). A stage that grows a list
// (clipping adds vertices and triangles) calls the resize methods, which re-take
// the views.
import type { EaselCore } from '../core';
import type { EaselModule } from '../easel-module';

// The C API's stream numbers (wasm/src/api.h, easel_stream).
export const FRAME_STREAM_NUMBERS = {
  position: 0,
  normal: 1,
  color: 2,
  uv: 3,
  tangent: 4,
  faceColor: 5,
  visible: 6,
  screenXY: 7,
  screenZ: 8,
  screenInvW: 9,
  drawTris: 10,
  drawIds: 11,
  listPosition: 12,
  listNormal: 13,
  listIndex: 14,
  listColor: 15,
  listUV: 16,
} as const;
const S = FRAME_STREAM_NUMBERS;
type StreamName = keyof typeof S;
// Listed once: refresh() runs before every student stage, and must not make a new list each time.
const STREAM_NAMES = Object.keys(S) as StreamName[];

type View = Float32Array | Uint32Array | Int32Array;
const KIND: Record<StreamName, 'f32' | 'u32' | 'i32'> = {
  position: 'f32',
  normal: 'f32',
  color: 'f32',
  uv: 'f32',
  tangent: 'f32',
  faceColor: 'f32',
  visible: 'u32',
  screenXY: 'i32',
  screenZ: 'f32',
  screenInvW: 'f32',
  drawTris: 'u32',
  drawIds: 'u32',
  listPosition: 'f32',
  listNormal: 'f32',
  listIndex: 'u32',
  listColor: 'f32',
  listUV: 'f32',
};
// Views over the module's memory may be over a SharedArrayBuffer (the shared build).
const EMPTY: {
  f32: Float32Array<ArrayBufferLike>;
  u32: Uint32Array<ArrayBufferLike>;
  i32: Int32Array<ArrayBufferLike>;
} = {
  f32: new Float32Array(0),
  u32: new Uint32Array(0),
  i32: new Int32Array(0),
};

export interface StageLight {
  kind: 'directional' | 'point';
  /** Directional: the unit direction towards the light. Point: its position. View space. */
  vector: Float32Array;
  color: Float32Array;
}

export interface StageObject {
  firstVertex: number;
  vertexCount: number;
  objectMatrix: Float32Array; // 16 floats, column-major
  worldMatrix: Float32Array;
  // The transforms' parts, x y z each: what the matrices are made of.
  scale: Float32Array;
  rotate: Float32Array;
  translate: Float32Array;
  worldRotate: Float32Array;
  worldTranslate: Float32Array;
}

/** The scene's texture as a stage samples it (raster/texture_sample.h has the conventions). */
export interface StageTexture {
  texels: Uint32Array<ArrayBufferLike>; // RGBA8, R in the low byte, row by row from v = 0
  width: number;
  height: number;
  filter: 'nearest' | 'bilinear';
  wrap: 'repeat' | 'clamp';
}

/** What a stage declares about the pixels it wrote outside the framebuffer. */
export interface PixelFault {
  x: number;
  y: number;
}

export class StageFrame {
  // The triangle list, in object space: read only.
  listPositions = EMPTY.f32;
  listNormals = EMPTY.f32;
  listColors = EMPTY.f32; // the model's vertex colours, when it has them
  listUVs = EMPTY.f32;
  indices = EMPTY.u32;

  // Vertex streams: object, world, then view space; 3 floats per vertex (uv: 2).
  positions = EMPTY.f32;
  normals = EMPTY.f32;
  colors = EMPTY.f32;
  uvs = EMPTY.f32;
  tangents = EMPTY.f32;

  // Triangle streams.
  faceColors = EMPTY.f32;
  visible = EMPTY.u32;

  // The screen stage's output, per screen vertex and per drawn triangle.
  screenXY = EMPTY.i32;
  screenZ = EMPTY.f32;
  screenInvW = EMPTY.f32;
  drawTris = EMPTY.u32;
  drawIds = EMPTY.u32;

  // The framebuffer: RGBA8 (R in the low byte) and window depth (null without a z-buffer).
  color = EMPTY.u32;
  depth: Float32Array | null = null;
  /** The texture, its texels viewed in place; null when the scene has none. */
  texture: StageTexture | null = null;
  /** One height in [0, 1] per texel of the texture; empty without one. */
  heightMap = EMPTY.f32;
  width = 0;
  height = 0;

  viewMatrix = EMPTY.f32;
  projMatrix = EMPTY.f32;
  readonly camera = {
    eye: new Float32Array(3),
    target: new Float32Array(3),
    up: new Float32Array(3),
    fovY: 45,
    near: 0,
    far: 0,
    projection: 'perspective' as 'perspective' | 'orthographic',
  };
  readonly material = { albedo: new Float32Array(3), ambient: 0, diffuse: 0, specular: 0, shininess: 1 };
  readonly lights: StageLight[] = [];
  readonly objects: StageObject[] = [];
  shading = 'gouraud';
  zbuffer = true;
  cull = true;

  /** The first write outside the framebuffer through setPixel, if any, this stage. */
  pixelFault: PixelFault | null = null;

  private readonly core: EaselCore;
  private readonly m: EaselModule;
  private memory: ArrayBufferLike | null = null;
  private readonly pointers = new Map<StreamName, number>();
  private readonly scratch: number;
  private scratchView = EMPTY.f32; // 16 floats at scratch, re-taken when memory moves

  constructor(core: EaselCore) {
    this.core = core;
    this.m = core.module;
    this.scratch = this.m._malloc(64);
  }

  /** Vertices in the vertex streams (the list's, plus any a stage added). */
  get vertexCount(): number {
    return this.positions.length / 3;
  }

  /** Triangles in the list. */
  get triangleCount(): number {
    return this.indices.length / 3;
  }

  get visibleCount(): number {
    return this.visible.length;
  }

  get drawCount(): number {
    return this.drawIds.length;
  }

  /** Re-reads the frame before a stage runs. Called by the stage slot, not by stages. */
  refresh(options: { shading: string; zbuffer: boolean; cull: boolean }): void {
    this.shading = options.shading;
    this.zbuffer = options.zbuffer;
    this.cull = options.cull;
    this.pixelFault = null;
    const moved = this.m.HEAPU8.buffer !== this.memory;
    this.memory = this.m.HEAPU8.buffer;
    for (const name of STREAM_NAMES) this.take(name, moved);
    this.takeFramebuffer(moved);
    this.takeTexture(moved);
    if (moved || this.viewMatrix.length === 0) {
      this.scratchView = this.f32(this.scratch, 16);
      this.viewMatrix = this.f32(this.m._easel_frame_matrix(0), 16);
      this.projMatrix = this.f32(this.m._easel_frame_matrix(1), 16);
    }
    this.readObjects(moved);
    this.readCamera();
  }

  // ---- Growing the lists ---------------------------------------------------

  /** Makes room for n more vertices in every vertex stream; returns the first new one. */
  addVertices(n: number): number {
    const first = this.vertexCount;
    for (const [name, width] of [
      ['position', 3],
      ['normal', 3],
      ['color', 3],
      ['uv', 2],
      ['tangent', 3],
    ] as const) {
      const have = this.lengthOf(name);
      if (have > 0 || name === 'position') this.resize(name, (first + n) * width);
    }
    return first;
  }

  setVisibleCount(n: number): void {
    this.resize('visible', n);
  }

  /** Sizes the screen streams to the vertex streams and the draw lists to n triangles. */
  setDrawCount(n: number): void {
    const v = this.vertexCount;
    this.resize('screenXY', 2 * v);
    this.resize('screenZ', v);
    this.resize('screenInvW', v);
    this.resize('drawTris', 3 * n);
    this.resize('drawIds', n);
  }

  // ---- Accessors (the paper's Figure 6 style) --------------------------------

  /** The three vertices of list triangle t, x y z each, into out[0..8]. */
  getTriangleCoords(t: number, out: Float32Array | number[]): void {
    const p = this.positions,
      idx = this.indices;
    for (let k = 0; k < 3; k++) {
      const v = 3 * idx[3 * t + k];
      out[3 * k] = p[v];
      out[3 * k + 1] = p[v + 1];
      out[3 * k + 2] = p[v + 2];
    }
  }

  getVertex(v: number, out: Float32Array | number[]): void {
    out[0] = this.positions[3 * v];
    out[1] = this.positions[3 * v + 1];
    out[2] = this.positions[3 * v + 2];
  }

  setVertex(v: number, x: number, y: number, z: number): void {
    this.positions[3 * v] = x;
    this.positions[3 * v + 1] = y;
    this.positions[3 * v + 2] = z;
  }

  /** Drawn triangle i: for each vertex x, y in pixels, window z, 1/w, into out[0..11]. */
  getScreenTriangle(i: number, out: Float32Array | number[]): void {
    for (let k = 0; k < 3; k++) {
      const v = this.drawTris[3 * i + k];
      out[4 * k] = this.screenXY[2 * v] / 256;
      out[4 * k + 1] = this.screenXY[2 * v + 1] / 256;
      out[4 * k + 2] = this.screenZ[v];
      out[4 * k + 3] = this.screenInvW[v];
    }
  }

  /**
   * A colour for the framebuffer from r, g, b in 0..1: RGBA8, R in the low byte.
   * Rounds as the reference does (c * 255 + 0.5 in float32, then truncated), so the
   * same colour gives the same bytes.
   */
  rgba(r: number, g: number, b: number): number {
    return (0xff000000 | (toByte(b) << 16) | (toByte(g) << 8) | toByte(r)) >>> 0;
  }

  /** Writes a pixel; outside the framebuffer it writes nothing and the contract check says so. */
  setPixel(x: number, y: number, rgba: number): void {
    if (x >= 0 && y >= 0 && x < this.width && y < this.height && x === (x | 0) && y === (y | 0)) {
      this.color[y * this.width + x] = rgba;
    } else if (!this.pixelFault) {
      this.pixelFault = { x, y };
    }
  }

  // ---- Views over the module's memory ---------------------------------------

  private lengthOf(name: StreamName): number {
    return this.m._easel_frame_stream_length(S[name]);
  }

  private take(name: StreamName, moved: boolean): void {
    const ptr = this.m._easel_frame_stream(S[name]);
    const length = this.lengthOf(name);
    const field = FIELD[name];
    const views = this as unknown as Record<string, unknown>; // the stream's field, by its name in FIELD
    if (!moved && ptr === this.pointers.get(name) && isView(views[field], KIND[name], this.memory, ptr, length)) return;
    this.pointers.set(name, ptr);
    views[field] = ptr ? this.view(KIND[name], ptr, length) : EMPTY[KIND[name]];
  }

  private resize(name: StreamName, n: number): void {
    const ptr = this.m._easel_frame_stream_resize(S[name], n);
    // Null for a failure, and for no elements: the count as the module took it (a
    // 32-bit whole number) says which.
    if (!ptr && n >>> 0 > 0) throw new Error(this.m.UTF8ToString(this.m._easel_last_error()));
    // A resize may grow the module's memory, which moves every view.
    const moved = this.m.HEAPU8.buffer !== this.memory;
    this.memory = this.m.HEAPU8.buffer;
    if (moved) {
      this.scratchView = this.f32(this.scratch, 16);
      this.viewMatrix = this.f32(this.m._easel_frame_matrix(0), 16);
      this.projMatrix = this.f32(this.m._easel_frame_matrix(1), 16);
      for (const s of STREAM_NAMES) this.take(s, true);
      this.takeFramebuffer(true);
      this.readObjects(true);
    } else {
      this.take(name, false);
    }
  }

  private takeFramebuffer(moved: boolean): void {
    const w = this.core.width,
      h = this.core.height;
    const colorPtr = this.m._easel_frame_color();
    if (
      moved ||
      w !== this.width ||
      h !== this.height ||
      colorPtr !== this.pointers.get('color' as StreamName) ||
      !isView(this.color, 'u32', this.memory, colorPtr, w * h)
    ) {
      this.width = w;
      this.height = h;
      this.pointers.set('color' as StreamName, colorPtr);
      this.color = new Uint32Array(this.m.HEAPU8.buffer, colorPtr, w * h);
    }
    const depthPtr = this.m._easel_depth_buffer();
    if (!depthPtr) this.depth = null;
    else if (moved || !this.depth || this.depth.byteOffset !== depthPtr || this.depth.length !== w * h)
      this.depth = new Float32Array(this.m.HEAPU8.buffer, depthPtr, w * h);
  }

  private takeTexture(moved: boolean): void {
    const m = this.m;
    const ptr = m._easel_frame_texels();
    if (!ptr) {
      this.texture = null;
      this.heightMap = EMPTY.f32;
      return;
    }
    const width = m._easel_texture_width(),
      height = m._easel_texture_height(),
      sampler = m._easel_texture_sampler();
    const t = (this.texture ??= { texels: EMPTY.u32, width: 0, height: 0, filter: 'bilinear', wrap: 'repeat' });
    const n = width * height,
      heights = m._easel_frame_height_map();
    if (moved || t.texels.byteOffset !== ptr || t.texels.length !== n)
      t.texels = new Uint32Array(m.HEAPU8.buffer, ptr, n);
    if (moved || this.heightMap.byteOffset !== heights || this.heightMap.length !== n)
      this.heightMap = this.f32(heights, n);
    t.width = width;
    t.height = height;
    t.filter = sampler & 1 ? 'bilinear' : 'nearest';
    t.wrap = sampler & 2 ? 'clamp' : 'repeat';
  }

  private readObjects(moved: boolean): void {
    const n = this.m._easel_frame_object_count();
    if (!moved && n === this.objects.length) {
      for (let i = 0; i < n; i++) {
        this.objects[i].firstVertex = this.m._easel_frame_object_first_vertex(i);
        this.objects[i].vertexCount = this.m._easel_frame_object_vertex_count(i);
        this.m._easel_frame_object_transform(i, this.scratch);
        copyTransform(this.objects[i], this.scratchView);
      }
      return;
    }
    this.objects.length = 0;
    for (let i = 0; i < n; i++) {
      const part = () => new Float32Array(3);
      this.objects.push({
        firstVertex: this.m._easel_frame_object_first_vertex(i),
        vertexCount: this.m._easel_frame_object_vertex_count(i),
        objectMatrix: this.f32(this.m._easel_frame_matrix(2 + 2 * i), 16),
        worldMatrix: this.f32(this.m._easel_frame_matrix(3 + 2 * i), 16),
        scale: part(),
        rotate: part(),
        translate: part(),
        worldRotate: part(),
        worldTranslate: part(),
      });
      this.m._easel_frame_object_transform(i, this.scratch);
      copyTransform(this.objects[i], this.scratchView);
    }
  }

  private readCamera(): void {
    const m = this.m;
    const c = this.scratchView;
    m._easel_frame_camera(this.scratch);
    copy3(this.camera.eye, c, 0);
    copy3(this.camera.target, c, 3);
    copy3(this.camera.up, c, 6);
    this.camera.fovY = c[9];
    this.camera.near = c[10];
    this.camera.far = c[11];
    this.camera.projection = c[12] ? 'orthographic' : 'perspective';
    m._easel_frame_material(this.scratch);
    const mat = c;
    copy3(this.material.albedo, mat, 0);
    this.material.ambient = mat[3];
    this.material.diffuse = mat[4];
    this.material.specular = mat[5];
    this.material.shininess = mat[6];
    const count = m._easel_frame_light(0, this.scratch);
    while (this.lights.length < count)
      this.lights.push({ kind: 'directional', vector: new Float32Array(3), color: new Float32Array(3) });
    this.lights.length = count;
    for (let i = 0; i < count; i++) {
      m._easel_frame_light(i, this.scratch);
      const l = c;
      this.lights[i].kind = l[0] ? 'point' : 'directional';
      copy3(this.lights[i].vector, l, 1);
      copy3(this.lights[i].color, l, 4);
    }
  }

  private view(kind: 'f32' | 'u32' | 'i32', ptr: number, length: number): View {
    const buf = this.m.HEAPU8.buffer;
    return kind === 'f32'
      ? new Float32Array(buf, ptr, length)
      : kind === 'u32'
        ? new Uint32Array(buf, ptr, length)
        : new Int32Array(buf, ptr, length);
  }

  private f32(ptr: number, length: number): Float32Array {
    return new Float32Array(this.m.HEAPU8.buffer, ptr, length);
  }
}

function toByte(c: number): number {
  return c > 0 ? (c < 1 ? Math.trunc(Math.fround(Math.fround(c * 255) + 0.5)) : 255) : 0;
}

/** An object's transforms from the 15 floats the C API writes: scale, rotate, translate, world rotate, world translate. */
function copyTransform(o: StageObject, t: Float32Array): void {
  copy3(o.scale, t, 0);
  copy3(o.rotate, t, 3);
  copy3(o.translate, t, 6);
  copy3(o.worldRotate, t, 9);
  copy3(o.worldTranslate, t, 12);
}

function copy3(to: Float32Array, from: Float32Array, at: number): void {
  to[0] = from[at];
  to[1] = from[at + 1];
  to[2] = from[at + 2];
}

// Where each stream lives on the StageFrame.
const FIELD: Record<StreamName, string> = {
  position: 'positions',
  normal: 'normals',
  color: 'colors',
  uv: 'uvs',
  tangent: 'tangents',
  faceColor: 'faceColors',
  visible: 'visible',
  screenXY: 'screenXY',
  screenZ: 'screenZ',
  screenInvW: 'screenInvW',
  drawTris: 'drawTris',
  drawIds: 'drawIds',
  listPosition: 'listPositions',
  listNormal: 'listNormals',
  listIndex: 'indices',
  listColor: 'listColors',
  listUV: 'listUVs',
};

/** Whether a field still holds the view of the stream at ptr: a stage may have put
 * something else there (null, a copy), which the next stage must not find. */
function isView(field: unknown, kind: keyof typeof EMPTY, memory: ArrayBufferLike | null, ptr: number, length: number) {
  if (!ptr) return field === EMPTY[kind];
  const v = field as View;
  return v instanceof EMPTY[kind].constructor && v.buffer === memory && v.byteOffset === ptr && v.length === length;
}
