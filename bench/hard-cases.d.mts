import type { Scene } from '../web/src/labs/hard-case-scenes.js';

/** One hard case judged for one renderer, with the figures it was judged on. */
export interface HardCaseRow {
  case: string;
  raster: string;
  invariant: string;
  holds: boolean;
  [figure: string]: string | number | boolean | null;
}

/** What the page measures of one renderer on one case. */
export interface PageFigures {
  coverage: number;
  maxDiff: number;
  meanDiff: number;
  psnr: number;
  depthOrder: number;
  covered: number;
  pixels: number;
  maxCount?: number;
  doubles?: number;
  sameTwice?: boolean;
}

export interface PageCase {
  name: string;
  scene: Scene;
  invariant: string;
  holds: (m: PageFigures) => boolean;
  options?: Record<string, unknown>;
  rasters?: string[];
  twice?: boolean;
}

export const PAGE_RASTERS: string[];
export const PAGE_CASES: PageCase[];
export function measureHardCases(page: unknown): Promise<HardCaseRow[]>;
export function coreFindings(filter?: string, suites?: string[]): HardCaseRow[];
export function anchored(scene: Scene): { positions: number[]; indices: number[]; uvs?: number[] };
