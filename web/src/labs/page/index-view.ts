// The lab index: every lab of the course in order, and for those built here how
// many of their checks passed when they last ran in this browser.
import { h } from '../../ui/dom';
import { BUILT, PLANNED, type BuiltLab } from '../catalog';
import { loadProgress } from '../progress';
import { browserStorage } from '../../panel/storage';

export function mountIndex(root: HTMLElement): void {
  const rows = [
    ...BUILT.map((lab) => ({ number: lab.number, item: built(lab) })),
    ...PLANNED.map((lab) => ({
      number: lab.number,
      item: h(
        'li',
        { class: 'lab-card planned' },
        h('span', { class: 'lab-number' }, pad(lab.number)),
        h(
          'div',
          {},
          h('h2', {}, lab.title, lab.paper ? h('span', { class: 'lab-paper' }, lab.paper) : null),
          h('p', {}, lab.summary),
        ),
        h('span', { class: 'lab-state' }, 'coming'),
      ),
    })),
  ].sort((a, b) => a.number - b.number);
  root.append(
    h(
      'main',
      { class: 'lab-index' },
      h(
        'header',
        {},
        h('h1', {}, 'Easel labs'),
        h(
          'p',
          {},
          'The course, one stage of the pipeline at a time. Each lab runs your code in the page, with the reference for every stage it does not ask for, and checks it against the reference as you go. ',
          h('a', { href: './' }, 'The demo'),
          ' shows the whole pipeline.',
        ),
      ),
      h('ol', { class: 'lab-cards', id: 'lab-cards' }, ...rows.map((r) => r.item)),
    ),
  );
}

function built(lab: BuiltLab): HTMLElement {
  const key = lab.key;
  const total = lab.checks.length;
  const progress = loadProgress(browserStorage, key);
  const passed = progress?.passed ?? 0;
  const state = !progress
    ? 'not started'
    : passed === progress.total
      ? 'done'
      : `${passed} of ${progress.total} checks pass`;
  return h(
    'li',
    { class: 'lab-card', 'data-lab': key, 'data-done': String(!!progress && passed === progress.total) },
    h('span', { class: 'lab-number' }, pad(lab.number)),
    h(
      'div',
      {},
      h(
        'h2',
        {},
        h('a', { href: `#/${key}` }, lab.title),
        lab.paper ? h('span', { class: 'lab-paper' }, lab.paper) : null,
      ),
      h('p', {}, lab.summary),
    ),
    h('div', { class: 'lab-state' }, bar(passed, total), h('span', {}, state)),
  );
}

/** How many checks pass, as a bar. */
function bar(passed: number, total: number): HTMLElement {
  const share = total ? Math.round((100 * passed) / total) : 0;
  return h(
    'span',
    {
      class: 'lab-progress',
      role: 'progressbar',
      'aria-label': 'checks passed',
      'aria-valuemin': 0,
      'aria-valuemax': total,
      'aria-valuenow': passed,
    },
    h('span', { style: `width: ${share}%` }),
  );
}

function pad(n: number): string {
  return String(n).padStart(2, '0');
}
