// The live profiler over the canvas: frames per second, the render thread's time
// per frame, and where that time goes, stage by stage (the paper's Table 1 and
// Figure 7, live). Samples go into fixed rings; the text is rewritten four times a
// second, averaging the frames presented in the last second.
import type { FrameMessage } from '../engine/renderer';
import { STAGES } from '../engine/renderer';
import { formatCount, h } from './dom';

const ROWS = [...STAGES, 'present'] as const;
const RING = 240;
const WINDOW_MS = 1000;

export class StatsOverlay {
  readonly element: HTMLElement;
  private readonly fps: HTMLElement;
  private readonly frame: HTMLElement;
  private readonly triangles: HTMLElement;
  private readonly values: HTMLElement[] = [];
  private readonly bars: HTMLElement[] = [];

  // Rings of samples, one slot per presented frame.
  private readonly times = new Float64Array(RING);
  private readonly frameMs = new Float64Array(RING);
  private readonly stageMs = ROWS.map(() => new Float64Array(RING));
  private readonly means = new Float64Array(ROWS.length);
  private count = 0;
  private last: FrameMessage | null = null;

  constructor() {
    this.fps = h('span', { class: 'fps' }, '–');
    this.frame = h('span', { class: 'frame-ms' }, '');
    this.triangles = h('div', { class: 'tris' }, '');
    const table = h('div', { class: 'stages' });
    for (const row of ROWS) {
      const value = h('span', { class: 'ms' }, '');
      const bar = h('span', { class: `bar stage-${row}` });
      this.values.push(value);
      this.bars.push(bar);
      table.append(h('span', { class: 'name' }, row), h('span', { class: 'track' }, bar), value);
    }
    this.element = h(
      'div',
      { class: 'overlay', id: 'overlay', 'aria-live': 'off' },
      h('div', { class: 'headline' }, this.fps, h('span', { class: 'unit' }, 'fps'), this.frame),
      table,
      this.triangles,
    );
    setInterval(() => this.draw(), 250);
  }

  /** One presented frame: its render-thread timings and how long presenting took. */
  add(frame: FrameMessage, presentMs: number, time: number): void {
    const i = this.count % RING;
    this.times[i] = time;
    this.frameMs[i] = frame.frameMs;
    for (let s = 0; s < STAGES.length; s++) this.stageMs[s][i] = frame.ms[s];
    this.stageMs[STAGES.length][i] = presentMs;
    this.count++;
    this.last = frame;
  }

  private draw(): void {
    const now = performance.now();
    // The frames presented in the last second, newest first.
    let n = 0;
    const available = Math.min(this.count, RING);
    while (n < available && now - this.times[(this.count - 1 - n) % RING] <= WINDOW_MS) n++;
    if (n === 0) {
      this.fps.textContent = '0';
      return;
    }
    const oldest = this.times[(this.count - n) % RING];
    const newest = this.times[(this.count - 1) % RING];
    const fps = n > 1 ? ((n - 1) * 1000) / Math.max(newest - oldest, 1e-3) : 0;
    let total = 0;
    for (let r = 0; r < ROWS.length; r++) total += this.means[r] = mean(this.stageMs[r], this.count, n);
    total = Math.max(total, 1e-6);
    const frameMs = mean(this.frameMs, this.count, n);

    this.fps.textContent = n > 1 ? fps.toFixed(fps < 10 ? 1 : 0) : '–';
    this.frame.textContent = `${frameMs.toFixed(2)} ms / frame`;
    for (let r = 0; r < ROWS.length; r++) {
      this.values[r].textContent = this.means[r].toFixed(2);
      this.bars[r].style.width = `${((100 * this.means[r]) / total).toFixed(1)}%`;
    }
    const stats = this.last?.stats;
    if (stats) {
      this.triangles.textContent = `${formatCount(stats.trianglesIn)} triangles in · ${formatCount(stats.trianglesDrawn)} drawn`;
    }
  }
}

function mean(ring: Float64Array, count: number, n: number): number {
  let sum = 0;
  for (let k = 0; k < n; k++) sum += ring[(count - 1 - k) % RING];
  return sum / n;
}
