import type { GradeReport, GradedCheck } from '../web/src/labs/page/automation';

/** A report as written: the figures' PNG files in place of their data. */
export type WrittenReport = GradeReport & { submission: string; checks: (Omit<GradedCheck, 'figures'> & { figures?: Record<string, string> })[] };

export function slug(name: string): string;
export function writeReport(report: GradeReport, dir: string, name: string): { report: WrittenReport; file: string };
export function summary(report: GradeReport | WrittenReport, name: string): string;
export function line(report: GradeReport, name: string): string;
export function csv(rows: { name: string; report: GradeReport }[], checkIds: string[]): string;
