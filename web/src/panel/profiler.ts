// The live profiler of the panel (the paper's Figure 7, live): a bar per stage with
// its milliseconds and share of the frame, marked where the stage runs the
// student's code; after a compare, a second, thinner bar per stage with the
// reference's time for the same frame. Frames arrive as 'profile' events; the bars
// follow a running average and are redrawn a few times a second.
import { h } from '../ui/dom';
import type { HostEvent } from '../engine/stage-host';
import { PROFILE_ROWS } from '../engine/protocol';
import { STAGES, type StageName } from '../engine/core';

type Profile = Extract<HostEvent, { type: 'profile' }>;

const REDRAW_MS = 250;
// The stages that run inside the view stage's pass when all three are the reference
// (FrameMessage.onePass): their time is the view row's.
const IN_VIEWS_PASS = ['object', 'world'];
// Weight of the newest sample in the running average. Samples come a few times a
// second: about the last second's count.
const SMOOTHING = 0.3;

interface Row {
  mine: HTMLElement;
  bar: HTMLElement;
  value: HTMLElement;
  refTrack: HTMLElement;
  refBar: HTMLElement;
  refValue: HTMLElement;
}

/** A running average per key, started by the first sample. */
export function smooth(avg: Map<string, number>, sample: Record<string, number>, k = SMOOTHING): void {
  for (const [key, ms] of Object.entries(sample)) {
    if (!Number.isFinite(ms)) continue;
    const old = avg.get(key);
    avg.set(key, old === undefined ? ms : old + k * (ms - old));
  }
}

export class StageProfiler {
  readonly element: HTMLElement;
  private readonly rows = new Map<string, Row>();
  private readonly table: HTMLElement;
  private readonly headline: HTMLElement;
  private readonly legend: HTMLElement;
  private readonly avg = new Map<string, number>();
  private reference: Record<string, number> | null = null;
  private student: StageName[] = [];
  private onePass = false;
  private fps = 0;
  private threads = 1;
  private dirty = false;
  private readonly timer: ReturnType<typeof setInterval>;

  constructor() {
    this.headline = h('span', { class: 'profile-headline' }, 'waiting for frames…');
    this.table = h('div', { class: 'profile-rows' });
    this.legend = h(
      'p',
      { class: 'profile-legend', hidden: true },
      h('span', { class: 'swatch mine' }),
      ' your code  ',
      h('span', { class: 'swatch ref' }),
      ' reference, measured by Compare',
    );
    this.element = h(
      'section',
      { class: 'code-profile', id: 'code-profile', 'aria-label': 'Time per stage' },
      h('h3', {}, 'Profile', this.headline),
      this.table,
      this.legend,
    );
    for (const row of PROFILE_ROWS) this.row(row);
    this.timer = setInterval(() => this.dirty && this.draw(), REDRAW_MS);
  }

  update(event: Profile): void {
    smooth(this.avg, event.stages);
    this.student = event.student;
    this.onePass = event.onePass;
    this.fps = event.fps;
    this.threads = event.threads;
    this.dirty = true;
  }

  /** The reference's stage times of the latest compare (the second bars). */
  setReference(stages: Record<string, number>): void {
    this.reference = stages;
    this.dirty = true;
    this.draw();
  }

  destroy(): void {
    clearInterval(this.timer);
  }

  private row(name: string): Row {
    let row = this.rows.get(name);
    if (row) return row;
    const mine = h('span', { class: 'profile-mine', hidden: true }, 'mine');
    const bar = h('span', { class: `profile-bar stage-${name}` });
    const value = h('span', { class: 'profile-value' }, '');
    const refBar = h('span', { class: 'profile-bar ref' });
    const refValue = h('span', { class: 'profile-value ref' }, '');
    const refTrack = h('span', { class: 'profile-track ref', hidden: true }, refBar);
    this.table.append(
      h('span', { class: 'profile-name' }, name, mine),
      h('span', { class: 'profile-tracks' }, h('span', { class: 'profile-track' }, bar), refTrack),
      h('span', { class: 'profile-values', 'data-row': name }, value, refValue),
    );
    row = { mine, bar, value, refTrack, refBar, refValue };
    this.rows.set(name, row);
    return row;
  }

  private draw(): void {
    this.dirty = false;
    const names = [
      ...(STAGES as readonly string[]),
      ...[...this.avg.keys()].filter((k) => !(STAGES as readonly string[]).includes(k)),
    ];
    const total = sum(names.map((n) => this.avg.get(n) ?? 0));
    const refTotal = this.reference ? sum(names.map((n) => this.reference![n] ?? 0)) : 0;
    // One scale for both rows, so a longer bar is a longer time.
    const scale = Math.max(...names.map((n) => Math.max(this.avg.get(n) ?? 0, this.reference?.[n] ?? 0)), 1e-6);
    if (this.avg.size) {
      const student = this.student.length ? ` · your code in ${this.student.join(', ')}` : ' · all reference';
      const threads = this.threads > 1 ? ` · raster on ${this.threads} threads` : '';
      this.headline.textContent = ` ${this.fps.toFixed(this.fps < 10 ? 1 : 0)} fps · ${total.toFixed(2)} ms a frame${threads}${student}`;
    }
    for (const name of names) {
      const row = this.row(name);
      const ms = this.avg.get(name) ?? 0;
      const mine = (this.student as string[]).includes(name);
      row.mine.hidden = !mine;
      row.bar.classList.toggle('mine', mine);
      row.bar.style.width = `${((100 * ms) / scale).toFixed(1)}%`;
      row.value.textContent =
        this.onePass && IN_VIEWS_PASS.includes(name)
          ? 'in view’s pass'
          : `${ms.toFixed(2)} ms · ${total > 0 ? Math.round((100 * ms) / total) : 0}%`;
      const ref = this.reference?.[name];
      row.refTrack.hidden = ref === undefined;
      row.refValue.hidden = ref === undefined;
      if (ref !== undefined) {
        row.refBar.style.width = `${((100 * ref) / scale).toFixed(1)}%`;
        row.refValue.textContent = `ref ${ref.toFixed(2)} ms · ${refTotal > 0 ? Math.round((100 * ref) / refTotal) : 0}%`;
      }
    }
    this.legend.hidden = this.reference === null;
  }
}

function sum(values: number[]): number {
  return values.reduce((a, b) => a + b, 0);
}
