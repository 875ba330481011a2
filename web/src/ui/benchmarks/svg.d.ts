export interface LogAxis {
  min: number;
  max: number;
  floor: number;
  /** Some value was below the floor, and is drawn at it. */
  clamped: boolean;
  ticks: number[];
}

export const WIDTH: number;
export const HEIGHT: number;
export function escape(text: unknown): string;
export function logAxis(values: number[], floor?: number): LogAxis;
export function place(axis: LogAxis, value: number, a: number, b: number): number;
export function tickLabel(v: number): string;
export function frame(x: LogAxis, y: LogAxis): {
  box: { left: number; right: number; top: number; bottom: number };
  x(v: number): number;
  y(v: number): number;
};
export function axes(x: LogAxis, y: LogAxis, titles: { xTitle: string; yTitle: string }): string;
export function marker(cx: number, cy: number, color: string, shape: 'circle' | 'square', options?: { title?: string; data?: Record<string, string>; className?: string }): string;
export function legend(items: Array<{ label: string; color: string; shape: 'circle' | 'square' }>): string;
export function svgDocument(title: string, subtitle: string, parts: string[]): string;
