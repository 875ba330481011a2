/** The error of a picture: the share of pixels whose coverage differs, the largest
 * and the mean absolute colour difference (0 to 255 per channel), and the PSNR in dB
 * (Infinity for equal pictures; null once written as JSON, which has no infinity). */
export interface PictureError {
  coverage: number;
  maxDiff: number;
  meanDiff: number;
  psnr: number | null;
}

/** One row to measure (plan.js makes them). */
export interface RowSpec {
  model: string;
  /** The teapot at this tessellation, made by the module and loaded as a mesh. */
  tessellation?: number;
  /** Load the model first (the first row of each model). */
  load: boolean;
  mode: string;
  /** `easel:<variant>`, `canvas2d` or `webgl2`. */
  renderer: string;
  width: number;
  height: number;
  background: number[];
  /** Frames: enough to fill the budget, within min and max, after a probe run. */
  budgetMs: number;
  minFrames: number;
  maxFrames: number;
  probeFrames: number;
  /** Measure against the exact reference (never in wireframe, which has none). */
  error: boolean;
  versusWebgl2: boolean;
}

/** One measured row, as latest.json holds it: the fields, then extras. */
export interface Row {
  model: string;
  triangles: number;
  mode: string;
  renderer: string;
  medianMs: number;
  p95Ms: number;
  fps: number;
  stages: Record<string, number>;
  error: PictureError | null;
  heapBytes: number;
  /** Pixels both pictures cover where this one kept a triangle the reference hides. */
  depthOrder: number | null;
  versusWebgl2: PictureError | null;
  streams: string[];
  /** What the list, the frame's streams and the framebuffers hold, in bytes. */
  streamBytes: number;
  trianglesDrawn: number;
  frames: number;
  renderMs: number;
  tessellation?: number;
}

export function measureRow(spec: RowSpec): Promise<Row>;
