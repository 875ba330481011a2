import type { Row } from './measure';

export interface CostFit {
  renderer: string;
  ladder: string;
  /** The fitted slope: microseconds of frame time per thousand triangles. */
  usPerKTriangles: number;
  interceptMs: number;
  points: Array<{ model: string; triangles: number; ms: number }>;
}

export const LADDERS: string[];
export const LADDER_MODE: string;
export function ladderOf(model: string): string | null;
export function fitLine(points: Array<[number, number]>): { slope: number; intercept: number } | null;
export function costFits(rows: Row[]): CostFit[];
