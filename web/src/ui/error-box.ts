// A visible message for what went wrong (a model file that does not load, a bad
// option), shown over the canvas until dismissed or until the next load succeeds.
import { h } from './dom';

export class ErrorBox {
  readonly element: HTMLElement;
  private readonly title: HTMLElement;
  private readonly message: HTMLElement;

  constructor() {
    this.title = h('strong', {}, '');
    this.message = h('pre', { class: 'message', id: 'error-message' }, '');
    const close = h('button', { type: 'button', class: 'close', 'aria-label': 'Dismiss' }, '×');
    close.addEventListener('click', () => this.hide());
    this.element = h(
      'div',
      { class: 'error-box', id: 'error', role: 'alert', hidden: true },
      close,
      this.title,
      this.message,
    );
  }

  show(title: string, message: string): void {
    this.title.textContent = title;
    this.message.textContent = message;
    this.element.hidden = false;
  }

  hide(): void {
    this.element.hidden = true;
  }
}
