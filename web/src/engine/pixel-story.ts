// What the pixel inspector tells of one pixel (docs/design.md, The pixel inspector):
// the module's answer (wasm/src/pipeline/inspect.cpp), with each corner's object-
// and world-space position, and the stream table's object and world columns, added
// by the render thread (worker/inspect-frame.ts).
// Every number is the pipeline's own: floats written so that they read back as the
// very value the frame held, fixed point as its integers.
import type { StageName } from './core';

export type Vec = number[];

export interface TriangleRef {
  /** Its number in the draw list (the order the raster draws in). */
  draw: number;
  /** Its number in the triangle list. */
  triangle: number;
  object: number;
}

export interface Candidate extends TriangleRef {
  outcome: 'won' | 'failed the depth test' | 'drawn over' | 'left out by the top-left rule';
  /** Its window depth at the pixel centre, and the depth the z-buffer held when it was tested. */
  depth: number;
  heldDepth: number;
  /** The draw number that beat it (or held the pixel when it failed); null when none did. */
  by: number | null;
}

export interface EdgeStory {
  edge: number;
  from: number;
  to: number;
  /** The edge function at the pixel centre, in 1/256 pixel squared: an exact integer. */
  value: number;
  bias: number;
  decision: string;
}

export interface CornerStory {
  /** Its number among the screen vertices; at or past listVertices, made by clipping. */
  vertex: number;
  madeByClipping: boolean;
  /** After the object and world stages; null for a vertex clipping made. */
  object: Vec | null;
  world: Vec | null;
  view: Vec;
  clip: Vec;
  screen: { fixed: Vec; pixels: Vec; depth: number; invW: number };
  /** The clip planes it lies outside; null for a vertex clipping made. */
  outcodes: string[] | null;
}

/** A vertex clipping made: from + t (to - from) in every stream, on the clip plane,
 * with `from` the corner inside it. */
export interface ClipVertexStory {
  vertex: number;
  from: number;
  to: number;
  plane: 'near' | 'far' | 'left' | 'right' | 'bottom' | 'top';
  t: number;
}

/** Where the table's columns come from: the list as assembled, then the stages that write vertex streams. */
export const STREAM_TABLE_COLUMNS = ['list', 'object', 'world', 'view', 'screen'] as const;
export type StreamTableColumn = (typeof STREAM_TABLE_COLUMNS)[number];

/** One corner's stream entries, a row per stream the frame carries, a cell per column:
 * the entry after that stage, null where the vertex or the stream does not hold one
 * yet (a vertex clipping made exists only after the screen stage). Outcodes are plane names. */
export interface StreamTableCorner {
  vertex: number;
  rows: Record<string, (Vec | string[] | null)[]>;
}

/** The data flow of the pipeline at the winner's corners (the paper's Figure 2 at one vertex). */
export interface StreamTable {
  columns: StreamTableColumn[];
  /** The stage columns that ran the student's code. */
  student: StageName[];
  corners: StreamTableCorner[];
}

export interface LightStory {
  kind: 'directional' | 'point';
  light: Vec;
  NdotL: number;
  lit: boolean;
  reflected: Vec;
  RdotV: number;
  diffuse: number;
  specular: number;
  contribution: Vec;
}

export interface TexelStory {
  /** Column and row in the texture. */
  texel: [number, number];
  weight: number;
  rgb: Vec;
}

export interface ShadingStory {
  mode: string;
  rgb: Vec;
  faceColor?: Vec;
  cornerColors?: Vec[];
  weights?: Vec;
  color?: Vec;
  uv?: Vec | null;
  /** The texels the lookup at uv read (textured, bump), with their weights. */
  filter?: 'nearest' | 'bilinear';
  texels?: TexelStory[];
  /** Bump: the height map's slope at uv, in height units per texel (null: no height map). */
  slope?: Vec | null;
  light?: Vec;
  point?: Vec;
  normal?: Vec;
  albedo?: Vec;
  eye?: Vec;
  ambient?: Vec;
  exponent?: number;
  lights?: LightStory[];
}

export interface PixelStory {
  x: number;
  y: number;
  /** The pixel's colour in the frame, r g b. */
  pixel: Vec;
  depthForm: 'standard' | 'reversed' | 'off';
  listVertices: number;
  drawn: number;
  coverage: {
    winner: TriangleRef | null;
    /** Every drawn triangle whose area holds the pixel centre, in draw order. */
    candidates: Candidate[];
    /** List triangles the view stage culled whose area holds the centre; null when the screen stage was a student's. */
    culled: { triangle: number; object: number }[] | null;
  };
  // The winner's story; absent where no triangle won the pixel.
  edges?: { twiceArea: number; winding: string; edges: EdgeStory[] };
  corners?: CornerStory[];
  clipped?: boolean;
  /** Where clipped: every vertex clipping made for the winner's list triangle, in the
   * order made; null when the frame's screen stage was a student's (its t is not known). */
  clipVertices?: ClipVertexStory[] | null;
  /** The winner's corners stream by stream, after each stage. */
  streamTable?: StreamTable;
  interpolation?: { screen: Vec; perspective: Vec; depth: number; zbuffer: number | null; invW: number };
  shading?: ShadingStory;
  /** The render thread's time for the inspection, in ms. */
  ms?: number;
  /** Where a stage ran student code: the same pixel in the same frame with every stage on the reference. */
  reference?: PixelStory;
  /** Then the first value, in pipeline order, that differs from the reference's; null when none does. */
  firstDifference?: Difference | null;
}

export interface Difference {
  /** Keys from the story's top, joined by dots: corners.0.view, interpolation.depth. */
  path: string;
  stage: StageName;
  yours: unknown;
  reference: unknown;
}
