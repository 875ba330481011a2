// The WebGL2 baseline: the renderer a user would otherwise pick. It draws the same
// triangles with the same camera, lights, material and texture as the pipeline,
// on the browser's GPU (headless Chromium runs WebGL2 on SwiftShader, its own
// optimised CPU renderer), and reads the picture back into the frame's colour
// buffer, so presenting, pixels(), bench() and the error figures treat it as any
// other raster variant.
//
// It replaces the whole pipeline, not only the raster stage: a GPU transforms,
// clips and rasterizes by its own rules, and those rules are what it is measured
// for. What it takes from the module: the triangle list (uploaded again only when
// the scene changes) and, every frame, the frame's matrices and lights, which an
// "outside" frame (easel_frame_begin_outside) sets without filling any stream.
//
// What it does differently, by design:
// - the 'overdraw' view counts fragments by additive blending, so counts stop at 255;
// - bump mapping is Phong with the texture as albedo (no height map);
// - no student stage runs in its frames;
// - the read-back (readPixels) is part of its frame time, as our presentation
//   copy is part of ours.
//
// WebGL2 as an application would use it, on a canvas of its own with nothing read
// back but a pixel, is the other baseline: webgl2-app.ts.
import type { EaselCore } from '../core';
import { StageFrame } from '../worker/stage-frame';
import type { FrameLook } from '../worker/stage-slots';
import {
  LIGHTING_UNIFORMS,
  LightingUniforms,
  flippedProjection,
  linkProgram,
  objectTransforms,
  type Program,
} from './webgl2-gl';
import { ATTRIBUTE, FACE_MODES, shaderSources, type Mode } from './webgl2-shaders';

const LINE_COLOR = [0xe8 / 255, 0xe0 / 255, 0xd8 / 255]; // the wireframe's (raster/wire.cpp)
const UNIFORMS = [
  'uModelView',
  'uProjection',
  'uNormalMatrix',
  'uOrthographic',
  ...LIGHTING_UNIFORMS,
  'uTexture',
  'uHasTexture',
  'uLineColor',
] as const;
type Uniforms = Program<(typeof UNIFORMS)[number]>['uniforms'];

/** The scene as uploaded: one vertex array, and each object's range of list triangles. */
interface Geometry {
  key: string;
  vao: WebGLVertexArrayObject;
  buffers: WebGLBuffer[];
  faces: boolean; // the faces layout (drawArrays), or the list's own vertices (drawElements)
  firstTriangle: number[];
  triangleCount: number[];
  hasColors: boolean;
}

/** Which shader a frame needs, from its shading and debug view. */
export function glMode(shading: string, debug: string): Mode {
  if (debug === 'triangles') return 'TRIANGLES';
  if (debug === 'depth') return 'DEPTH';
  if (debug === 'normals') return 'NORMALS';
  if (debug === 'overdraw') return 'OVERDRAW';
  const modes: Record<string, Mode> = {
    wireframe: 'WIRE',
    flat: 'FLAT',
    gouraud: 'GOURAUD',
    phong: 'PHONG',
    textured: 'TEXTURED',
    bump: 'BUMP',
  };
  return modes[shading];
}

export class WebGL2Raster {
  private canvas: OffscreenCanvas | null = null;
  private gl: WebGL2RenderingContext | null = null;
  private frame: StageFrame | null = null;
  private readonly programs = new Map<Mode, Program<(typeof UNIFORMS)[number]>>();
  private geometry: Geometry | null = null;
  private texture: WebGLTexture | null = null;
  private textureVersion = -1;
  private readBack: Uint8Array | null = null;
  private counts: Uint8Array | null = null; // the overdraw view's read-back

  // Per-frame numbers, in arrays made once (house rule 1).
  private readonly transforms = {
    modelView: new Float32Array(16),
    viewWorld: new Float32Array(16),
    normalMatrix: new Float32Array(9),
  };
  private readonly projection = new Float32Array(16);
  private readonly lighting = new LightingUniforms();

  /** Draws the current scene into colour buffer `target` on `background` (RGBA8,
   * R in the low byte). Returns the triangles submitted. */
  draw(core: EaselCore, target: 0 | 1, look: FrameLook, background: number): number {
    const gl = this.context(core.width, core.height);
    const frame = (this.frame ??= new StageFrame(core));
    core.beginOutsideFrame(target);
    try {
      frame.refresh(look);
      const mode = glMode(look.shading, core.debug);
      const geometry = this.upload(gl, frame, core.sceneVersion('geometry'), mode);
      const program = this.program(gl, mode);
      gl.useProgram(program.program);
      this.setFrameUniforms(gl, program.uniforms, frame, mode, geometry.hasColors);
      this.bindTexture(gl, core, program.uniforms, mode);
      this.setState(gl, look, background, mode);
      gl.bindVertexArray(geometry.vao);
      let submitted = 0;
      for (let i = 0; i < geometry.firstTriangle.length && i < frame.objects.length; i++) {
        this.setObjectUniforms(gl, program.uniforms, frame, i);
        const first = geometry.firstTriangle[i],
          count = geometry.triangleCount[i];
        if (geometry.faces) gl.drawArrays(gl.TRIANGLES, 3 * first, 3 * count);
        else gl.drawElements(gl.TRIANGLES, 3 * count, gl.UNSIGNED_INT, 12 * first);
        submitted += count;
      }
      gl.bindVertexArray(null);
      // Reading the picture back waits for the GPU to finish it: the frame's true cost.
      if (mode === 'OVERDRAW') this.readCounts(gl, core);
      else gl.readPixels(0, 0, core.width, core.height, gl.RGBA, gl.UNSIGNED_BYTE, this.colorBytes(core, target));
      return submitted;
    } finally {
      core.endFrame();
    }
  }

  private context(width: number, height: number): WebGL2RenderingContext {
    if (this.gl?.isContextLost()) throw new Error('webgl2: the WebGL2 context was lost');
    if (!this.canvas || !this.gl) {
      if (typeof OffscreenCanvas === 'undefined')
        throw new Error('webgl2: this browser has no OffscreenCanvas in workers');
      this.canvas = new OffscreenCanvas(width, height);
      // No multisampling: a pixel is covered when its centre is, as in the pipeline.
      const gl = this.canvas.getContext('webgl2', {
        antialias: false,
        alpha: false,
        depth: true,
        preserveDrawingBuffer: true,
      });
      if (!gl) throw new Error('webgl2: this browser gives no WebGL2 context to workers');
      this.gl = gl;
    }
    if (this.canvas.width !== width || this.canvas.height !== height) {
      this.canvas.width = width;
      this.canvas.height = height;
    }
    this.gl.viewport(0, 0, width, height);
    return this.gl;
  }

  // ---- Geometry ---------------------------------------------------------------

  /** The scene's vertex array for this mode's layout, uploaded again only when the list changed. */
  private upload(gl: WebGL2RenderingContext, frame: StageFrame, version: number, mode: Mode): Geometry {
    const faces = FACE_MODES.includes(mode);
    const key = `${version}:${faces}:${frame.listNormals.length}:${frame.listUVs.length}:${frame.listColors.length}:${frame.objects.length}`;
    if (this.geometry?.key === key) return this.geometry;
    if (this.geometry) this.release(gl, this.geometry);
    const vao = gl.createVertexArray()!;
    gl.bindVertexArray(vao);
    const buffers: WebGLBuffer[] = [];
    const attribute = (location: number, data: Float32Array, size: number) => {
      if (!data.length) return gl.disableVertexAttribArray(location);
      const buffer = gl.createBuffer()!;
      buffers.push(buffer);
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, size, gl.FLOAT, false, 0, 0);
    };
    if (faces) {
      const f = faceAttributes(frame.listPositions, frame.listColors, frame.indices);
      attribute(ATTRIBUTE.position, f.position, 3);
      attribute(ATTRIBUTE.centroid, f.centroid, 3);
      attribute(ATTRIBUTE.normal, f.normal, 3);
      attribute(ATTRIBUTE.albedo, f.albedo, 3);
      attribute(ATTRIBUTE.uv, new Float32Array(0), 2);
    } else {
      attribute(ATTRIBUTE.position, frame.listPositions, 3);
      attribute(ATTRIBUTE.centroid, new Float32Array(0), 3);
      attribute(ATTRIBUTE.normal, frame.listNormals, 3);
      attribute(ATTRIBUTE.albedo, frame.listColors, 3);
      attribute(ATTRIBUTE.uv, frame.listUVs, 2);
      const elements = gl.createBuffer()!;
      buffers.push(elements);
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, elements);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, frame.indices, gl.STATIC_DRAW);
    }
    gl.bindVertexArray(null);
    const { firstTriangle, triangleCount } = objectTriangles(frame);
    this.geometry = { key, vao, buffers, faces, firstTriangle, triangleCount, hasColors: frame.listColors.length > 0 };
    return this.geometry;
  }

  private release(gl: WebGL2RenderingContext, g: Geometry): void {
    gl.deleteVertexArray(g.vao);
    for (const b of g.buffers) gl.deleteBuffer(b);
  }

  // ---- Programs and uniforms ----------------------------------------------------

  private program(gl: WebGL2RenderingContext, mode: Mode): Program<(typeof UNIFORMS)[number]> {
    const known = this.programs.get(mode);
    if (known) return known;
    const made = linkProgram(gl, shaderSources(mode), UNIFORMS, mode);
    this.programs.set(mode, made);
    return made;
  }

  private setFrameUniforms(
    gl: WebGL2RenderingContext,
    u: Uniforms,
    frame: StageFrame,
    mode: Mode,
    hasColors: boolean,
  ): void {
    gl.uniformMatrix4fv(u.uProjection, false, flippedProjection(this.projection, frame.projMatrix));
    gl.uniform1i(u.uOrthographic, frame.camera.projection === 'orthographic' ? 1 : 0);
    this.lighting.set(gl, u, frame);
    const m = frame.material;
    gl.uniform3f(u.uLineColor, LINE_COLOR[0], LINE_COLOR[1], LINE_COLOR[2]);
    // Without model colours every vertex has the material's albedo; textured is lit
    // in white and takes its colour from the texture (view.cpp, light_vertices).
    if (!hasColors) {
      if (mode === 'TEXTURED') gl.vertexAttrib3f(ATTRIBUTE.albedo, 1, 1, 1);
      else gl.vertexAttrib3f(ATTRIBUTE.albedo, m.albedo[0], m.albedo[1], m.albedo[2]);
    }
  }

  /** Object i's transforms: view * world * object for points, and its normal matrix. */
  private setObjectUniforms(gl: WebGL2RenderingContext, u: Uniforms, frame: StageFrame, i: number): void {
    objectTransforms(frame, i, this.transforms);
    gl.uniformMatrix4fv(u.uModelView, false, this.transforms.modelView);
    gl.uniformMatrix3fv(u.uNormalMatrix, false, this.transforms.normalMatrix);
  }

  private bindTexture(gl: WebGL2RenderingContext, core: EaselCore, u: Uniforms, mode: Mode): void {
    const textured = mode === 'TEXTURED' || mode === 'BUMP';
    const texture = core.texture();
    const { width, height } = texture;
    const has = textured && width > 0 && height > 0;
    gl.uniform1i(u.uHasTexture, has ? 1 : 0);
    if (!has) return;
    gl.activeTexture(gl.TEXTURE0);
    if (!this.texture) this.texture = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    const version = core.sceneVersion('texture');
    if (version !== this.textureVersion) {
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, core.texels());
      this.textureVersion = version;
    }
    // The sampler as the pipeline's (texture_sample.h): no mipmaps.
    const filter = texture.filter === 'bilinear' ? gl.LINEAR : gl.NEAREST;
    const wrap = texture.wrap === 'clamp' ? gl.CLAMP_TO_EDGE : gl.REPEAT;
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, filter);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, filter);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, wrap);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, wrap);
    gl.uniform1i(u.uTexture, 0);
  }

  private setState(gl: WebGL2RenderingContext, look: FrameLook, bg: number, mode: Mode): void {
    const counting = mode === 'OVERDRAW';
    if (counting) gl.clearColor(0, 0, 0, 0);
    else gl.clearColor((bg & 0xff) / 255, ((bg >>> 8) & 0xff) / 255, ((bg >>> 16) & 0xff) / 255, 1);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    if (counting) {
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.ONE, gl.ONE);
    } else gl.disable(gl.BLEND);
    // Wireframe draws every edge, hidden ones too, as the pipeline's does; the
    // overdraw view counts every fragment.
    if (look.zbuffer && mode !== 'WIRE' && !counting) {
      gl.enable(gl.DEPTH_TEST);
      gl.depthFunc(gl.LESS); // strictly less: on equal depth the first drawn keeps the pixel
    } else gl.disable(gl.DEPTH_TEST);
    if (look.cull) gl.enable(gl.CULL_FACE);
    else gl.disable(gl.CULL_FACE);
    gl.cullFace(gl.BACK);
    gl.frontFace(gl.CW); // counter-clockwise seen from the eye, made clockwise by the flip in y
  }

  /** The overdraw view: the counts (red) read back into the frame's overdraw buffer,
   * which the frame's end turns into the heat map. */
  private readCounts(gl: WebGL2RenderingContext, core: EaselCore): void {
    const n = core.width * core.height;
    if (this.counts?.length !== 4 * n) this.counts = new Uint8Array(4 * n);
    gl.readPixels(0, 0, core.width, core.height, gl.RGBA, gl.UNSIGNED_BYTE, this.counts);
    const out = core.overdrawTarget();
    for (let p = 0; p < n; p++) out[p] = this.counts[4 * p];
  }

  /** Colour buffer `target` as bytes, viewed in place; made again only when it moved. */
  private colorBytes(core: EaselCore, target: 0 | 1): Uint8Array {
    const ptr = core.colorAddress(target),
      length = core.width * core.height * 4;
    const v = this.readBack;
    if (v && v.buffer === core.memory && v.byteOffset === ptr && v.length === length) return v;
    return (this.readBack = new Uint8Array(core.memory, ptr, length));
  }
}

/**
 * The faces layout: three vertices of its own per list triangle, each carrying the
 * triangle's centroid and its object-space normal (the cross product of its edges,
 * unnormalised: the vertex shader turns and normalises it), and the average of its
 * model colours when there are any: what flat shading lights (view.cpp, light_faces).
 */
export function faceAttributes(positions: Float32Array, colors: Float32Array, indices: Uint32Array) {
  const T = indices.length / 3;
  const position = new Float32Array(9 * T),
    centroid = new Float32Array(9 * T),
    normal = new Float32Array(9 * T);
  const albedo = new Float32Array(colors.length ? 9 * T : 0);
  for (let t = 0; t < T; t++) {
    const a = 3 * indices[3 * t],
      b = 3 * indices[3 * t + 1],
      c = 3 * indices[3 * t + 2];
    for (let k = 0; k < 3; k++) {
      position[9 * t + k] = positions[a + k];
      position[9 * t + 3 + k] = positions[b + k];
      position[9 * t + 6 + k] = positions[c + k];
    }
    const e1 = [positions[b] - positions[a], positions[b + 1] - positions[a + 1], positions[b + 2] - positions[a + 2]];
    const e2 = [positions[c] - positions[a], positions[c + 1] - positions[a + 1], positions[c + 2] - positions[a + 2]];
    const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    for (let k = 0; k < 3; k++) {
      const mid = (positions[a + k] + positions[b + k] + positions[c + k]) / 3;
      const col = colors.length ? (colors[a + k] + colors[b + k] + colors[c + k]) / 3 : 0;
      for (let corner = 0; corner < 3; corner++) {
        centroid[9 * t + 3 * corner + k] = mid;
        normal[9 * t + 3 * corner + k] = n[k];
        if (albedo.length) albedo[9 * t + 3 * corner + k] = col;
      }
    }
  }
  return { position, centroid, normal, albedo };
}

/** Each object's run of list triangles: the list holds objects one after another. */
function objectTriangles(frame: StageFrame): { firstTriangle: number[]; triangleCount: number[] } {
  const T = frame.indices.length / 3;
  const firstTriangle: number[] = [],
    triangleCount: number[] = [];
  let t = 0;
  for (const o of frame.objects) {
    const first = t;
    while (t < T && frame.indices[3 * t] < o.firstVertex + o.vertexCount) t++;
    firstTriangle.push(first);
    triangleCount.push(t - first);
  }
  return { firstTriangle, triangleCount };
}
