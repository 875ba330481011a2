// The compare view: the student's picture, the reference's and the heat map of the
// pixels that differ, side by side, with the count.
import { formatCount, h } from '../ui/dom';
import type { ComparePictures } from '../engine/stage-host';

export function differingText(p: Pick<ComparePictures, 'differing' | 'width' | 'height'>): string {
  if (p.differing === 0) return 'identical: 0 pixels differ';
  const share = (100 * p.differing) / Math.max(1, p.width * p.height);
  const percent = share < 0.01 ? '< 0.01' : share.toFixed(share < 1 ? 2 : 1);
  return `${formatCount(p.differing)} ${p.differing === 1 ? 'pixel differs' : 'pixels differ'} (${percent}% of ${p.width} × ${p.height})`;
}

export class CompareView {
  readonly element: HTMLElement;
  private readonly count: HTMLElement;
  private readonly canvases: HTMLCanvasElement[];

  constructor() {
    const figure = (label: string, id: string) => {
      const canvas = h('canvas', { id, width: 1, height: 1 });
      const element = h(
        'figure',
        { tabindex: 0, role: 'button', 'aria-label': `${label}: enlarge or shrink` },
        canvas,
        h('figcaption', {}, label),
      );
      return { canvas, element };
    };
    const parts = [
      figure('Yours', 'compare-student'),
      figure('Reference', 'compare-reference'),
      figure('Differences', 'compare-heat'),
    ];
    this.canvases = parts.map((p) => p.canvas);
    // A click shows one picture across the panel, pixel for pixel where it fits;
    // another click shows the three again.
    const pictures = h('div', { class: 'compare-pictures' }, ...parts.map((p) => p.element));
    for (const { element } of parts) {
      const toggle = () => {
        const zoom = !element.classList.contains('chosen');
        for (const p of parts) p.element.classList.toggle('chosen', zoom && p.element === element);
        pictures.classList.toggle('zoomed', zoom);
      };
      element.addEventListener('click', toggle);
      element.addEventListener(
        'keydown',
        (e) => (e.key === 'Enter' || e.key === ' ') && (e.preventDefault(), toggle()),
      );
    }
    this.count = h('span', { class: 'compare-count', id: 'compare-count' }, '');
    const close = h('button', { type: 'button', class: 'icon-button', 'aria-label': 'Close the comparison' }, '×');
    close.addEventListener('click', () => this.hide());
    this.element = h(
      'section',
      { class: 'code-compare', id: 'code-compare', hidden: true, 'aria-label': 'Your picture against the reference' },
      h('h3', {}, 'Compare ', this.count, close),
      pictures,
      h('p', { class: 'compare-hint' }, 'Click a picture to see it large.'),
    );
  }

  show(p: ComparePictures): void {
    [p.student, p.reference, p.heat].forEach((image, i) => {
      const canvas = this.canvases[i];
      canvas.width = image.width;
      canvas.height = image.height;
      canvas.getContext('2d')!.putImageData(image, 0, 0);
    });
    this.count.textContent = differingText(p);
    this.element.classList.toggle('identical', p.differing === 0);
    this.element.hidden = false;
  }

  hide(): void {
    this.element.hidden = true;
  }
}
