// EaselCore: the typed face of the WebAssembly module. The render worker drives
// the pipeline through it, and so do the unit tests in Node: one wrapper, one set
// of names. The C API checks every value it is given (house rule 4); this layer
// turns names into numbers, strings into messages, and keeps no state of its own
// beyond the module.
//
// The options of set(), their names and their check live in options.ts: one module
// for both boundaries (window.easel on the page, this in the render thread).
import {
  CORE_RASTERS,
  DEBUG_VIEWS,
  LIGHT_KINDS,
  PROJECTIONS,
  DEPTH_MODES,
  RASTERS,
  SHADINGS,
  TEXTURE_FILTERS,
  TEXTURE_WRAPS,
  checkOptions,
  oneOf,
  type CameraOptions,
  type DebugView,
  type Light,
  type Material,
  type Options,
} from './options';
import type { EaselModule } from './easel-module';
import type { PixelStory } from './pixel-story';

export const STAGES = ['object', 'world', 'view', 'screen', 'raster'] as const;
export type StageName = (typeof STAGES)[number];

/** What easel_scene_version() tells apart, by their number in the C API. */
export const SCENE_PARTS = ['geometry', 'texture'] as const;

export const STREAMS = ['position', 'normal', 'color', 'uv', 'tangent', 'depth'] as const;
export const SHAPES = ['tetrahedron', 'cube', 'cylinder', 'cone', 'sphere', 'torus', 'teapot'] as const;
export type ShapeName = (typeof SHAPES)[number];
export const TEXTURES = ['checker', 'bricks', 'noise'] as const;

export interface MeshInput {
  positions: Float32Array;
  indices: Uint32Array;
  normals?: Float32Array;
  colors?: Float32Array;
  uvs?: Float32Array;
}

export interface Stats {
  trianglesIn: number;
  trianglesDrawn: number;
  pixelsWritten: number;
  allocationsLastFrame: number;
  heapBytes: number;
  /** Bytes the list, the frame's streams and the framebuffers hold (their capacity). */
  streamBytes: number;
  streams: string[];
  /** How many threads the raster stage drew on. */
  threads: number;
}

export interface SceneTexture {
  width: number;
  height: number;
  filter: (typeof TEXTURE_FILTERS)[number];
  wrap: (typeof TEXTURE_WRAPS)[number];
}

export interface Pixels {
  width: number;
  height: number;
  rgba: Uint8ClampedArray;
}

/** The screen stage's output, viewed in place (valid until the next call that may grow memory). */
export interface ScreenOutput {
  count: number;
  tris: Uint32Array;
  ids: Uint32Array;
  xy: Int32Array;
  faceColors: Float32Array | null;
  vertexColors: Float32Array | null;
}

export class EaselCore {
  readonly module: EaselModule;
  private rasterName = 'halfspace';
  private debugName: DebugView = 'none';
  private scratch = 0; // 64 bytes of heap for passing small arrays
  private scratchView: Float32Array<ArrayBufferLike> = new Float32Array(0); // over them, made again when the heap grows
  private readonly lastStats: Stats = {
    trianglesIn: 0,
    trianglesDrawn: 0,
    pixelsWritten: 0,
    allocationsLastFrame: 0,
    heapBytes: 0,
    streamBytes: 0,
    streams: [],
    threads: 1,
  };
  private streamBits = 0;
  private readonly sceneTexture: SceneTexture = { width: 0, height: 0, filter: 'nearest', wrap: 'repeat' };

  constructor(module: EaselModule) {
    this.module = module;
    this.scratch = module._malloc(64);
  }

  /** Loads the module from `base` (a URL ending in '/'): the shared-memory build or the plain one. */
  static async create(base: string, shared: boolean): Promise<EaselCore> {
    const url = new URL(shared ? 'easel-mt.mjs' : 'easel.mjs', base).href;
    const { default: factory } = await import(/* @vite-ignore */ url);
    return new EaselCore(await factory({ locateFile: (file: string) => new URL(file, base).href }));
  }

  /** The module's memory: an ArrayBuffer, or a SharedArrayBuffer in the shared build. */
  get memory(): ArrayBufferLike {
    return this.module.HEAPU8.buffer;
  }

  get width(): number {
    return this.module._easel_width();
  }

  get height(): number {
    return this.module._easel_height();
  }

  /** The most threads the raster stage can draw on: the cores, in the shared-memory
   * module (at most 8); 1 in the other. */
  get availableThreads(): number {
    return this.module._easel_available_threads();
  }

  get raster(): string {
    return this.rasterName;
  }

  // ---- Models ---------------------------------------------------------------

  loadShape(name: string, tessellation = 0): { vertices: number; triangles: number } {
    this.check(this.withString(name, (p) => this.module._easel_load_shape(p, tessellation)));
    return this.meshCounts();
  }

  /** OBJ or PLY bytes, plain or gzip. Throws with the loader's message; the scene is unchanged then.
   * The warnings name what the loader passed over (an OBJ face naming normals the file lacks, say). */
  loadModel(bytes: Uint8Array): { vertices: number; triangles: number; warnings: string[] } {
    this.check(this.withBytes(bytes, (p, n) => this.module._easel_load_model(p, n)));
    const warnings = this.module.UTF8ToString(this.module._easel_last_warnings());
    return { ...this.meshCounts(), warnings: warnings ? warnings.split('\n') : [] };
  }

  loadMesh(mesh: MeshInput): { vertices: number; triangles: number } {
    if (!(mesh?.positions instanceof Float32Array)) throw new Error('loadMesh: positions must be a Float32Array');
    if (!(mesh.indices instanceof Uint32Array)) throw new Error('loadMesh: indices must be a Uint32Array');
    if (mesh.positions.length % 3)
      throw new Error(`loadMesh: positions has ${mesh.positions.length} numbers, not a multiple of 3`);
    if (mesh.indices.length % 3)
      throw new Error(`loadMesh: indices has ${mesh.indices.length} entries, not a multiple of 3`);
    const vertices = mesh.positions.length / 3;
    const optional: [string, Float32Array | undefined, number][] = [
      ['normals', mesh.normals, 3],
      ['colors', mesh.colors, 3],
      ['uvs', mesh.uvs, 2],
    ];
    for (const [name, a, width] of optional) {
      if (a === undefined) continue;
      if (!(a instanceof Float32Array)) throw new Error(`loadMesh: ${name} must be a Float32Array`);
      if (a.length !== vertices * width)
        throw new Error(`loadMesh: ${name} has ${a.length} numbers; ${vertices} vertices need ${vertices * width}`);
    }
    const arrays = [mesh.positions, mesh.indices, mesh.normals, mesh.colors, mesh.uvs];
    const ptrs = arrays.map((a) => (a ? this.copyIn(a) : 0));
    try {
      const m = this.module;
      this.check(m._easel_load_mesh(ptrs[0], vertices, ptrs[1], mesh.indices.length / 3, ptrs[2], ptrs[3], ptrs[4]));
    } finally {
      for (const p of ptrs) if (p) this.module._free(p);
    }
    return this.meshCounts();
  }

  /** World-space bounds of the scene: [min x, y, z, max x, y, z]. */
  bounds(): number[] {
    this.module._easel_scene_bounds(this.scratch);
    return Array.from(new Float32Array(this.module.HEAPU8.buffer, this.scratch, 6));
  }

  /** Another object showing the scene's mesh; returns its number. */
  addObject(): number {
    const i = this.module._easel_add_object();
    this.check(i < 0 ? -1 : 0);
    return i;
  }

  setObjectTransform(object: number, t: { scale?: number[]; rotate?: number[]; translate?: number[] }): void {
    const p = this.floats([...(t.scale ?? [1, 1, 1]), ...(t.rotate ?? [0, 0, 0]), ...(t.translate ?? [0, 0, 0])]);
    this.check(this.module._easel_set_object_transform(object, p, p + 12, p + 24));
  }

  setWorldTransform(object: number, t: { rotate?: number[]; translate?: number[] }): void {
    const p = this.floats([...(t.rotate ?? [0, 0, 0]), ...(t.translate ?? [0, 0, 0])]);
    this.check(this.module._easel_set_world_transform(object, p, p + 12));
  }

  /** Both transforms of an object from 15 numbers (scale, rotate, translate, then world
   * rotate and translate), allocating nothing: a lab scene is posed this way every frame. */
  setPose(object: number, pose: ArrayLike<number>): void {
    if (this.scratchView.buffer !== this.module.HEAPU8.buffer)
      this.scratchView = new Float32Array(this.module.HEAPU8.buffer, this.scratch, 16);
    for (let i = 0; i < 15; i++) this.scratchView[i] = pose[i];
    const p = this.scratch;
    this.check(this.module._easel_set_object_transform(object, p, p + 12, p + 24));
    this.check(this.module._easel_set_world_transform(object, p + 36, p + 48));
  }

  // ---- Textures -------------------------------------------------------------

  setTexture(rgba: Uint8Array | Uint8ClampedArray, width: number, height: number): void {
    if (rgba.length !== width * height * 4)
      throw new Error(`setTexture: ${rgba.length} bytes for ${width}x${height} texels (need ${width * height * 4})`);
    this.check(
      this.withBytes(new Uint8Array(rgba.buffer, rgba.byteOffset, rgba.length), (p) =>
        this.module._easel_set_texture_rgba(p, width, height),
      ),
    );
  }

  makeTexture(name: string, size = 256): void {
    oneOf('texture', name, TEXTURES);
    this.check(this.withString(name, (p) => this.module._easel_make_texture(p, size)));
  }

  // ---- Options --------------------------------------------------------------

  /** Applies options; throws on the first bad one, naming it (names and shapes are
   * checked here, values by the C API), before any is applied. */
  set(o: Options): void {
    checkOptions(o);
    const m = this.module;
    if (o.width !== undefined || o.height !== undefined)
      this.check(m._easel_set_size(o.width ?? this.width, o.height ?? this.height));
    if (o.shading !== undefined) this.check(m._easel_set_shading(SHADINGS.indexOf(o.shading)));
    if (o.raster !== undefined) {
      const core = CORE_RASTERS.indexOf(o.raster as (typeof CORE_RASTERS)[number]);
      if (core >= 0) this.check(m._easel_set_raster(core)); // the others are drawn by the page
      this.rasterName = o.raster;
    }
    if (o.zbuffer !== undefined) this.check(m._easel_set_zbuffer(o.zbuffer ? 1 : 0));
    if (o.depth !== undefined) this.check(m._easel_set_depth(DEPTH_MODES.indexOf(o.depth)));
    if (o.cull !== undefined) this.check(m._easel_set_cull(o.cull ? 1 : 0));
    if (o.threads !== undefined) this.check(m._easel_set_threads(o.threads));
    if (o.debug !== undefined) {
      this.check(m._easel_set_debug(DEBUG_VIEWS.indexOf(o.debug)));
      this.debugName = o.debug;
    }
    if (o.camera !== undefined) this.setCamera(o.camera);
    if (o.material !== undefined) this.setMaterial(o.material);
    if (o.lights !== undefined) this.setLights(o.lights);
    if (o.background !== undefined) {
      const [r, g, b] = o.background;
      this.check(m._easel_set_background((0xff000000 | (b << 16) | (g << 8) | r) >>> 0));
    }
    if (o.texture !== undefined) {
      const filter = TEXTURE_FILTERS.indexOf(o.texture.filter ?? 'bilinear');
      const wrap = TEXTURE_WRAPS.indexOf(o.texture.wrap ?? 'repeat');
      this.check(m._easel_set_sampler(filter, wrap));
    }
  }

  get debug(): DebugView {
    return this.debugName;
  }

  private setMaterial(mat: Material): void {
    const p = this.floats(mat.albedo ?? [0.8, 0.8, 0.8]);
    this.check(
      this.module._easel_set_material(
        p,
        mat.ambient ?? 0.12,
        mat.diffuse ?? 0.85,
        mat.specular ?? 0.35,
        mat.shininess ?? 32,
      ),
    );
  }

  private setLights(lights: Light[]): void {
    // Seven numbers a light: kind, direction or position, colour.
    const data = lights.flatMap((l) => [
      LIGHT_KINDS.indexOf(l.kind),
      ...(l.kind === 'directional' ? l.direction : l.position),
      ...(l.color ?? [1, 1, 1]),
    ]);
    const p = this.module._malloc(Math.max(data.length, 1) * 4);
    try {
      new Float32Array(this.module.HEAPU8.buffer, p, data.length).set(data);
      this.check(this.module._easel_set_lights(p, lights.length));
    } finally {
      this.module._free(p);
    }
  }

  private setCamera(c: CameraOptions): void {
    const projection = PROJECTIONS.indexOf(c.projection ?? 'perspective');
    const p = this.floats([...c.eye, ...c.target, ...(c.up ?? [0, 1, 0])]);
    this.check(
      this.module._easel_set_camera(
        p,
        p + 12,
        p + 24,
        c.fovY ?? 45,
        c.orthoHeight ?? 0,
        c.near ?? 0,
        c.far ?? 0,
        projection,
      ),
    );
  }

  /** Names of the variants of a stage. */
  static variants(stage: string): string[] {
    oneOf('stage', stage, STAGES);
    return stage === 'raster' ? [...RASTERS] : ['reference'];
  }

  // ---- Frames ---------------------------------------------------------------

  beginFrame(target: 0 | 1): void {
    this.check(this.module._easel_frame_begin(target));
  }

  /** A frame the page draws whole with its own renderer (the WebGL2 baseline): the
   * frame's matrices, lights and camera are set, no stream is filled, no stage may run. */
  beginOutsideFrame(target: 0 | 1): void {
    this.check(this.module._easel_frame_begin_outside(target));
  }

  runStage(stage: StageName): void {
    this.check(this.module._easel_run_stage(oneOf('stage', stage, STAGES)));
  }

  /** The object, world and view stages' reference variants as one pass, with one
   * model-view transform per object composed in double: a frame's first call, in a
   * frame where none of the three runs a student's code. */
  runModelView(): void {
    this.check(this.module._easel_run_model_view());
  }

  endFrame(): void {
    this.check(this.module._easel_frame_end());
  }

  /** A whole frame in C++ (the canvas2d and webgl2 rasters need the page: see canvas2d-raster.ts, webgl2-raster.ts). */
  render(target: 0 | 1 = 0): void {
    this.check(this.module._easel_render(target));
  }

  /** The colour buffer, viewed in place: re-take it after any call that may grow memory. */
  colorView(target: 0 | 1 = 0): Uint8ClampedArray {
    const n = this.width * this.height * 4;
    return new Uint8ClampedArray(this.module.HEAPU8.buffer, this.module._easel_color_buffer(target), n);
  }

  /** How long the frame begun last spent clearing its buffers, in ms (part of beginFrame). */
  clearMs(): number {
    return this.module._easel_frame_clear_ms();
  }

  /** Where colour buffer `target` starts in memory: a view kept over it stays good while this and the size do. */
  colorAddress(target: 0 | 1): number {
    return this.module._easel_color_buffer(target);
  }

  /** A copy of the colour buffer. */
  pixels(target: 0 | 1 = 0): Pixels {
    return { width: this.width, height: this.height, rgba: this.colorView(target).slice() };
  }

  /** Fragments per pixel of the last frame drawn with debug 'overdraw'. */
  overdraw(): { width: number; height: number; counts: Uint16Array } {
    const ptr = this.module._easel_overdraw_buffer();
    if (!ptr) throw new Error("overdraw: the last frame was not drawn with debug: 'overdraw'");
    const counts = new Uint16Array(this.module.HEAPU8.buffer, ptr, this.width * this.height).slice();
    return { width: this.width, height: this.height, counts };
  }

  /** The frame's overdraw buffer in place, for a renderer outside the module to write its counts into (debug 'overdraw'). */
  overdrawTarget(): Uint16Array<ArrayBufferLike> {
    return new Uint16Array(this.module.HEAPU8.buffer, this.module._easel_overdraw_buffer(), this.width * this.height);
  }

  /** The versions a renderer that keeps its own copy of the scene watches: its triangles', its texture's. */
  sceneVersion(part: (typeof SCENE_PARTS)[number]): number {
    return this.module._easel_scene_version(SCENE_PARTS.indexOf(part));
  }

  /** The scene's texture as a renderer outside the module samples it (width 0 without one): one object, updated in place. */
  texture(): SceneTexture {
    const m = this.module,
      t = this.sceneTexture,
      sampler = m._easel_texture_sampler();
    t.width = m._easel_texture_width();
    t.height = m._easel_texture_height();
    t.filter = TEXTURE_FILTERS[sampler & 1];
    t.wrap = TEXTURE_WRAPS[sampler >> 1];
    return t;
  }

  /** The texture's RGBA8 texels, viewed in place. */
  texels(): Uint8Array<ArrayBufferLike> {
    const { width, height } = this.texture();
    return new Uint8Array(this.module.HEAPU8.buffer, this.module._easel_texture_texels(), width * height * 4);
  }

  /** The contract check of the frame's streams after `stage`: null when they hold, else what is wrong. */
  checkStage(stage: StageName): string | null {
    return this.module._easel_check_stage(STAGES.indexOf(stage)) === 0 ? null : this.lastError();
  }

  /** Window depth per pixel of the last frame, or null without a z-buffer. */
  depth(): Float32Array | null {
    const ptr = this.module._easel_depth_buffer();
    return ptr ? new Float32Array(this.module.HEAPU8.buffer, ptr, this.width * this.height).slice() : null;
  }

  /**
   * The last frame's statistics. The same object every call, refreshed in place,
   * so a render loop that reads it each frame allocates nothing (house rule 1).
   */
  stats(): Stats {
    const m = this.module;
    const s = this.lastStats;
    const bits = m._easel_stat_streams();
    if (bits !== this.streamBits) {
      this.streamBits = bits;
      s.streams = STREAMS.filter((_, i) => bits & (1 << i));
    }
    s.trianglesIn = m._easel_stat_triangles_in();
    s.trianglesDrawn = m._easel_stat_triangles_drawn();
    s.pixelsWritten = m._easel_stat_pixels_written();
    s.allocationsLastFrame = m._easel_stat_allocations();
    s.heapBytes = m._easel_heap_bytes();
    s.streamBytes = m._easel_stat_stream_bytes();
    s.threads = m._easel_stat_threads();
    return s;
  }

  /** A copy of a vertex stream of the frame in progress ('position', 'normal', 'color', 'uv', 'tangent'). */
  stream(name: string): Float32Array {
    const id = oneOf('stream', name, STREAMS);
    if (id > 4) throw new Error(`stream: '${name}' is not a vertex stream`);
    const m = this.module;
    const ptr = m._easel_frame_stream(id);
    return ptr ? new Float32Array(m.HEAPU8.buffer, ptr, m._easel_frame_stream_length(id)).slice() : new Float32Array(0);
  }

  screenOutput(): ScreenOutput {
    const m = this.module;
    const buf = m.HEAPU8.buffer;
    const count = m._easel_draw_count();
    const vertices = m._easel_screen_vertex_count();
    const f32 = (ptr: number, len: number) => (ptr ? new Float32Array(buf, ptr, len) : null);
    return {
      count,
      tris: new Uint32Array(buf, m._easel_draw_tris(), count * 3),
      ids: new Uint32Array(buf, m._easel_draw_ids(), count),
      xy: new Int32Array(buf, m._easel_screen_xy(), vertices * 2),
      faceColors: f32(m._easel_face_colors(), m._easel_stat_triangles_in() * 3),
      vertexColors: f32(m._easel_vertex_colors(), vertices * 3),
    };
  }

  // ---- The pixel inspector ----------------------------------------------------

  /** Throws unless (x, y) is a pixel of the picture, naming what is wrong. */
  checkPixel(x: unknown, y: unknown): void {
    for (const [name, v] of [
      ['x', x],
      ['y', y],
    ] as const)
      if (!Number.isInteger(v))
        throw new Error(`inspect: ${name} must be a whole number of pixels, not ${JSON.stringify(v)}`);
    const [px, py] = [x as number, y as number];
    if (px < 0 || py < 0 || px >= this.width || py >= this.height)
      throw new Error(`inspect: pixel (${px}, ${py}) is outside the ${this.width}x${this.height} picture`);
  }

  /** The story of pixel (x, y), row 0 at the top, in the frame last drawn (pixel-story.ts),
   * without the object- and world-space corners, which the frame no longer holds. */
  inspect(x: number, y: number): PixelStory {
    this.checkPixel(x, y);
    const p = this.module._easel_inspect(x, y);
    if (!p) throw new Error(this.lastError());
    return JSON.parse(this.module.UTF8ToString(p));
  }

  // ---- Memory ---------------------------------------------------------------

  private meshCounts(): { vertices: number; triangles: number } {
    return { vertices: this.module._easel_mesh_vertex_count(), triangles: this.module._easel_mesh_triangle_count() };
  }

  private check(rc: number): void {
    if (rc !== 0) throw new Error(this.lastError());
  }

  private lastError(): string {
    return this.module.UTF8ToString(this.module._easel_last_error());
  }

  private floats(values: number[]): number {
    new Float32Array(this.module.HEAPU8.buffer, this.scratch, values.length).set(values);
    return this.scratch;
  }

  private copyIn(a: ArrayBufferView): number {
    const bytes = new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
    const p = this.module._malloc(Math.max(bytes.length, 1));
    this.module.HEAPU8.set(bytes, p);
    return p;
  }

  private withBytes<T>(bytes: Uint8Array, fn: (ptr: number, size: number) => T): T {
    const p = this.copyIn(bytes);
    try {
      return fn(p, bytes.length);
    } finally {
      this.module._free(p);
    }
  }

  private withString<T>(s: string, fn: (ptr: number) => T): T {
    return this.withBytes(new TextEncoder().encode(`${s}\0`), fn);
  }

  // ---- Reference and error --------------------------------------------------
  // The exact reference renderer (wasm/src/reference/) and the error of a frame
  // against it. The reference draws the current scene and options into its own
  // buffers; render it again after changing either.

  /** Draws the reference picture of the current scene and options (slow: seconds on the bunny). */
  referenceRender(): void {
    this.check(this.module._easel_reference_render());
  }

  /** A copy of the reference's colour buffer (RGBA8). */
  referencePixels(): Pixels {
    const m = this.module,
      w = m._easel_reference_width(),
      h = m._easel_reference_height();
    return {
      width: w,
      height: h,
      rgba: new Uint8ClampedArray(m.HEAPU8.buffer, m._easel_reference_color(), w * h * 4).slice(),
    };
  }

  /** The reference's window depth per pixel, in double; 1 where nothing was drawn. */
  referenceDepth(): Float64Array {
    return new Float64Array(
      this.module.HEAPU8.buffer,
      this.module._easel_reference_depth(),
      this.referenceSize(),
    ).slice();
  }

  /** Triangles covering each pixel centre in the reference, with no depth test (as overdraw() counts). */
  referenceCoverage(): Uint16Array {
    return new Uint16Array(
      this.module.HEAPU8.buffer,
      this.module._easel_reference_coverage(),
      this.referenceSize(),
    ).slice();
  }

  /** The list triangle that won each pixel in the reference, 0xffffffff where none. */
  referenceIds(): Uint32Array {
    return new Uint32Array(this.module.HEAPU8.buffer, this.module._easel_reference_ids(), this.referenceSize()).slice();
  }

  /** The reference's snapped screen position of each vertex of the triangle list: x, y in
   * pixels per vertex, NaN for vertices no drawn triangle uses. */
  referenceScreenXY(): Float64Array {
    const m = this.module,
      n = m._easel_reference_vertex_count();
    return new Float64Array(m.HEAPU8.buffer, m._easel_reference_screen_xy(), 2 * n).slice();
  }

  /** What the reference computed at pixel (x, y): null where no triangle covers it. */
  referenceProbe(x: number, y: number): { id: number; z: number; b: number[]; l: number[]; uv: number[] } | null {
    const p = this.module._malloc(10 * 8);
    try {
      if (this.module._easel_reference_probe(x, y, p) !== 0) return null;
      const v = Array.from(new Float64Array(this.module.HEAPU8.buffer, p, 10));
      return { id: v[0], z: v[1], b: v.slice(2, 5), l: v.slice(5, 8), uv: v.slice(8, 10) };
    } finally {
      this.module._free(p);
    }
  }

  /**
   * The error of the frame in colour buffer `target` (drawn by the C++ stages with
   * the current options) against the last reference picture. Draws the same frame
   * in the debug view 'triangles' into the other colour buffer, to see which
   * triangle won each pixel, then the frame again, so that depth(), overdraw() and
   * stats() are the measured frame's afterwards.
   */
  error(target: 0 | 1 = 0): {
    coverage: number;
    maxDiff: number;
    meanDiff: number;
    psnr: number;
    depthOrder: number;
    winnerDiffers: number;
    coverageDiffers: number;
    pixels: number;
  } {
    return this.errorFigures((out) => this.module._easel_error(target, out));
  }

  /** The same figures for any picture of the reference's size, with the same frame in the
   * 'triangles' view for the depth-order figures (without it they are -1). */
  pictureError(
    rgba: Uint8ClampedArray | Uint8Array,
    ids?: Uint8ClampedArray | Uint8Array,
  ): ReturnType<EaselCore['error']> {
    const bytes = this.referenceSize() * 4;
    if (rgba.length !== bytes || (ids && ids.length !== bytes))
      throw new Error(`pictureError: pictures must have ${bytes} bytes, the reference's size`);
    const pictures = [rgba, ids].map((a) => (a ? this.copyIn(a) : 0));
    try {
      return this.errorFigures((out) => this.module._easel_picture_error(pictures[0], pictures[1], out));
    } finally {
      for (const p of pictures) if (p) this.module._free(p);
    }
  }

  private referenceSize(): number {
    return this.module._easel_reference_width() * this.module._easel_reference_height();
  }

  private errorFigures(run: (out: number) => number): ReturnType<EaselCore['error']> {
    const p = this.module._malloc(8 * 8);
    try {
      this.check(run(p));
      const [coverage, maxDiff, meanDiff, psnr, depthOrder, winnerDiffers, coverageDiffers, pixels] = Array.from(
        new Float64Array(this.module.HEAPU8.buffer, p, 8),
      );
      return { coverage, maxDiff, meanDiff, psnr, depthOrder, winnerDiffers, coverageDiffers, pixels };
    } finally {
      this.module._free(p);
    }
  }
}
