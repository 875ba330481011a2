import type { Row } from './measure';

/** One hard case as bench/hard-cases.mjs reports it: the invariant, whether it
 * held, and the figures behind the verdict. */
export interface HardCase {
  case: string;
  raster: string;
  invariant: string;
  /** null: the renderer does not measure what the invariant needs. */
  holds: boolean | null;
  /** A figure; null where JSON could not hold it (an infinite PSNR). */
  [figure: string]: number | string | boolean | null;
}

/** latest.json: the fields, then extras. */
export interface BenchResult {
  /** The user agent string. */
  browser: string;
  /** The browser's full version, where the benchmark could read it ("156.0.8078.73"). */
  browserVersion?: string;
  cores: number;
  /** The commit measured, and whether the tree had uncommitted changes to it. */
  commit?: string | null;
  dirty?: boolean | null;
  width: number;
  height: number;
  rows: Row[];
  isolated?: boolean;
  date?: string;
  plan?: string;
  elapsedS?: number;
  /** Models the plan names that this deployment does not have. */
  missing?: string[];
  /** What could not be measured ("teapot, gouraud, webgl2", "the hard cases"), and why. */
  failures?: Array<{ what: string; message: string }>;
  hardCases?: HardCase[];
}

export const PAPER_TABLE: Array<{ name: string; triangles: number; fps: number; model: string; standIn?: string }>;
export function table(header: string[], rows: string[][], align?: Array<'left' | 'right'>): string;
export function markdownReport(result: BenchResult): string;
