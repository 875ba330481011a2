// Inspect mode (docs/design.md, The pixel inspector): the I key or the Inspect
// button freezes the frame; a click or tap on a pixel, or the arrow keys, open the
// pixel's story beside the picture (inspector-panel.ts); Esc or the button leave.
// While inspecting the camera holds still, so the frame inspected is the one shown.
import type { Renderer } from '../engine/page/renderer';
import type { PixelStory } from '../engine/pixel-story';
import { h } from './dom';
import { renderStory } from './inspector-panel';
import type { OrbitControls } from './orbit-controls';

export interface InspectorHost {
  renderer: Renderer;
  orbit: OrbitControls;
  continuous(): boolean;
  setContinuous(on: boolean): void;
}

export class Inspector {
  readonly button: HTMLButtonElement;
  readonly panel: HTMLElement;
  private readonly marker: HTMLElement;
  private readonly body: HTMLElement;
  private active = false;
  private resume = true; // the frame setting to go back to
  private at: { x: number; y: number } | null = null;
  private asking = false; // a request is out; the newest pixel asked for meanwhile waits
  private waiting = false;
  private readonly moved = { id: -1, x: 0, y: 0 }; // a press that moves far is a drag, not a click

  constructor(
    private readonly canvas: HTMLCanvasElement,
    frame: HTMLElement,
    private readonly host: InspectorHost,
  ) {
    this.button = h('button', { class: 'inspect-button', type: 'button', 'aria-pressed': 'false' }, 'Inspect');
    this.button.addEventListener('click', () => this.toggle());
    this.marker = h('div', { class: 'pixel-marker', hidden: true });
    frame.append(this.marker);
    this.body = h('div', { class: 'inspector-body' });
    const close = h('button', { class: 'inspector-close', type: 'button', 'aria-label': 'Leave inspect mode' }, '×');
    close.addEventListener('click', () => this.leave());
    this.panel = h(
      'aside',
      { class: 'inspector', hidden: true, 'aria-label': 'Pixel inspector' },
      h('header', {}, h('h2', {}, 'Pixel inspector'), close),
      this.body,
    );
    canvas.addEventListener('pointerdown', this.pointerDown);
    canvas.addEventListener('pointerup', this.pointerUp);
    window.addEventListener('keydown', this.keyDown);
    new ResizeObserver(() => this.placeMarker()).observe(canvas);
  }

  toggle(): void {
    if (this.active) this.leave();
    else this.enter();
  }

  enter(): void {
    if (this.active) return;
    this.active = true;
    this.resume = this.host.continuous();
    this.host.setContinuous(false);
    this.host.orbit.enabled = false;
    this.button.setAttribute('aria-pressed', 'true');
    this.canvas.classList.add('inspecting');
    this.panel.hidden = false;
    this.body.replaceChildren(
      h('p', { class: 'inspector-hint' }, 'Click a pixel of the picture, or use the arrow keys.'),
    );
  }

  leave(): void {
    if (!this.active) return;
    this.active = false;
    this.at = null;
    this.host.orbit.enabled = true;
    this.host.setContinuous(this.resume);
    this.button.setAttribute('aria-pressed', 'false');
    this.canvas.classList.remove('inspecting');
    this.panel.hidden = true;
    this.marker.hidden = true;
  }

  /** A new frame is shown (a setting changed while inspecting): tell the chosen pixel's story in it. */
  shown(): void {
    if (this.active && this.at) void this.ask();
  }

  private pointerDown = (e: PointerEvent): void => {
    if (!this.active) return;
    this.moved.id = e.pointerId;
    this.moved.x = e.clientX;
    this.moved.y = e.clientY;
  };

  // A click or a tap: the pointer let go near where it went down.
  private pointerUp = (e: PointerEvent): void => {
    if (!this.active || e.pointerId !== this.moved.id) return;
    if (Math.hypot(e.clientX - this.moved.x, e.clientY - this.moved.y) > 6) return;
    const box = this.canvas.getBoundingClientRect();
    const x = Math.floor(((e.clientX - box.left) * this.canvas.width) / box.width);
    const y = Math.floor(((e.clientY - box.top) * this.canvas.height) / box.height);
    this.select(x, y);
  };

  private keyDown = (e: KeyboardEvent): void => {
    const t = e.target as HTMLElement | null;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA' || t.isContentEditable))
      return;
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === 'i' || e.key === 'I') this.toggle();
    else if (e.key === 'Escape' && this.active) this.leave();
    else if (this.active && e.key.startsWith('Arrow')) this.step(e.key, e.shiftKey ? 10 : 1);
    else return;
    e.preventDefault();
  };

  private step(key: string, by: number): void {
    const { x, y } = this.at ?? { x: this.canvas.width >> 1, y: this.canvas.height >> 1 };
    const dx = key === 'ArrowLeft' ? -by : key === 'ArrowRight' ? by : 0;
    const dy = key === 'ArrowUp' ? -by : key === 'ArrowDown' ? by : 0;
    this.select(x + dx, y + dy);
  }

  private select(x: number, y: number): void {
    this.at = {
      x: Math.max(0, Math.min(this.canvas.width - 1, x)),
      y: Math.max(0, Math.min(this.canvas.height - 1, y)),
    };
    this.placeMarker();
    void this.ask();
  }

  /** One request at a time; pixels chosen meanwhile are asked for once it is back. */
  private async ask(): Promise<void> {
    if (this.asking) {
      this.waiting = true;
      return;
    }
    this.asking = true;
    const { x, y } = this.at!;
    let story: PixelStory | null = null;
    let failure = '';
    try {
      story = await this.host.renderer.inspect(x, y);
    } catch (error) {
      failure = error instanceof Error ? error.message : String(error);
    }
    this.asking = false;
    if (!this.active) return;
    if (this.waiting) {
      this.waiting = false;
      void this.ask();
      return;
    }
    this.body.replaceChildren(
      story ? renderStory(story) : h('p', { class: 'inspector-error', role: 'alert' }, failure),
    );
  }

  private placeMarker(): void {
    if (!this.at || !this.active) return;
    const box = this.canvas.getBoundingClientRect();
    const sx = box.width / this.canvas.width,
      sy = box.height / this.canvas.height;
    Object.assign(this.marker.style, {
      left: `${this.at.x * sx}px`,
      top: `${this.at.y * sy}px`,
      width: `${Math.max(sx, 1)}px`,
      height: `${Math.max(sy, 1)}px`,
    });
    this.marker.hidden = false;
  }
}
