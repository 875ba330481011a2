// The render thread in Node: the real render loop (render-loop.ts) and stage slots
// (stage-slots.ts) on the real module, asked for one frame at a time as requests.ts
// asks when the state changes, with what the loop posts to the page kept instead.
import type { EaselCore } from '../../web/src/engine/core';
import type { Options } from '../../web/src/engine/options';
import type { FrameMessage, StageErrorMessage } from '../../web/src/engine/protocol';
import { RenderLoop } from '../../web/src/engine/worker/render-loop';
import { type StageFailure, StageSlots } from '../../web/src/engine/worker/stage-slots';

/** What the loop posted while it drew one frame, with the first NaN in the depth
 * buffer at that moment (-1 for none). */
export type Heard = (
  | { type: 'frame'; student: boolean; pixels: Uint8ClampedArray }
  | { type: 'stage-error'; failure: StageFailure }
  | { type: 'error'; message: string }
) & { nanAt: number };

type Posted = FrameMessage | StageErrorMessage | { type: 'error'; message: string };

export class RenderThread {
  readonly slots = new StageSlots();
  private readonly loop: RenderLoop;
  private version = 0;
  private heard: Heard[] = [];

  constructor(private readonly core: EaselCore) {
    this.loop = new RenderLoop({ postMessage: (m) => this.hear(m as Posted) }, this.slots);
    this.loop.run(false); // a frame when asked for, not continuously
    this.loop.start(core, 'transfer');
  }

  /** The shading of the core and of the frame student stages see, as requests.ts sets both. */
  shade(shading: NonNullable<Options['shading']>): void {
    this.core.set({ shading });
    this.loop.look.shading = this.loop.frameLook.shading = shading;
  }

  /** A frame of the state as it is now: what the loop posted until it drew one, or gave up. */
  async frame(): Promise<Heard[]> {
    this.heard = [];
    const version = ++this.version;
    this.loop.received(version);
    this.loop.changed();
    await new Promise<void>((resolve) => this.loop.whenRendered(version, () => resolve()));
    return this.heard;
  }

  private hear(m: Posted): void {
    const depth = this.core.depth();
    const nanAt = depth ? depth.findIndex(Number.isNaN) : -1;
    if (m.type === 'frame') {
      this.heard.push({ type: 'frame', student: m.student !== 0, pixels: m.pixels!.slice(), nanAt });
      this.loop.release(0, m.pixels); // as the page does once it has drawn it
    } else if (m.type === 'stage-error') {
      this.heard.push({ type: 'stage-error', failure: { stage: m.stage, kind: m.kind, error: m.error }, nanAt });
    } else this.heard.push({ type: 'error', message: m.message, nanAt });
  }
}
