import type { RowSpec } from './measure';

export interface PlanModel {
  model: string;
  tessellation?: number;
  modes: string[];
}

export interface Plan {
  frames: { budgetMs: number; min: number; max: number; probe: number };
  /** Only these renderers (of those the page offers); all when absent. */
  renderers?: string[];
  models: PlanModel[];
}

export const SIZE: { width: number; height: number };
export const BACKGROUND: number[];
export const PLANS: Record<'full' | 'quick' | 'tiny', Plan>;
export function rendererNames(variants: string[]): string[];
export function renderersOf(rows: Array<{ renderer: string }>): string[];
export function planRows(plan: Plan, available: { renderers: string[]; models: string[] }): { rows: RowSpec[]; missing: string[] };
