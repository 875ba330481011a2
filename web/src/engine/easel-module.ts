// The WebAssembly module as TypeScript sees it: one typed signature for every
// function of the C API (wasm/src/api.h, where each is described), and the parts of
// the Emscripten runtime the engine uses. Pointers are byte offsets into HEAPU8.
// tests/unit/c-api.test.ts checks that this interface, api.h and the built
// module's exports name the same functions with the same numbers of arguments.

type Pointer = number;

export interface EaselModule {
  HEAPU8: Uint8Array<ArrayBufferLike>; // over a SharedArrayBuffer in the shared-memory build
  HEAPU32: Uint32Array<ArrayBufferLike>;
  HEAPF32: Float32Array<ArrayBufferLike>;
  _malloc(bytes: number): Pointer;
  _free(pointer: Pointer): void;
  UTF8ToString(pointer: Pointer): string;
  stringToUTF8(text: string, pointer: Pointer, maxBytes: number): void;
  lengthBytesUTF8(text: string): number;

  // Errors
  _easel_last_error(): Pointer;

  // The scene: shapes, models, meshes and objects
  _easel_load_shape(name: Pointer, tessellation: number): number;
  _easel_load_model(bytes: Pointer, size: number): number;
  _easel_last_warnings(): Pointer;
  _easel_mesh_vertex_count(): number;
  _easel_mesh_triangle_count(): number;
  _easel_mesh_positions(): Pointer;
  _easel_mesh_normals(): Pointer;
  _easel_mesh_colors(): Pointer;
  _easel_mesh_uvs(): Pointer;
  _easel_mesh_indices(): Pointer;
  _easel_load_mesh(
    positions: Pointer,
    vertices: number,
    indices: Pointer,
    triangles: number,
    normals: Pointer,
    colors: Pointer,
    uvs: Pointer,
  ): number;
  _easel_object_count(): number;
  _easel_add_object(): number;
  _easel_set_object_transform(object: number, scale: Pointer, rotate: Pointer, translate: Pointer): number;
  _easel_set_world_transform(object: number, rotate: Pointer, translate: Pointer): number;
  _easel_scene_bounds(out: Pointer): void;

  // Options, between frames
  _easel_set_size(width: number, height: number): number;
  _easel_set_shading(s: number): number;
  _easel_set_raster(r: number): number;
  _easel_set_debug(d: number): number;
  _easel_set_zbuffer(on: number): number;
  _easel_set_depth(mode: number): number;
  _easel_set_threads(threads: number): number;
  _easel_available_threads(): number;
  _easel_set_cull(on: number): number;
  _easel_set_background(rgba: number): number;
  _easel_set_camera(
    eye: Pointer,
    target: Pointer,
    up: Pointer,
    fovY: number,
    orthoHeight: number,
    near: number,
    far: number,
    projection: number,
  ): number;
  _easel_set_material(albedo: Pointer, ambient: number, diffuse: number, specular: number, shininess: number): number;
  _easel_set_lights(data: Pointer, count: number): number;
  _easel_set_texture_rgba(rgba: Pointer, width: number, height: number): number;
  _easel_set_sampler(filter: number, wrap: number): number;

  // Frames: begin, the stages in order, end; or all at once
  _easel_frame_begin(target: number): number;
  _easel_run_stage(stage: number): number;
  _easel_run_model_view(): number;
  _easel_frame_end(): number;
  _easel_frame_begin_outside(target: number): number;
  _easel_render(target: number): number;

  // The framebuffers and the last frame's figures
  _easel_color_buffer(target: number): Pointer;
  _easel_frame_color(): Pointer;
  _easel_depth_buffer(): Pointer;
  _easel_overdraw_buffer(): Pointer;
  _easel_width(): number;
  _easel_height(): number;
  _easel_stat_triangles_in(): number;
  _easel_stat_triangles_drawn(): number;
  _easel_stat_pixels_written(): number;
  _easel_stat_allocations(): number;
  _easel_stat_streams(): number;
  _easel_stat_stream_bytes(): number;
  _easel_stat_threads(): number;
  _easel_heap_bytes(): number;
  _easel_frame_clear_ms(): number;

  // The frame's streams and constants, for stages written in JavaScript
  _easel_frame_stream(id: number): Pointer;
  _easel_frame_stream_length(id: number): number;
  _easel_frame_stream_resize(id: number, n: number): Pointer;
  _easel_frame_matrix(which: number): Pointer;
  _easel_frame_object_count(): number;
  _easel_frame_object_first_vertex(i: number): number;
  _easel_frame_object_vertex_count(i: number): number;
  _easel_frame_object_transform(i: number, out: Pointer): number;
  _easel_frame_light(i: number, out: Pointer): number;
  _easel_frame_texels(): Pointer;
  _easel_frame_height_map(): Pointer;
  _easel_frame_material(out: Pointer): void;
  _easel_frame_camera(out: Pointer): void;
  _easel_check_stage(stage: number): number;

  // The screen stage's output, for renderers outside the module
  _easel_screen_vertex_count(): number;
  _easel_draw_count(): number;
  _easel_draw_tris(): Pointer;
  _easel_draw_ids(): Pointer;
  _easel_screen_xy(): Pointer;
  _easel_face_colors(): Pointer;
  _easel_vertex_colors(): Pointer;

  // Textures
  _easel_make_texture(name: Pointer, size: number): number;
  _easel_texture_texels(): Pointer;
  _easel_texture_width(): number;
  _easel_texture_height(): number;
  _easel_texture_sampler(): number;
  _easel_scene_version(which: number): number;

  // gzip on its own
  _easel_gunzip(bytes: Pointer, size: number, max_bytes: number): number;
  _easel_gunzip_result(): Pointer;

  // The exact reference and the error of a picture against it
  _easel_reference_render(): number;
  _easel_reference_color(): Pointer;
  _easel_reference_depth(): Pointer;
  _easel_reference_coverage(): Pointer;
  _easel_reference_ids(): Pointer;
  _easel_reference_width(): number;
  _easel_reference_height(): number;
  _easel_reference_vertex_count(): number;
  _easel_reference_screen_xy(): Pointer;
  _easel_reference_probe(x: number, y: number, out: Pointer): number;
  _easel_picture_error(picture: Pointer, ids: Pointer, out: Pointer): number;
  _easel_error(target: number, out: Pointer): number;

  // The pixel inspector
  _easel_inspect(x: number, y: number): Pointer;
}
