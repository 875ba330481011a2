import type { Row } from './measure';

export const SPEED_ERROR_MODE: string;
export function rendererColors(renderers: string[]): Map<string, string>;
export function speedErrorRows(rows: Row[]): Row[];
export function speedErrorPlot(rows: Row[]): string;
export function timeTrianglesPlot(rows: Row[]): string;
