// How a grade is written down: a summary a teacher reads, the report as JSON with
// each picture check's figures as PNG files beside it, and for a folder of
// submissions one line per student and a CSV.
// @ts-check
import fs from 'node:fs';
import path from 'node:path';

/** @typedef {import('../web/src/labs/page/automation.js').GradeReport} GradeReport */
/** @typedef {import('../web/src/labs/page/automation.js').GradedCheck} GradedCheck */

/**
 * A report as written: the figures' PNG files in place of their data.
 * @typedef {GradeReport & {
 *   submission: string,
 *   checks: (Omit<GradedCheck, 'figures'> & { figures?: Record<string, string> })[],
 * }} WrittenReport
 */

/**
 * A file name from a submission's name: letters, digits, - and _ only.
 * @param {string} name
 * @returns {string}
 */
export function slug(name) {
  return name.replace(/\.[^.]+$/, '').replace(/[^\w-]+/g, '_') || 'submission';
}

/**
 * Writes the report's figures as PNG files under `dir` and puts their paths in their place.
 * @param {GradeReport} report
 * @param {string} dir
 * @param {string} name
 * @returns {{ report: WrittenReport, file: string }}
 */
export function writeReport(report, dir, name) {
  fs.mkdirSync(dir, { recursive: true });
  const checks = (report.checks ?? []).map((check) => {
    if (!check.figures) return check;
    /** @type {Record<string, string>} */
    const figures = {};
    for (const [which, url] of Object.entries(check.figures)) {
      const file = path.join(dir, `${slug(name)}-${check.id}-${which}.png`);
      fs.writeFileSync(file, Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
      figures[which] = file;
    }
    // The files have the names of the data URLs they replace.
    return { ...check, figures: /** @type {NonNullable<GradedCheck['figures']>} */ (figures) };
  });
  const written = { submission: name, ...report, checks };
  const file = path.join(dir, `${slug(name)}.json`);
  fs.writeFileSync(file, `${JSON.stringify(written, null, 2)}\n`);
  return { report: written, file };
}

/**
 * The summary of one submission: a line per check, then the score.
 * @param {GradeReport | WrittenReport} report
 * @param {string} name
 * @returns {string}
 */
export function summary(report, name) {
  const lines = [`${name}: lab ${report.lab}`];
  if (report.error) lines.push(`  not graded: ${report.error}`);
  for (const note of report.notes ?? []) lines.push(`  note: ${note}`);
  for (const c of report.checks ?? []) {
    lines.push(`  ${c.pass ? 'pass' : 'FAIL'}  ${c.id.padEnd(22)} ${c.title}`);
    if (!c.pass) lines.push(...(c.compared ? [`        compared ${c.compared}`] : []), `        ${c.detail}`);
  }
  lines.push(`  score ${report.passed}/${report.total} (${Math.round(100 * report.score)}%)`);
  return lines.join('\n');
}

/**
 * One line per student: the score and the checks failed.
 * @param {GradeReport} report
 * @param {string} name
 * @returns {string}
 */
export function line(report, name) {
  if (report.error) return `${name}: 0/0  not graded: ${report.error}`;
  const failed = report.checks.filter((c) => !c.pass).map((c) => c.id);
  return `${name}: ${report.passed}/${report.total}${failed.length ? `  failed: ${failed.join(', ')}` : '  all pass'}`;
}

/**
 * Why nothing passed, when one reason failed every check (code that hangs, throws or does not parse).
 * @param {GradeReport} report
 * @returns {string}
 */
function reason(report) {
  if (report.error) return report.error;
  const details = new Set(report.checks.map((c) => (c.pass ? null : c.detail.replace(/\d+ ms/, 'N ms'))));
  return details.size === 1 && !details.has(null) ? report.checks[0].detail : '';
}

/**
 * The class's grades: a row per submission, a column per check (1 pass, 0 fail).
 * @param {{ name: string, report: GradeReport }[]} rows
 * @param {string[]} checkIds
 * @returns {string}
 */
export function csv(rows, checkIds) {
  /** @param {string | number} v */
  const quote = (v) => (/[",\n]/.test(String(v)) ? `"${String(v).replace(/"/g, '""')}"` : String(v));
  const head = ['submission', 'score', 'passed', 'total', ...checkIds, 'reason'];
  const body = rows.map(({ name, report }) => {
    const pass = Object.fromEntries((report.checks ?? []).map((c) => [c.id, c.pass ? 1 : 0]));
    return [
      name,
      report.score.toFixed(3),
      report.passed,
      report.total,
      ...checkIds.map((id) => pass[id] ?? 0),
      reason(report),
    ];
  });
  return `${[head, ...body].map((r) => r.map(quote).join(',')).join('\n')}\n`;
}
