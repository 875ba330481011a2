// What both WebGL2 baselines share (webgl2-raster.ts, the pipeline's own triangles
// on the GPU; webgl2-app.ts, WebGL2 as an application uses it): building programs,
// the pipeline's lights and material as uniforms, and the 4 x 4 and normal matrices
// of an object, all in arrays made once (house rule 1).
import type { StageFrame } from '../worker/stage-frame';
import { MAX_LIGHTS } from './webgl2-shaders';

/** The uniforms of the lighting model (webgl2-shaders.ts, LIGHTING). */
export const LIGHTING_UNIFORMS = ['uLightCount', 'uLightKind', 'uLightVector', 'uLightColor', 'uMaterial'] as const;

export interface Program<U extends string> {
  program: WebGLProgram;
  uniforms: Record<U, WebGLUniformLocation | null>;
}

/** A linked program and its uniforms' locations; throws with the compiler's or linker's log, naming `what`. */
export function linkProgram<U extends string>(
  gl: WebGL2RenderingContext,
  sources: { vertex: string; fragment: string },
  uniforms: readonly U[],
  what: string,
): Program<U> {
  const program = gl.createProgram()!;
  gl.attachShader(program, compile(gl, gl.VERTEX_SHADER, sources.vertex, what));
  gl.attachShader(program, compile(gl, gl.FRAGMENT_SHADER, sources.fragment, what));
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS))
    throw new Error(`webgl2: the ${what} program does not link: ${gl.getProgramInfoLog(program)}`);
  const locations = Object.fromEntries(uniforms.map((u) => [u, gl.getUniformLocation(program, u)]));
  return { program, uniforms: locations as Record<U, WebGLUniformLocation | null> };
}

function compile(gl: WebGL2RenderingContext, kind: number, source: string, what: string): WebGLShader {
  const shader = gl.createShader(kind)!;
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
    const which = kind === gl.VERTEX_SHADER ? 'vertex' : 'fragment';
    throw new Error(`webgl2: the ${what} ${which} shader does not compile: ${gl.getShaderInfoLog(shader)}`);
  }
  return shader;
}

/** The frame's lights (view space) and material as the lighting model's uniforms. */
export class LightingUniforms {
  private readonly kind = new Int32Array(MAX_LIGHTS);
  private readonly vector = new Float32Array(3 * MAX_LIGHTS);
  private readonly color = new Float32Array(3 * MAX_LIGHTS);
  private readonly material = new Float32Array(4);

  set(gl: WebGL2RenderingContext, u: Program<(typeof LIGHTING_UNIFORMS)[number]>['uniforms'], frame: StageFrame): void {
    const lights = frame.lights;
    for (let i = 0; i < lights.length && i < MAX_LIGHTS; i++) {
      this.kind[i] = lights[i].kind === 'point' ? 1 : 0;
      this.vector.set(lights[i].vector, 3 * i);
      this.color.set(lights[i].color, 3 * i);
    }
    gl.uniform1i(u.uLightCount, Math.min(lights.length, MAX_LIGHTS));
    gl.uniform1iv(u.uLightKind, this.kind);
    gl.uniform3fv(u.uLightVector, this.vector);
    gl.uniform3fv(u.uLightColor, this.color);
    const m = frame.material;
    this.material[0] = m.ambient;
    this.material[1] = m.diffuse;
    this.material[2] = m.specular;
    this.material[3] = m.shininess;
    gl.uniform4fv(u.uMaterial, this.material);
  }
}

/** The frame's projection flipped in y: GL's row 0 is the bottom, and a read-back's
 * row 0 must be the pipeline's top row. The flip turns counter-clockwise faces
 * clockwise on screen, so the front face is gl.CW. */
export function flippedProjection(out: Float32Array, projection: Float32Array): Float32Array {
  out.set(projection);
  for (let i = 1; i < 16; i += 4) out[i] = -out[i];
  return out;
}

/** out = a * b, 4 x 4, column-major. */
export function multiply4(out: Float32Array, a: Float32Array, b: Float32Array): void {
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++)
      out[4 * c + r] = a[r] * b[4 * c] + a[4 + r] * b[4 * c + 1] + a[8 + r] * b[4 * c + 2] + a[12 + r] * b[4 * c + 3];
}

/**
 * Normals: the object transform's cofactor matrix with the sign of its determinant
 * (transform.h, normal_matrix: defined even for a scale of 0), then the rotation of
 * view * world, which is rigid and turns normals as it turns points.
 */
export function normalMatrix(out: Float32Array, viewWorld: Float32Array, object: Float32Array): void {
  const o = object;
  // Columns of the cofactor matrix: cross(m1, m2), cross(m2, m0), cross(m0, m1).
  const c00 = o[5] * o[10] - o[6] * o[9],
    c01 = o[6] * o[8] - o[4] * o[10],
    c02 = o[4] * o[9] - o[5] * o[8];
  const c10 = o[9] * o[2] - o[10] * o[1],
    c11 = o[10] * o[0] - o[8] * o[2],
    c12 = o[8] * o[1] - o[9] * o[0];
  const c20 = o[1] * o[6] - o[2] * o[5],
    c21 = o[2] * o[4] - o[0] * o[6],
    c22 = o[0] * o[5] - o[1] * o[4];
  const sign = o[0] * c00 + o[1] * c01 + o[2] * c02 < 0 ? -1 : 1; // det = m0 . cross(m1, m2)
  const v = viewWorld;
  for (let r = 0; r < 3; r++) {
    out[r] = sign * (v[r] * c00 + v[4 + r] * c01 + v[8 + r] * c02);
    out[3 + r] = sign * (v[r] * c10 + v[4 + r] * c11 + v[8 + r] * c12);
    out[6 + r] = sign * (v[r] * c20 + v[4 + r] * c21 + v[8 + r] * c22);
  }
}

/** Object i's transforms: view * world * object for points (into modelView), and its
 * normal matrix; viewWorld is scratch. */
export function objectTransforms(
  frame: StageFrame,
  i: number,
  out: { modelView: Float32Array; viewWorld: Float32Array; normalMatrix: Float32Array },
): void {
  const o = frame.objects[i];
  multiply4(out.viewWorld, frame.viewMatrix, o.worldMatrix);
  multiply4(out.modelView, out.viewWorld, o.objectMatrix);
  normalMatrix(out.normalMatrix, out.viewWorld, o.objectMatrix);
}
