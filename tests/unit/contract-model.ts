// The contract check after a student's stage (stage-slots.ts, then
// wasm/src/pipeline/contract.cpp), written again in TypeScript over copies of the
// frame's streams: which stream, and which element of it, the check must name
// first. student-property.test.ts holds the engine's check to it.
import type { StageName } from '../../web/src/engine/core';

/** The streams the check reads, by the names its messages use. */
export interface CheckedStreams {
  position: Float32Array;
  normal: Float32Array;
  color: Float32Array;
  uv: Float32Array;
  tangent: Float32Array;
  faceColor: Float32Array;
  visible: Uint32Array;
  screenXY: Int32Array;
  screenZ: Float32Array;
  screenInvW: Float32Array;
  drawTris: Uint32Array;
  drawIds: Uint32Array;
  depth: Float32Array | null;
}

/** Which streams the frame needs whole (the others may be left empty): from the
 * shading and whether the model has colours of its own. */
export interface Needs {
  normal: boolean;
  color: boolean;
  uv: boolean;
  faceColor: boolean;
}

/** The needs of a frame in this shading: normals to light per vertex or per pixel,
 * colours where per-vertex lighting writes them or the model brings its own, texture
 * coordinates to texture and bump, face colours in flat shading. */
export function needsOf(shading: string, modelColors: boolean): Needs {
  const flat = shading === 'flat';
  return {
    normal: shading !== 'wireframe' && !flat,
    color: shading === 'gouraud' || shading === 'textured' || (modelColors && shading !== 'wireframe'),
    uv: shading === 'textured' || shading === 'bump',
    faceColor: flat,
  };
}

/** What the check names: an element, or a stream whose length is wrong (no index). */
export interface Fault {
  stream: string;
  index?: number;
}

const GUARD_BAND = (1 << 14) * 256; // kGuardBandPixels in 1/256 pixel (raster.h)

/** The triangle list's streams, each as it was before the stage and after it. */
export type ListStreams = [name: string, before: ArrayLike<number>, after: ArrayLike<number>][];

/** The first element of the triangle list the stage changed (it is read only):
 * checked first, in the order given. */
export function firstChange(list: ListStreams): Fault | null {
  for (const [stream, before, after] of list) {
    for (let index = 0; index < after.length; index++)
      if (!Object.is(before[index], after[index])) return { stream, index };
  }
  return null;
}

/** The first fault in the streams after `stage`, in the check's order; null when
 * they pass. V and T: the triangle list's vertices and triangles. */
export function firstFault(stage: StageName, s: CheckedStreams, V: number, T: number, needs: Needs): Fault | null {
  return stageFault(stage, s, V, T, needs) ?? (s.depth ? firstOutside(s.depth, 'depth', 0, 1) : null);
}

function stageFault(stage: StageName, s: CheckedStreams, V: number, T: number, needs: Needs): Fault | null {
  switch (stage) {
    case 'object':
    case 'world':
      return vertexFault(s, V, T, needs, false);
    case 'view':
      return vertexFault(s, V, T, needs, true) ?? viewFault(s, T);
    case 'screen':
      return screenFault(s, T, needs);
    case 'raster':
      return null;
  }
}

/** A stream of the wrong length: one the frame needs must be whole, another may be empty. */
function lengthFault(name: string, have: number, want: number, needed = true): Fault | null {
  return have === want || (have === 0 && !needed) ? null : { stream: name };
}

/** Every stream the later stages index, for n vertices and T list triangles. */
function lengthsFault(s: CheckedStreams, n: number, T: number, needs: Needs): Fault | null {
  return (
    lengthFault('position', s.position.length, 3 * n) ??
    lengthFault('normal', s.normal.length, 3 * n, needs.normal) ??
    lengthFault('color', s.color.length, 3 * n, needs.color) ??
    lengthFault('uv', s.uv.length, 2 * n, needs.uv) ??
    lengthFault('tangent', s.tangent.length, 3 * n, false) ??
    lengthFault('faceColor', s.faceColor.length, 3 * T, needs.faceColor)
  );
}

function firstNonFinite(values: Float32Array, name: string): Fault | null {
  const i = values.findIndex((x) => !Number.isFinite(x));
  return i < 0 ? null : { stream: name, index: i };
}

function firstOutside(values: Float32Array, name: string, lo: number, hi: number): Fault | null {
  const i = values.findIndex((x) => !(x >= lo && x <= hi));
  return i < 0 ? null : { stream: name, index: i };
}

function firstPast(values: Uint32Array, name: string, limit: number): Fault | null {
  const i = values.findIndex((x) => x >= limit);
  return i < 0 ? null : { stream: name, index: i };
}

function vertexFault(s: CheckedStreams, V: number, T: number, needs: Needs, colors: boolean): Fault | null {
  return (
    lengthsFault(s, V, T, needs) ??
    firstNonFinite(s.position, 'position') ??
    firstNonFinite(s.normal, 'normal') ??
    (colors ? firstNonFinite(s.color, 'color') : null)
  );
}

function viewFault(s: CheckedStreams, T: number): Fault | null {
  if (s.visible.length > T) return { stream: 'visible' };
  return firstPast(s.visible, 'visible', T) ?? faceColorFault(s);
}

/** The first face colour of a visible triangle that is not finite, in draw order. */
function faceColorFault(s: CheckedStreams): Fault | null {
  if (s.faceColor.length === 0) return null;
  for (const t of s.visible)
    for (let index = 3 * t; index < 3 * t + 3; index++)
      if (!Number.isFinite(s.faceColor[index])) return { stream: 'faceColor', index };
  return null;
}

function screenFault(s: CheckedStreams, T: number, needs: Needs): Fault | null {
  const N = Math.floor(s.position.length / 3); // vertices: a partial one (addVertices(0.5)) is none
  const lengths =
    lengthsFault(s, N, T, needs) ??
    lengthFault('screenXY', s.screenXY.length, 2 * N) ??
    lengthFault('screenZ', s.screenZ.length, N) ??
    lengthFault('screenInvW', s.screenInvW.length, N) ??
    (s.drawTris.length === 3 * s.drawIds.length ? null : { stream: 'drawTris' });
  return (
    lengths ??
    firstPast(s.drawTris, 'drawTris', s.screenZ.length) ??
    firstPast(s.drawIds, 'drawIds', T) ??
    drawnVertexFault(s)
  );
}

/** The first vertex of a drawn triangle outside the guard band, or without a depth
 * in 0..1 or a positive finite 1/w, in drawTris order. */
function drawnVertexFault(s: CheckedStreams): Fault | null {
  for (const v of s.drawTris) {
    for (let k = 0; k < 2; k++)
      if (Math.abs(s.screenXY[2 * v + k]) >= GUARD_BAND) return { stream: 'screenXY', index: 2 * v + k };
    if (!(s.screenZ[v] >= 0 && s.screenZ[v] <= 1)) return { stream: 'screenZ', index: v };
    if (!(s.screenInvW[v] > 0 && Number.isFinite(s.screenInvW[v]))) return { stream: 'screenInvW', index: v };
  }
  return null;
}
