// The pixel inspector on a check's pictures: a click on a pixel of a check's
// picture (yours, the reference's or the differences) tells that pixel's story in
// the frame the check drew, with its scene, options and size and the student's
// stages as the check ran them (the check thread runs the check again:
// check-inspect.ts), in a panel like the live picture's inspector, yours beside
// the reference. The live picture is not touched: its own inspector is left, and
// the picture runs on as it did.
import type { StageName } from '../../engine/core';
import type { PixelStory } from '../../engine/pixel-story';
import { h } from '../../ui/dom';
import type { Inspector } from '../../ui/inspector';
import { renderStory } from '../../ui/inspector-panel';
import type { LabCode } from '../check-protocol';
import type { LabChecker } from '../checker';
import type { CheckResult } from '../lab-check';
import type { CheckList, CheckPixel } from './results';

/** The lab's checks as they last ran, and the stories of their pictures' pixels. */
export class CheckStories {
  private last: { code: LabCode; results: readonly CheckResult[] } | null = null;

  constructor(
    private readonly lab: { number: number; checks: readonly { id: string; title: string }[] },
    private readonly checker: LabChecker,
  ) {}

  /** The checks ran on `code`: their pictures are the ones inspected from now on. */
  ran(code: LabCode, results: readonly CheckResult[]): void {
    this.last = { code, results };
  }

  /** The result of check `id` from the last run. */
  result(id: string): CheckResult | undefined {
    return this.last?.results.find((r) => r.id === id);
  }

  /** The story of pixel (x, y), row 0 at the top, of check `id`'s picture, in the frame the check drew. */
  async inspect(id: string, x: number, y: number): Promise<PixelStory> {
    const check = this.lab.checks.findIndex((c) => c.id === id);
    if (check < 0)
      throw new Error(
        `inspectCheck: there is no check ${JSON.stringify(id)}; the checks are ${this.lab.checks.map((c) => c.id).join(', ')}`,
      );
    if (!this.last) throw new Error('inspectCheck: the checks have not run yet: press Check, or Run your code');
    const picture = this.result(id)?.picture;
    if (!picture) throw new Error(`inspectCheck: the check '${id}' showed no picture when the checks last ran`);
    if (!picture.frames)
      throw new Error(
        `inspectCheck: the pictures of the check '${id}' are not frames of the pipeline: no pixel of them has a story`,
      );
    if (picture.frames.refused) throw new Error(`inspectCheck: ${picture.frames.refused}`);
    // The pixel is checked where the frame is, as the live inspector's (EaselCore.checkPixel).
    const { yours, reference, frames } = picture;
    return this.checker.inspect(this.lab.number, this.last.code, { check, frames, x, y, yours, reference });
  }
}

/** The panel: open on a check's pixel, Esc or × to close; the live inspector opening closes it. */
export class CheckInspector {
  readonly panel: HTMLElement;
  private readonly scene: HTMLElement;
  private readonly body: HTMLElement;
  private at: CheckPixel | null = null;
  private asking = false; // a request is out; the newest pixel asked for meanwhile waits
  private waiting = false;

  constructor(
    private readonly stories: CheckStories,
    private readonly checks: CheckList,
    private readonly live: Inspector,
    private readonly stages: readonly StageName[],
  ) {
    const close = h('button', { class: 'inspector-close', type: 'button', 'aria-label': 'Close the inspector' }, '×');
    close.addEventListener('click', () => this.close());
    this.scene = h('p', { class: 'check-inspector-scene' });
    this.body = h('div', { class: 'inspector-body' });
    this.panel = h(
      'aside',
      { class: 'inspector check-inspector', hidden: true, 'aria-label': "Pixel inspector: a check's frame" },
      h('header', {}, h('h2', {}, 'Pixel inspector'), close),
      this.scene,
      this.body,
    );
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.at) this.close();
    });
    // The live picture's inspector and this one share the text's column: one at a time.
    new MutationObserver(() => {
      if (!live.panel.hidden) this.close();
    }).observe(live.panel, { attributes: true, attributeFilter: ['hidden'] });
  }

  /** Opens the panel on a pixel of a check's picture. */
  open(at: CheckPixel): void {
    this.live.leave();
    this.at = at;
    this.checks.mark(at);
    this.panel.hidden = false;
    void this.ask();
  }

  close(): void {
    if (!this.at) return;
    this.at = null;
    this.checks.mark(null);
    this.panel.hidden = true;
  }

  /** The checks ran again: the same pixel's story in the new frame, while the check still shows a picture. */
  refresh(): void {
    if (this.at) void this.ask();
  }

  /** One request at a time (each draws the check again); pixels chosen meanwhile are asked for once it is back. */
  private async ask(): Promise<void> {
    if (this.asking) {
      this.waiting = true;
      return;
    }
    this.asking = true;
    const { id, x, y } = this.at!;
    const result = this.stories.result(id);
    const picture = result?.picture;
    this.scene.textContent = picture
      ? `Check “${result.title}” (${id}): pixel (${x}, ${y}) of the ${picture.width} × ${picture.height} frame it drew with your ${this.stages.join(' and ')} stage, beside the same frame all on the reference.`
      : `Check ${id}`;
    this.body.replaceChildren(h('p', { class: 'inspector-hint' }, 'Drawing the check’s frame again…'));
    let shown: HTMLElement;
    try {
      shown = renderStory(await this.stories.inspect(id, x, y));
    } catch (error) {
      shown = h(
        'p',
        { class: 'inspector-error', role: 'alert' },
        error instanceof Error ? error.message : String(error),
      );
    }
    this.asking = false;
    if (!this.at) return;
    if (this.waiting) {
      this.waiting = false;
      void this.ask();
      return;
    }
    this.body.replaceChildren(shown);
  }
}
