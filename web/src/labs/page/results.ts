// The checks of a lab as the page lists them: pass or fail, what each compared,
// its numbers, and for a picture check the student's picture, the reference's and
// where they differ.
import type { CheckResult, Picture } from '../lab-check';
import { h } from '../../ui/dom';
import type { Progress } from '../progress';

/** A check as listed: before its first run, `pass` is null. */
type Row = { id: string; title: string; pass: boolean | null } & Partial<Omit<CheckResult, 'pass'>>;

export class CheckList {
  readonly element: HTMLElement;
  private readonly list: HTMLOListElement;
  private readonly summary: HTMLElement;
  readonly button: HTMLButtonElement;

  /** `saved`: how the checks went when they last ran in this browser. */
  constructor(titles: readonly { id: string; title: string }[], saved: Progress | null, onCheck: () => void) {
    this.button = h('button', { type: 'button', class: 'code-button primary', id: 'lab-check' }, 'Check');
    this.button.addEventListener('click', onCheck);
    this.summary = h(
      'span',
      { class: 'lab-checks-summary', id: 'lab-checks-summary', 'aria-live': 'polite' },
      'Not checked yet: press Check, or Run your code.',
    );
    this.list = h('ol', { class: 'lab-check-list', id: 'lab-check-list' });
    this.element = h(
      'section',
      { class: 'lab-checks', 'aria-label': 'Checks' },
      h('header', {}, h('h2', {}, 'Checks'), this.summary, this.button),
      this.list,
    );
    this.show(titles.map((t) => ({ ...t, pass: saved?.checks[t.id] ?? null })));
    if (saved) {
      const when = new Date(saved.at).toLocaleString('en-GB', { dateStyle: 'medium', timeStyle: 'short' });
      this.summary.textContent = `${saved.passed} of ${saved.total} passed when last checked, ${when}. Press Check or Run for the numbers.`;
    }
  }

  /** The checks are running. */
  busy(): void {
    this.button.disabled = true;
    this.button.textContent = 'Checking…';
    this.summary.textContent = 'Running the checks on your code…';
  }

  results(results: readonly CheckResult[]): void {
    this.button.disabled = false;
    this.button.textContent = 'Check';
    const passed = results.filter((r) => r.pass).length;
    this.summary.textContent =
      passed === results.length
        ? `All ${passed} checks pass: this lab is done.`
        : `${passed} of ${results.length} checks pass.`;
    this.summary.dataset.done = String(passed === results.length);
    this.show(results);
  }

  failed(message: string): void {
    this.button.disabled = false;
    this.button.textContent = 'Check';
    this.summary.textContent = `The checks could not run: ${message}`;
  }

  private show(rows: readonly Row[]): void {
    this.list.replaceChildren(
      ...rows.map((r) => {
        const state = r.pass === null ? 'pending' : r.pass ? 'pass' : 'fail';
        const mark = r.pass === null ? '·' : r.pass ? '✓' : '✗';
        return h(
          'li',
          { class: `lab-check ${state}`, 'data-check': r.id },
          h('span', { class: 'lab-check-mark', 'aria-label': state }, mark),
          h(
            'div',
            { class: 'lab-check-body' },
            h('h3', {}, r.title, h('code', {}, r.id)),
            r.compared ? h('p', { class: 'lab-check-compared' }, `Compared ${r.compared}.`) : null,
            r.detail ? h('p', { class: 'lab-check-detail' }, r.detail) : null,
            r.picture ? pictures(r.picture) : null,
          ),
        );
      }),
    );
  }
}

function pictures(p: Picture): HTMLElement {
  const figure = (label: string, rgba: Uint8ClampedArray) => {
    const canvas = h('canvas', { width: p.width, height: p.height });
    canvas.getContext('2d')!.putImageData(new ImageData(new Uint8ClampedArray(rgba), p.width, p.height), 0, 0);
    return h('figure', {}, canvas, h('figcaption', {}, label));
  };
  return h(
    'div',
    { class: 'lab-check-pictures' },
    figure('Yours', p.yours),
    figure('Reference', p.reference),
    figure('Differences', p.diff),
  );
}
