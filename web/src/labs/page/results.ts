// The checks of a lab as the page lists them: pass or fail, what each compared,
// its numbers, and for a picture check the student's picture, the reference's and
// where they differ. A picture drawn by the check's frames can be clicked (or
// focused and Enter pressed): the pixel's story in that frame (check-inspector.ts).
import type { CheckResult, Picture } from '../lab-check';
import { h } from '../../ui/dom';
import type { Progress } from '../progress';

/** A check as listed: before its first run, `pass` is null. */
type Row = { id: string; title: string; pass: boolean | null } & Partial<Omit<CheckResult, 'pass'>>;

/** A pixel of a check's picture. */
export interface CheckPixel {
  id: string;
  x: number;
  y: number;
}

export class CheckList {
  readonly element: HTMLElement;
  private readonly list: HTMLOListElement;
  private readonly summary: HTMLElement;
  readonly button: HTMLButtonElement;
  private marked: CheckPixel | null = null;

  /** `saved`: how the checks went when they last ran in this browser; `onPixel` hears a pixel of a picture chosen. */
  constructor(
    titles: readonly { id: string; title: string }[],
    saved: Progress | null,
    onCheck: () => void,
    private readonly onPixel: (at: CheckPixel) => void,
  ) {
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
            r.picture ? this.pictures(r.id, r.picture) : null,
          ),
        );
      }),
    );
    this.mark(this.marked);
  }

  /** Marks the pixel being inspected on its check's pictures (none: null). */
  mark(at: CheckPixel | null): void {
    this.marked = at;
    for (const marker of this.list.querySelectorAll<HTMLElement>('.check-pixel')) {
      const shot = marker.parentElement!;
      const on = at !== null && shot.dataset.check === at.id;
      marker.hidden = !on;
      shot.classList.toggle('inspected', on);
      if (!on) continue;
      const canvas = shot.querySelector('canvas')!;
      marker.style.left = `${((at.x + 0.5) / canvas.width) * 100}%`;
      marker.style.top = `${((at.y + 0.5) / canvas.height) * 100}%`;
    }
  }

  private pictures(id: string, p: Picture): HTMLElement {
    const inspectable = p.frames !== undefined && p.frames.refused === undefined;
    const figure = (label: string, rgba: Uint8ClampedArray) => {
      const canvas = h('canvas', { width: p.width, height: p.height });
      canvas.getContext('2d')!.putImageData(new ImageData(new Uint8ClampedArray(rgba), p.width, p.height), 0, 0);
      const shot = h('div', { class: 'lab-check-shot', 'data-check': id }, canvas);
      if (inspectable) this.inspectable(id, p, canvas, label, shot);
      return h('figure', {}, shot, h('figcaption', {}, label));
    };
    const hint = p.frames?.refused
      ? `These pictures cannot be inspected: ${p.frames.refused}.`
      : inspectable
        ? 'Click a pixel of a picture, or focus one and press Enter, for its story in this frame.'
        : null;
    return h(
      'div',
      { class: 'lab-check-pictures' },
      figure('Yours', p.yours),
      figure('Reference', p.reference),
      figure('Differences', p.diff),
      hint ? h('p', { class: 'lab-check-hint' }, hint) : null,
    );
  }

  /** A picture that opens the inspector: a click or tap on a pixel, or Enter (the first pixel that
   * differs) and then the arrow keys while it has the focus. */
  private inspectable(id: string, p: Picture, canvas: HTMLCanvasElement, label: string, shot: HTMLElement): void {
    canvas.tabIndex = 0;
    canvas.classList.add('inspectable');
    canvas.setAttribute('aria-label', `${label}: click a pixel, or press Enter, to inspect it in the check's frame`);
    shot.append(h('span', { class: 'check-pixel', hidden: true }));
    canvas.addEventListener('click', (e) => {
      const box = canvas.getBoundingClientRect();
      const x = Math.floor(((e.clientX - box.left) * p.width) / box.width);
      const y = Math.floor(((e.clientY - box.top) * p.height) / box.height);
      this.onPixel({ id, x: clamp(x, p.width), y: clamp(y, p.height) });
    });
    canvas.addEventListener('keydown', (e) => {
      const at = this.marked?.id === id ? this.marked : null;
      if (e.key === 'Enter' || e.key === ' ') this.onPixel(at ?? { id, ...firstDiffering(p) });
      else if (at && e.key.startsWith('Arrow')) {
        const by = e.shiftKey ? 10 : 1;
        const dx = e.key === 'ArrowLeft' ? -by : e.key === 'ArrowRight' ? by : 0;
        const dy = e.key === 'ArrowUp' ? -by : e.key === 'ArrowDown' ? by : 0;
        this.onPixel({ id, x: clamp(at.x + dx, p.width), y: clamp(at.y + dy, p.height) });
      } else return;
      e.preventDefault();
      e.stopPropagation(); // the live picture's inspector keys stay its own
    });
  }
}

const clamp = (v: number, size: number): number => Math.max(0, Math.min(size - 1, v));

/** The first pixel, row by row, where yours and the reference's differ; the middle when none does. */
function firstDiffering(p: Picture): { x: number; y: number } {
  for (let i = 0; i < p.yours.length; i++)
    if (p.yours[i] !== p.reference[i]) return { x: (i >> 2) % p.width, y: Math.floor((i >> 2) / p.width) };
  return { x: p.width >> 1, y: p.height >> 1 };
}
