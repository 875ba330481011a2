// The tabs of the modules a lab gives its stages (labs/given.ts), such as
// coverage.js: each shown read only, in an editor of its own, so that the student
// reads what their stage imports. Nothing shown here is saved, exported or sent:
// the page loads the lab's own text wherever the stage runs.
import type { EditorState } from '@codemirror/state';
import { EditorView } from '@codemirror/view';
import type { GivenModules } from '../engine/student-code';
import { h } from '../ui/dom';
import { createReadOnlyState } from './editor';

export class GivenView {
  readonly element: HTMLElement;
  private view: EditorView | null = null;
  private readonly states = new Map<string, EditorState>();
  private shown: string | null = null;

  constructor(private readonly given: GivenModules) {
    this.element = h('div', { class: 'code-editor code-given', id: 'code-given', hidden: true });
  }

  /** The given modules' file names, in the order the lab lists them. */
  names(): string[] {
    return Object.keys(this.given);
  }

  /** Shows module `name`, where it was last scrolled and selected. */
  show(name: string): void {
    this.keep();
    const state = this.states.get(name) ?? createReadOnlyState(this.given[name]);
    if (this.view) this.view.setState(state);
    else this.view = new EditorView({ state, parent: this.element });
    this.shown = name;
    this.element.hidden = false;
  }

  hide(): void {
    this.keep();
    this.shown = null;
    this.element.hidden = true;
  }

  destroy(): void {
    this.view?.destroy();
  }

  /** Keeps the state of the module shown now, to show it again as it was. */
  private keep(): void {
    if (this.view && this.shown !== null) this.states.set(this.shown, this.view.state);
  }
}
