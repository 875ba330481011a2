// The "## " sections of a results Markdown file (bench/results/latest.md), which two
// runs write: the benchmark (speed-error.mjs) the whole report, the soak (soak.mjs)
// its "## Soak" section. Each keeps the other's part when it writes its own.
import fs from 'node:fs';

/**
 * Where the section titled `title` starts and ends in `text` ([-1, -1]: not there).
 * @param {string} text
 * @param {string} title
 * @returns {[number, number]}
 */
function span(text, title) {
  const heading = `## ${title}\n`;
  const start = text.startsWith(heading) ? 0 : text.indexOf(`\n${heading}`) + 1;
  if (start === 0 && !text.startsWith(heading)) return [-1, -1];
  const next = text.indexOf('\n## ', start + 1);
  return [start, next < 0 ? text.length : next + 1];
}

/**
 * The section titled `title` of `file`, heading included, ending in one newline; '' when
 * the file or the section is not there.
 * @param {string} file
 * @param {string} title
 */
export function sectionOf(file, title) {
  const text = fs.existsSync(file) ? fs.readFileSync(file, 'utf8') : '';
  const [start, end] = span(text, title);
  return start < 0 ? '' : `${text.slice(start, end).trimEnd()}\n`;
}

/**
 * Puts `section` (a "## title" section) in place of the one of that title in `file`, or after all of it.
 * @param {string} file
 * @param {string} section
 */
export function placeSection(file, section) {
  const title = section.slice(3, section.indexOf('\n'));
  const text = fs.existsSync(file) ? fs.readFileSync(file, 'utf8') : '';
  const [start, end] = span(text, title);
  if (start < 0) {
    fs.writeFileSync(file, `${text}${text && !text.endsWith('\n') ? '\n' : ''}${text ? '\n' : ''}${section}`);
    return;
  }
  const after = text.slice(end);
  fs.writeFileSync(file, `${text.slice(0, start)}${section}${after ? `\n${after}` : ''}`);
}
