// The frame a stage receives: what a stage written in JavaScript may read and write.
//
// A stage is an ES module whose default export takes the whole frame, once per frame:
//
//   export default function stage(frame) { ... }
//
// Every stream is one flat typed array over the renderer's own memory (no copies):
// vertex v's x, y, z are positions[3 * v], positions[3 * v + 1], positions[3 * v + 2].
// The methods that grow a list (addVertices, setVisibleCount, setDrawCount) may move
// every array: read frame.positions (and the others) again after calling one.
//
// This file is also what the code editor shows: each comment below is the completion
// and hover text of the field under it.

/** The stage: called once per frame with the whole frame. */
export default function stage(frame: StageFrame): void;

export interface StageFrame {
  // ---- The triangle list, in object space (read only) ----

  /** Object-space positions of the triangle list: x y z per list vertex (3 floats each). The object stage reads them. Read only. */
  readonly listPositions: Float32Array;
  /** Object-space unit normals of the triangle list: x y z per list vertex. Empty (length 0) when the shading needs no normals (wireframe, flat). Read only. */
  readonly listNormals: Float32Array;
  /** The model's own vertex colours, r g b in 0..1 per list vertex. Empty when the model has none. Read only. */
  readonly listColors: Float32Array;
  /** Texture coordinates u v per list vertex (2 floats). Empty when the shading needs none (only textured and bump do). Read only. */
  readonly listUVs: Float32Array;
  /** Three list vertex numbers per triangle: triangle t is indices[3t], indices[3t+1], indices[3t+2], counter-clockwise seen from its front. Read only. */
  readonly indices: Uint32Array;

  // ---- Vertex streams ----

  /** x y z per vertex (3 floats). Object space after the object stage, world space after world, view space after view (the eye at the origin, looking down -z). Each stage transforms it in place; clipping in the screen stage appends vertices. */
  positions: Float32Array;
  /** Unit normals, x y z per vertex, in the same space as positions. Empty (length 0) when the shading needs none (wireframe, flat). */
  normals: Float32Array;
  /** Colour r g b per vertex, each 0..1. Gouraud and textured: the lit colour the view stage writes and the raster stage interpolates. Empty when no stage needs it (flat shading of a model without colours). */
  colors: Float32Array;
  /** Texture coordinates u v per vertex (2 floats), 0..1 across the texture. Empty without textures. */
  uvs: Float32Array;
  /** Unit tangents x y z per vertex, in the same space as positions, for bump mapping. Empty otherwise. */
  tangents: Float32Array;

  // ---- Triangle streams ----

  /** Flat shading: the lit colour r g b (0..1) of list triangle t at faceColors[3t], [3t+1], [3t+2]. The view stage writes it for the visible triangles. */
  faceColors: Float32Array;
  /** The list triangles kept by the view stage (after back-face culling), in drawing order. Size it with setVisibleCount(n). */
  visible: Uint32Array;

  // ---- The screen stage's output ----

  /** x y per screen vertex (2 ints) in 24.8 fixed point: pixels times 256, rounded (Math.round(x * 256)). Origin at the top-left corner, y down; the centre of pixel (i, j) is at (256i + 128, 256j + 128). Every vertex a drawn triangle uses must stay inside the guard band, |x|, |y| < 2^14 pixels. */
  screenXY: Int32Array;
  /** Window depth per screen vertex: 0 at the near plane, 1 at the far plane (z/w * 0.5 + 0.5). */
  screenZ: Float32Array;
  /** 1/w per screen vertex (w of the clip-space position, positive): interpolate attribute/w and 1/w for perspective-correct attributes. */
  screenInvW: Float32Array;
  /** Three screen vertex numbers per drawn triangle, in drawing order: triangle i is drawTris[3i], [3i+1], [3i+2]. Size it with setDrawCount(n). */
  drawTris: Uint32Array;
  /** For each drawn triangle, the list triangle it came from (to find its faceColors). */
  drawIds: Uint32Array;

  // ---- The framebuffer ----

  /** The framebuffer: width * height pixels, row by row from the top; pixel (x, y) is color[y * width + x]. One Uint32 per pixel, RGBA8 with R in the low byte (0xAABBGGRR); make one with rgba(r, g, b). */
  color: Uint32Array;
  /** Window depth per pixel (0 near, 1 far), cleared to 1 before each frame; same layout as color. null when the z-buffer is off. */
  depth: Float32Array | null;
  /** The scene's texture, or null without one. texels: RGBA8 (R in the low byte) row by row, (u, v) = (0, 0) the top-left corner of texel row 0 and texel (i, j) covering [i, i+1) x [j, j+1) in texel units; filter and wrap: how the reference samples it. Read only. */
  readonly texture: { readonly texels: Uint32Array; readonly width: number; readonly height: number; readonly filter: 'nearest' | 'bilinear'; readonly wrap: 'repeat' | 'clamp' } | null;
  /** One height in [0, 1] per texel of the texture (its luminance), same layout as texture.texels, for bump mapping. Empty without a texture. Read only. */
  readonly heightMap: Float32Array;
  /** Framebuffer width in pixels. */
  readonly width: number;
  /** Framebuffer height in pixels. */
  readonly height: number;

  // ---- Matrices, camera, lights ----

  /** World to view space (the camera's look-at): 16 floats, column-major, element (row r, column c) at [4c + r]; the translation is [12], [13], [14]. */
  readonly viewMatrix: Float32Array;
  /** View to clip space (perspective or orthographic): 16 floats, column-major. Multiply (x, y, z, 1) to get clip x y z w. */
  readonly projMatrix: Float32Array;
  /** The camera, in world space. */
  readonly camera: StageCamera;
  /** The surface's material for lighting. */
  readonly material: StageMaterial;
  /** The lights, in view space (at most 4). */
  readonly lights: StageLight[];
  /** The scene's objects: each a range of vertices with its own object and world transforms. */
  readonly objects: StageObject[];

  // ---- Options of this frame ----

  /** How the frame is shaded. */
  readonly shading: 'wireframe' | 'flat' | 'gouraud' | 'phong' | 'textured' | 'bump';
  /** Whether the z-buffer is on (then depth is not null). */
  readonly zbuffer: boolean;
  /** Whether the view stage should drop back faces. */
  readonly cull: boolean;
  /** The first setPixel outside the framebuffer in this stage, if any: the contract check reports it. */
  readonly pixelFault: PixelFault | null;

  // ---- Counts ----

  /** Vertices in the vertex streams: positions.length / 3 (the list's, plus any a stage added). */
  readonly vertexCount: number;
  /** Triangles in the list: indices.length / 3. */
  readonly triangleCount: number;
  /** Entries in visible. */
  readonly visibleCount: number;
  /** Drawn triangles: drawIds.length. */
  readonly drawCount: number;

  // ---- Growing the lists ----

  /** Makes room for n more vertices in every vertex stream; returns the number of the first new one. Moves the arrays: read them again after. */
  addVertices(n: number): number;
  /** Sizes visible to n entries. Moves the arrays: read them again after. */
  setVisibleCount(n: number): void;
  /** Sizes the screen streams (screenXY, screenZ, screenInvW) to the vertex count and the draw lists (drawTris, drawIds) to n triangles. Moves the arrays: read them again after. */
  setDrawCount(n: number): void;

  // ---- Accessors (one call per element: clear, and slower than the arrays) ----

  /** The three vertices of list triangle t, x y z each, into out[0..8], from positions. */
  getTriangleCoords(t: number, out: Float32Array | number[]): void;
  /** Vertex v's x y z into out[0..2], from positions. */
  getVertex(v: number, out: Float32Array | number[]): void;
  /** Sets vertex v's position to x, y, z. */
  setVertex(v: number, x: number, y: number, z: number): void;
  /** Drawn triangle i: for each of its vertices x and y in pixels, window z and 1/w, into out[0..11]. */
  getScreenTriangle(i: number, out: Float32Array | number[]): void;
  /** A framebuffer colour from r, g, b in 0..1: RGBA8, R in the low byte, opaque, rounded as the reference rounds. */
  rgba(r: number, g: number, b: number): number;
  /** Writes pixel (x, y) with an rgba() colour; outside the framebuffer it writes nothing and the contract check says so. */
  setPixel(x: number, y: number, rgba: number): void;
}

export interface StageCamera {
  /** Where the eye is, world space: x y z. */
  readonly eye: Float32Array;
  /** The point the eye looks at, world space: x y z. */
  readonly target: Float32Array;
  /** Which way is up, world space: x y z. */
  readonly up: Float32Array;
  /** Vertical field of view in degrees (perspective). */
  readonly fovY: number;
  /** Distance from the eye to the near plane, in world units (view space: z = -near). */
  readonly near: number;
  /** Distance from the eye to the far plane, in world units (view space: z = -far). */
  readonly far: number;
  /** Perspective or orthographic projection. */
  readonly projection: 'perspective' | 'orthographic';
}

export interface StageMaterial {
  /** The surface colour r g b, each 0..1. */
  readonly albedo: Float32Array;
  /** Ambient coefficient ka: the share of the albedo seen without any light. */
  readonly ambient: number;
  /** Diffuse coefficient kd (Lambert: kd * max(N.L, 0) * albedo). */
  readonly diffuse: number;
  /** Specular coefficient ks (Phong: ks * max(R.V, 0)^shininess). */
  readonly specular: number;
  /** Phong exponent n: larger is a smaller, sharper highlight. */
  readonly shininess: number;
}

export interface StageLight {
  /** A directional light (the sun: one direction everywhere) or a point light. */
  readonly kind: 'directional' | 'point';
  /** View space. Directional: the unit direction towards the light. Point: the light's position. */
  readonly vector: Float32Array;
  /** The light's colour r g b, each 0..1. */
  readonly color: Float32Array;
}

export interface StageObject {
  /** The object's first vertex in the vertex streams. */
  readonly firstVertex: number;
  /** How many vertices the object has, from firstVertex on. */
  readonly vertexCount: number;
  /** The object's own transform (scale, rotation, translation), applied to the list's positions by the object stage. 16 floats, column-major. Normals take the inverse transpose of its 3x3 part. */
  readonly objectMatrix: Float32Array;
  /** Object to world space: where the object is in the scene. Rigid (rotation and translation): normals take the same rotation. 16 floats, column-major. */
  readonly worldMatrix: Float32Array;
  /** The object transform's scale along x, y, z (objectMatrix is made of scale, rotate and translate). */
  readonly scale: Float32Array;
  /** The object transform's rotation: degrees about the x, then the y, then the z axis of object space, so R = Rz Ry Rx (right-handed: counter-clockwise looking down each axis towards the origin). */
  readonly rotate: Float32Array;
  /** The object transform's translation x y z, applied last: objectMatrix = T Rz Ry Rx S. */
  readonly translate: Float32Array;
  /** The world transform's rotation: degrees about the world's x, then y, then z axis, so about the scene's origin. */
  readonly worldRotate: Float32Array;
  /** The world transform's translation x y z, applied after its rotation: worldMatrix = T Rz Ry Rx. */
  readonly worldTranslate: Float32Array;
}

export interface PixelFault {
  /** The column setPixel was given. */
  readonly x: number;
  /** The row setPixel was given. */
  readonly y: number;
}
