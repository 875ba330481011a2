// The Benchmarks view's table: one line per measured row, speed beside error, rows
// added as they arrive during a live run.
import { h } from '../dom';
import * as f from './format.js';
import type { PictureError, Row } from './measure';
import { renderersOf } from './plan.js';
import { rendererColors } from './plots.js';

const NONE = '—';

const HEADER = [
  ['Model', 'Triangles', 'Mode', 'Renderer', 'fps', 'Median ms', 'p95 ms'],
  ['Coverage', 'Mean diff', 'PSNR dB'],
  ['Coverage', 'Mean diff'],
  ['Heap'],
];

function errorCells(e: PictureError | null, psnr: boolean): HTMLElement[] {
  const cell = (text: string) => h('td', { class: 'num' }, text);
  if (!e) return [cell(NONE), cell(NONE), ...(psnr ? [cell(NONE)] : [])];
  return [cell(f.percent(e.coverage)), cell(f.diff(e.meanDiff)), ...(psnr ? [cell(f.psnr(e.psnr))] : [])];
}

export class ResultsTable {
  readonly element: HTMLElement;
  private readonly body: HTMLTableSectionElement;
  private colors = new Map<string, string>();

  constructor() {
    const groups = h(
      'tr',
      { class: 'groups' },
      h('th', { colspan: HEADER[0].length }, ''),
      h('th', { colspan: HEADER[1].length, class: 'group' }, 'Against the exact reference'),
      h('th', { colspan: HEADER[2].length, class: 'group' }, 'Against WebGL2'),
      h('th', {}, ''),
    );
    const names = h('tr', {}, ...HEADER.flat().map((name, i) => h('th', { class: i < 4 ? '' : 'num' }, name)));
    this.body = h('tbody');
    this.element = h('div', { class: 'results-table' }, h('table', {}, h('thead', {}, groups, names), this.body));
  }

  /** Shows these rows, in place of any before. */
  show(rows: Row[], renderers: string[] = renderersOf(rows)): void {
    this.colors = rendererColors(renderers);
    this.body.replaceChildren(...rows.map((r) => this.line(r)));
  }

  /** Adds a row that has just been measured, and keeps it in view. */
  add(row: Row): void {
    const line = this.line(row);
    line.classList.add('fresh');
    this.body.append(line);
    line.scrollIntoView({ block: 'nearest' });
  }

  private line(r: Row): HTMLTableRowElement {
    const dot = h('span', { class: 'dot', style: `background: ${this.colors.get(r.renderer) ?? 'var(--muted)'}` });
    return h(
      'tr',
      { 'data-renderer': r.renderer, 'data-model': r.model },
      h('td', {}, r.model),
      h('td', { class: 'num' }, f.count(r.triangles)),
      h('td', {}, r.mode),
      h('td', { class: 'renderer' }, dot, r.renderer),
      h('td', { class: 'num strong' }, f.fps(r.fps)),
      h('td', { class: 'num' }, f.ms(r.medianMs)),
      h('td', { class: 'num' }, f.ms(r.p95Ms)),
      ...errorCells(r.error, true),
      ...errorCells(r.versusWebgl2, false),
      h('td', { class: 'num' }, f.mib(r.heapBytes)),
    );
  }
}
