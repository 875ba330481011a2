// The frame-rate bar above the picture: frames per second, the render thread's
// time per frame, the triangles in and drawn and the raster stage's threads (the
// code panel's profile has the time per stage). It sits above the picture, never over it. Samples go into fixed
// rings; the text is rewritten four times a second, averaging the frames
// presented in the last second.
import type { FrameMessage } from '../engine/protocol';
import { formatCount, h } from './dom';

const RING = 240;
const WINDOW_MS = 1000;

export class FrameBar {
  readonly element: HTMLElement;
  private readonly fps: HTMLElement;
  private readonly frame: HTMLElement;
  private readonly triangles: HTMLElement;

  // Rings of samples, one slot per presented frame.
  private readonly times = new Float64Array(RING);
  private readonly frameMs = new Float64Array(RING);
  private count = 0;
  private last: FrameMessage | null = null;

  constructor() {
    this.fps = h('span', { class: 'fps' }, '–');
    this.frame = h('span', { class: 'frame-ms' }, '');
    this.triangles = h('span', { class: 'tris' }, '');
    this.element = h(
      'div',
      { class: 'frame-bar', id: 'frame-bar', 'aria-live': 'off' },
      h('span', { class: 'headline' }, this.fps, h('span', { class: 'unit' }, 'fps')),
      this.frame,
      this.triangles,
    );
    setInterval(() => this.draw(), 250);
  }

  /** One presented frame and its render-thread timings. */
  add(frame: FrameMessage, time: number): void {
    const i = this.count % RING;
    this.times[i] = time;
    this.frameMs[i] = frame.frameMs;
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
    this.fps.textContent = n > 1 ? fps.toFixed(fps < 10 ? 1 : 0) : '–';
    this.frame.textContent = `${mean(this.frameMs, this.count, n).toFixed(2)} ms / frame`;
    const stats = this.last?.stats;
    if (stats) {
      const threads = stats.threads > 1 ? ` · ${stats.threads} threads` : '';
      this.triangles.textContent = `${formatCount(stats.trianglesIn)} triangles in · ${formatCount(stats.trianglesDrawn)} drawn${threads}`;
    }
  }
}

function mean(ring: Float64Array, count: number, n: number): number {
  let sum = 0;
  for (let k = 0; k < n; k++) sum += ring[(count - 1 - k) % RING];
  return sum / n;
}
