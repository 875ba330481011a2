// The WebGL2 baseline as an application writes it: the model's vertex positions,
// normals and indices in static buffers, uploaded once for each new geometry (the
// core's scene version says when); per object its model-view and normal matrices
// as uniforms, and the transforms in the vertex shader; Gouraud lighting there with
// the pipeline's Phong model; one drawElements per object; a frame closed by reading
// back one pixel, which waits for the GPU to finish it. It draws on a canvas of its
// own and never touches the pipeline's framebuffer, so it pays for no copy into it
// and no putImageData.
//
// Compare webgl2-raster.ts, the pipeline's own triangle list on the GPU, read back
// whole into the pipeline's frame every frame: the renderer that slots into the
// pipeline, where this one is what a user of WebGL2 would write.
//
// It takes from the module (its own EaselCore) what the pipeline would draw with:
// the mesh, and an "outside" frame's camera, projection with its fitted near and
// far, lights and material, taken when the scene is posed (pose()), as an
// application keeps its matrices until something moves. Gouraud only: the depth
// test and back-face culling as the pipeline's, the same pixel rules (pixel centres,
// no multisampling).
import type { EaselCore } from '../core';
import { StageFrame } from '../worker/stage-frame';
import {
  LIGHTING_UNIFORMS,
  LightingUniforms,
  flippedProjection,
  linkProgram,
  objectTransforms,
  type Program,
} from './webgl2-gl';
import { ATTRIBUTE, appShaderSources } from './webgl2-shaders';

const UNIFORMS = ['uModelView', 'uProjection', 'uNormalMatrix', ...LIGHTING_UNIFORMS] as const;

/** How the scene is drawn: the pipeline's options that matter here. */
export interface AppLook {
  zbuffer: boolean;
  cull: boolean;
  /** r, g, b, 0 to 255. */
  background: number[];
}

/** The model as uploaded: one vertex array over static buffers. */
interface Model {
  version: number;
  vao: WebGLVertexArrayObject;
  buffers: WebGLBuffer[];
  indexCount: number;
  hasColors: boolean;
}

export class WebGL2App {
  readonly canvas: OffscreenCanvas;
  /** How many buffers were filled (bufferData) since it was made: a steady scene adds none. */
  uploads = 0;
  private readonly gl: WebGL2RenderingContext;
  private readonly program: Program<(typeof UNIFORMS)[number]>;
  private readonly lighting = new LightingUniforms();
  private frame: StageFrame | null = null;
  private model: Model | null = null;
  private look: AppLook = { zbuffer: true, cull: true, background: [0, 0, 0] };
  // Per object, taken at pose(): 16 floats of model-view and 9 of normal matrix each.
  private modelViews = new Float32Array(0);
  private normalMatrices = new Float32Array(0);
  private objects = 0;
  private readonly transforms = {
    modelView: new Float32Array(16),
    viewWorld: new Float32Array(16),
    normalMatrix: new Float32Array(9),
  };
  private readonly projection = new Float32Array(16);
  private readonly pixel = new Uint8Array(4);

  constructor() {
    if (typeof OffscreenCanvas === 'undefined') throw new Error('webgl2-app: this browser has no OffscreenCanvas');
    this.canvas = new OffscreenCanvas(1, 1);
    // No multisampling: a pixel is covered when its centre is, as in the pipeline.
    const gl = this.canvas.getContext('webgl2', { antialias: false, alpha: false, depth: true });
    if (!gl) throw new Error('webgl2-app: this browser gives no WebGL2 context');
    this.gl = gl;
    this.program = linkProgram(gl, appShaderSources(), UNIFORMS, 'webgl2-app');
  }

  /** Takes the scene of `core` as it is now: its size, the model (uploaded again only
   * when its geometry changed), each object's transforms, the camera, lights and material. */
  pose(core: EaselCore, look: AppLook): void {
    const gl = this.gl;
    if (gl.isContextLost()) throw new Error('webgl2-app: the WebGL2 context was lost');
    this.look = look;
    this.canvas.width = core.width;
    this.canvas.height = core.height;
    const frame = (this.frame ??= new StageFrame(core));
    core.beginOutsideFrame(0);
    try {
      frame.refresh({ shading: 'gouraud', ...look });
      this.upload(core, frame);
      this.takeTransforms(frame);
      const u = this.program.uniforms;
      gl.useProgram(this.program.program);
      gl.uniformMatrix4fv(u.uProjection, false, flippedProjection(this.projection, frame.projMatrix));
      this.lighting.set(gl, u, frame);
      // Without model colours every vertex has the material's albedo (view.cpp, light_vertices).
      const albedo = frame.material.albedo;
      if (!this.model!.hasColors) gl.vertexAttrib3f(ATTRIBUTE.albedo, albedo[0], albedo[1], albedo[2]);
    } finally {
      core.endFrame();
    }
  }

  /** The triangles a frame submits: the mesh's, once per object. */
  get triangles(): number {
    return this.model ? (this.objects * this.model.indexCount) / 3 : 0;
  }

  /** Draws one frame and waits for it: a one-pixel read-back ends it. */
  draw(): void {
    const gl = this.gl;
    const model = this.model;
    if (!model) throw new Error('webgl2-app: nothing to draw before pose()');
    this.setState();
    const u = this.program.uniforms;
    gl.useProgram(this.program.program);
    gl.bindVertexArray(model.vao);
    for (let i = 0; i < this.objects; i++) {
      gl.uniformMatrix4fv(u.uModelView, false, this.modelViews, 16 * i, 16);
      gl.uniformMatrix3fv(u.uNormalMatrix, false, this.normalMatrices, 9 * i, 9);
      gl.drawElements(gl.TRIANGLES, model.indexCount, gl.UNSIGNED_INT, 0);
    }
    gl.bindVertexArray(null);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.pixel);
  }

  /** One frame's whole picture, read back: RGBA8, row 0 at the top (the projection's flip). */
  picture(): Uint8ClampedArray {
    this.draw();
    const { width, height } = this.canvas;
    const rgba = new Uint8ClampedArray(width * height * 4);
    this.gl.readPixels(0, 0, width, height, this.gl.RGBA, this.gl.UNSIGNED_BYTE, rgba);
    return rgba;
  }

  /** The mesh in static buffers, when its geometry is new. Normals are the mesh's, or
   * (a mesh without) those the core computed from its faces for the list. */
  private upload(core: EaselCore, frame: StageFrame): void {
    const version = core.sceneVersion('geometry');
    if (this.model?.version === version) return;
    const m = core.module;
    const vertices = m._easel_mesh_vertex_count();
    if (frame.objects.some((o) => o.vertexCount !== vertices))
      throw new Error('webgl2-app: it draws scenes whose objects all show one mesh');
    const floats = (ptr: number, n: number) => new Float32Array(core.memory, ptr, n);
    const meshNormals = m._easel_mesh_normals();
    const normals = meshNormals ? floats(meshNormals, 3 * vertices) : frame.listNormals.subarray(0, 3 * vertices);
    if (normals.length !== 3 * vertices) throw new Error('webgl2-app: the frame has no normals: it draws Gouraud only');
    const colors = m._easel_mesh_colors();
    const gl = this.gl;
    if (this.model) this.release(this.model);
    const vao = gl.createVertexArray()!;
    gl.bindVertexArray(vao);
    const buffers: WebGLBuffer[] = [];
    const attribute = (location: number, data: Float32Array) => {
      buffers.push(this.fill(gl.ARRAY_BUFFER, data));
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, 3, gl.FLOAT, false, 0, 0);
    };
    attribute(ATTRIBUTE.position, floats(m._easel_mesh_positions(), 3 * vertices));
    attribute(ATTRIBUTE.normal, normals);
    if (colors) attribute(ATTRIBUTE.albedo, floats(colors, 3 * vertices));
    else gl.disableVertexAttribArray(ATTRIBUTE.albedo);
    const indexCount = 3 * m._easel_mesh_triangle_count();
    buffers.push(this.fill(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(core.memory, m._easel_mesh_indices(), indexCount)));
    gl.bindVertexArray(null);
    this.model = { version, vao, buffers, indexCount, hasColors: colors !== 0 };
  }

  private fill(target: number, data: ArrayBufferView): WebGLBuffer {
    const gl = this.gl;
    const buffer = gl.createBuffer()!;
    gl.bindBuffer(target, buffer);
    gl.bufferData(target, data, gl.STATIC_DRAW);
    this.uploads++;
    return buffer;
  }

  private release(model: Model): void {
    this.gl.deleteVertexArray(model.vao);
    for (const b of model.buffers) this.gl.deleteBuffer(b);
  }

  /** Each object's model-view and normal matrices, kept until the next pose(). */
  private takeTransforms(frame: StageFrame): void {
    this.objects = frame.objects.length;
    if (this.modelViews.length !== 16 * this.objects) {
      this.modelViews = new Float32Array(16 * this.objects);
      this.normalMatrices = new Float32Array(9 * this.objects);
    }
    for (let i = 0; i < this.objects; i++) {
      objectTransforms(frame, i, this.transforms);
      this.modelViews.set(this.transforms.modelView, 16 * i);
      this.normalMatrices.set(this.transforms.normalMatrix, 9 * i);
    }
  }

  private setState(): void {
    const gl = this.gl;
    const [r, g, b] = this.look.background;
    gl.viewport(0, 0, this.canvas.width, this.canvas.height);
    gl.clearColor(r / 255, g / 255, b / 255, 1);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    if (this.look.zbuffer) {
      gl.enable(gl.DEPTH_TEST);
      gl.depthFunc(gl.LESS); // strictly less: on equal depth the first drawn keeps the pixel
    } else gl.disable(gl.DEPTH_TEST);
    if (this.look.cull) gl.enable(gl.CULL_FACE);
    else gl.disable(gl.CULL_FACE);
    gl.cullFace(gl.BACK);
    gl.frontFace(gl.CW); // counter-clockwise seen from the eye, made clockwise by the flip in y
  }
}
