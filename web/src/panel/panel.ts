// The student-code panel: an editor tab per swappable stage and one for helpers.js,
// a read-only tab for each module the page gives its stages (a lab's coverage.js),
// Run / Stop / Reset, a mine-or-reference switch per stage, the status and errors
// of each tab, export and import, the compare view and the live profiler.
//
// What the panel promises: every edit is saved (storage.ts) from this thread;
// nothing saved, imported or reset ever runs until the student presses Run (or
// picks "mine"); a syntax error is shown before anything is sent; an error or a
// runaway stage leaves the text in the editor untouched.
import './panel.css';
import type { EditorState, TransactionSpec } from '@codemirror/state';
import { EditorView } from '@codemirror/view';
import { h } from '../ui/dom';
import { importSummary, readCodeFile, type CodeByTab } from './code-file';
import { CompareView } from './compare';
import { createState, goTo, markError, replaceAll } from './editor';
import { downloadCode, readPicked } from './file-transfer';
import type { HostEvent, StageHost, StageResult } from '../engine/stage-host';
import { STAGES, type StageName } from '../engine/core';
import { NO_GIVEN, type GivenModules, type LocatedError } from '../engine/student-code';
import { GivenView } from './given-view';
import { StageProfiler } from './profiler';
import {
  errorText,
  givenStatusText,
  helpersStatusText,
  initialStatus,
  runawayText,
  stageStatusText,
  type ShownError,
  type TabStatus,
} from './status';
import { AutoSaver, browserStorage, loadCode, storageProblem, type KeyValueStore } from './storage';
import { checkSource } from './syntax';
import { TABS, isStage, type TabName } from './tabs';

export interface PanelOptions {
  /** Whose code this is: saved and exported per lab. */
  lab?: string;
  storage?: KeyValueStore;
  /** Asks before Reset to starter. */
  confirm?: (message: string) => boolean;
  /** The tab shown first. */
  tab?: TabName;
  /** Each tab's starter code: the demo's (starters.ts) or a lab's. */
  starters: Readonly<Record<TabName, string>>;
  /** The modules the page gives its stages (a lab's, labs/given.ts): a read-only tab
   * each, and sent with every Run for the stage to import by file name. */
  given?: GivenModules;
}

/** What the page (and window.easel.student) can do with a mounted panel. */
export interface PanelHandle {
  readonly element: HTMLElement;
  /** A tab's text now: what is saved, or will be within 300 ms. */
  getCode(tab: TabName): string;
  /** Puts text in a tab, as one undoable edit, and saves it. Does not run it. */
  setText(tab: TabName, text: string): void;
  /** What Run does for the tab: check, send, and report. */
  run(tab: TabName): Promise<StageResult>;
  /** setText, then run: the automation's setCode. */
  setCode(stage: StageName, source: string): Promise<StageResult>;
  useReference(stage: StageName): void;
  /** Every stage back to the reference. */
  stop(): void;
  show(tab: TabName): void;
  /** Saves anything typed and not yet saved, now. */
  flush(): void;
  destroy(): void;
}

export function mountPanel(container: HTMLElement, host: StageHost, opts: PanelOptions): PanelHandle {
  return new CodePanel(container, host, opts);
}

const importsHelpers = (source: string) => /\bfrom\s*['"]\.\/helpers\.js['"]/.test(source);
const isMac = typeof navigator !== 'undefined' && /Mac|iPhone|iPad/.test(navigator.platform);

class CodePanel implements PanelHandle {
  readonly element: HTMLElement;
  private readonly lab: string;
  private readonly starters: Readonly<Record<TabName, string>>;
  private readonly ask: (message: string) => boolean;
  private readonly saver: AutoSaver;
  private readonly states = new Map<TabName, EditorState>();
  private readonly status = new Map<TabName, TabStatus>();
  private readonly runs = new Map<StageName, number>(); // the latest Run of each stage
  private readonly view: EditorView;
  private current: TabName;
  private readonly given: GivenModules;
  private readonly givenView: GivenView;
  /** The given module shown instead of the current tab's code, or null. */
  private viewing: string | null = null;

  private readonly tabButtons = new Map<TabName, HTMLButtonElement>();
  private readonly givenButtons = new Map<string, HTMLButtonElement>();
  private readonly toolbar: HTMLElement;
  private readonly editorBox: HTMLElement;
  private readonly statusLine: HTMLElement;
  private readonly message: HTMLButtonElement;
  private readonly banner: HTMLElement;
  private readonly bannerText: HTMLElement;
  private readonly note: HTMLElement;
  private readonly saving: HTMLElement;
  /** Why saving is off: the store refused to be read, or a tab's last save failed. */
  private storageOff: string | null;
  private readonly unsaved = new Map<TabName, string>();
  private readonly switcher: HTMLElement;
  private readonly mineRadio: HTMLInputElement;
  private readonly referenceRadio: HTMLInputElement;
  private readonly compareButton: HTMLButtonElement;
  private readonly fileInput: HTMLInputElement;
  private readonly compare = new CompareView();
  private readonly profiler = new StageProfiler();
  private readonly cleanup: (() => void)[] = [];

  constructor(
    container: HTMLElement,
    private readonly host: StageHost,
    opts: PanelOptions,
  ) {
    this.lab = opts.lab ?? 'demo';
    this.starters = opts.starters;
    this.given = opts.given ?? NO_GIVEN;
    this.givenView = new GivenView(this.given);
    const store = opts.storage ?? browserStorage;
    this.ask = opts.confirm ?? ((m) => window.confirm(m));
    this.saver = new AutoSaver(store, this.lab, (tab, problem) => this.saved(tab, problem));
    this.storageOff = storageProblem(store, this.lab);

    for (const tab of TABS) {
      const saved = loadCode(store, this.lab, tab);
      this.states.set(
        tab,
        createState(saved ?? this.starters[tab], {
          change: (s) => this.changed(tab, s),
          run: () => void this.run(this.current),
        }),
      );
      this.status.set(tab, initialStatus(saved !== null));
    }
    this.current = opts.tab ?? 'raster';

    // ---- tabs and toolbar ----
    const tablist = h('div', { class: 'code-tabs', role: 'tablist', 'aria-label': 'Stages' });
    for (const tab of TABS) {
      const button = h(
        'button',
        { type: 'button', role: 'tab', class: 'code-tab', id: `code-tab-${tab}`, 'data-tab': tab },
        h('span', { class: 'dot', 'aria-hidden': 'true' }),
        tab === 'helpers' ? 'helpers.js' : tab,
      );
      button.addEventListener('click', () => this.show(tab));
      button.addEventListener('keydown', (e) => this.tabKey(e, button));
      this.tabButtons.set(tab, button);
      tablist.append(button);
    }
    for (const name of this.givenView.names()) {
      const button = givenTab(name);
      button.addEventListener('click', () => this.showGiven(name));
      button.addEventListener('keydown', (e) => this.tabKey(e, button));
      this.givenButtons.set(name, button);
      tablist.append(button);
    }
    const run = h(
      'button',
      { type: 'button', class: 'code-button primary', id: 'code-run', title: `Run (${isMac ? '⌘' : 'Ctrl'}+Enter)` },
      'Run',
      h('kbd', {}, isMac ? '⌘↵' : 'Ctrl ↵'),
    );
    run.addEventListener('click', () => void this.run(this.current));
    const stop = h(
      'button',
      { type: 'button', class: 'code-button', id: 'code-stop', title: 'Every stage back to the reference' },
      'Stop',
    );
    stop.addEventListener('click', () => this.stop());
    const reset = h('button', { type: 'button', class: 'code-button', id: 'code-reset' }, 'Reset to starter');
    reset.addEventListener('click', () => this.resetToStarter(this.current));
    this.mineRadio = h('input', { type: 'radio', name: 'code-mode', id: 'code-mode-mine', value: 'mine' });
    this.referenceRadio = h('input', {
      type: 'radio',
      name: 'code-mode',
      id: 'code-mode-reference',
      value: 'reference',
    });
    this.mineRadio.addEventListener('change', () => this.mineRadio.checked && void this.run(this.current));
    this.referenceRadio.addEventListener(
      'change',
      () => this.referenceRadio.checked && this.useReference(this.current as StageName),
    );
    this.switcher = h(
      'div',
      { class: 'code-switch', role: 'radiogroup', 'aria-label': 'Which code this stage runs' },
      this.mineRadio,
      h('label', { for: 'code-mode-mine' }, 'mine'),
      this.referenceRadio,
      h('label', { for: 'code-mode-reference' }, 'reference'),
    );

    // ---- status, banner, editor, message ----
    this.statusLine = h('p', { class: 'code-status', id: 'code-status', 'aria-live': 'polite' }, '');
    this.bannerText = h('span', {}, '');
    const dismiss = h('button', { type: 'button', class: 'icon-button', 'aria-label': 'Dismiss' }, '×');
    dismiss.addEventListener('click', () => (this.banner.hidden = true));
    this.banner = h(
      'div',
      { class: 'code-banner', id: 'code-banner', role: 'alert', hidden: true },
      this.bannerText,
      dismiss,
    );
    // Stays while saving is off, whatever else the panel says meanwhile.
    this.saving = h('p', { class: 'code-saving', id: 'code-saving', role: 'status', hidden: true }, '');
    this.editorBox = h('div', { class: 'code-editor', id: 'code-editor' });
    this.view = new EditorView({ state: this.states.get(this.current)!, parent: this.editorBox });
    this.message = h('button', {
      type: 'button',
      class: 'code-message',
      id: 'code-message',
      hidden: true,
      title: 'Go to the error',
    });
    this.message.addEventListener('click', () => this.goToError());

    // ---- actions ----
    this.compareButton = h('button', { type: 'button', class: 'code-button', id: 'code-compare-button' }, 'Compare');
    this.compareButton.addEventListener('click', () => void this.runCompare());
    const exportButton = h('button', { type: 'button', class: 'code-button', id: 'code-export' }, 'Export');
    exportButton.addEventListener('click', () => this.exportCode());
    this.fileInput = h('input', {
      type: 'file',
      accept: '.json,application/json',
      id: 'code-import-file',
      class: 'visually-hidden',
      tabindex: -1,
    });
    this.fileInput.addEventListener('change', () => void this.importFile());
    const importButton = h('button', { type: 'button', class: 'code-button', id: 'code-import' }, 'Import');
    importButton.addEventListener('click', () => this.fileInput.click());
    const contract = h('input', { type: 'checkbox', id: 'code-contract', checked: true });
    contract.addEventListener('change', () => host.setContractCheck(contract.checked));
    const contractToggle = h(
      'label',
      { class: 'code-check', title: 'Check every stream after each of your stages (off: faster, unchecked)' },
      contract,
      'Contract check',
    );
    this.note = h('p', { class: 'code-note', id: 'code-note', 'aria-live': 'polite', hidden: true }, '');

    this.toolbar = h('div', { class: 'code-toolbar' }, run, stop, reset, h('span', { class: 'spacer' }), this.switcher);
    this.element = h(
      'section',
      { class: 'code-panel', id: 'code-panel', 'aria-label': 'Your code' },
      h('header', { class: 'code-head' }, h('h2', {}, 'Your code'), tablist),
      this.toolbar,
      this.statusLine,
      this.banner,
      this.saving,
      this.editorBox,
      this.givenView.element,
      this.message,
      h(
        'div',
        { class: 'code-actions' },
        this.compareButton,
        exportButton,
        importButton,
        this.fileInput,
        h('span', { class: 'spacer' }),
        contractToggle,
      ),
      this.note,
      this.compare.element,
      this.profiler.element,
    );
    container.append(this.element);
    // Ctrl/Cmd+Enter anywhere in the panel runs the tab (the editor handles its own);
    // a given module has nothing to run.
    this.element.addEventListener('keydown', (e) => {
      if (e.key === 'Enter' && (e.ctrlKey || e.metaKey) && !e.defaultPrevented && this.viewing === null) {
        e.preventDefault();
        void this.run(this.current);
      }
    });

    // ---- the engine, and the page going away ----
    this.cleanup.push(host.on((e) => this.onEvent(e)));
    const flush = () => this.saver.flush();
    const hidden = () => document.visibilityState === 'hidden' && flush();
    document.addEventListener('visibilitychange', hidden);
    window.addEventListener('pagehide', flush);
    window.addEventListener('beforeunload', flush);
    this.cleanup.push(() => {
      document.removeEventListener('visibilitychange', hidden);
      window.removeEventListener('pagehide', flush);
      window.removeEventListener('beforeunload', flush);
    });
    this.showSaving();
    this.refresh();
  }

  // ---- the handle -----------------------------------------------------------

  getCode(tab: TabName): string {
    return this.stateOf(tab).doc.toString();
  }

  setText(tab: TabName, text: string): void {
    if (this.getCode(tab) === text) return;
    this.apply(tab, replaceAll(this.stateOf(tab), text));
  }

  async setCode(stage: StageName, source: string): Promise<StageResult> {
    this.setText(stage, source);
    return this.run(stage);
  }

  async run(tab: TabName): Promise<StageResult> {
    this.saver.flush();
    if (isStage(tab)) return this.runStage(tab);
    // helpers.js: check it, then send it again to every stage that runs student code.
    const error = checkSource(this.getCode('helpers'), 'helpers');
    if (error) return this.syntaxError('helpers', { ...error, module: 'helpers' });
    this.setError('helpers', null);
    // The stages that run student code, and those stopped by an error in helpers.js.
    const using = STAGES.filter((stage) => {
      const s = this.statusOf(stage);
      return s.mode === 'mine' || s.mode === 'sending' || (s.mode === 'error' && s.error?.module === 'helpers');
    });
    let result: StageResult = { ok: true };
    for (const stage of using) {
      const r = await this.runStage(stage);
      if (!r.ok && result.ok) result = r;
    }
    if (!using.length) this.say('helpers.js has no syntax errors. It is sent along when a stage that imports it runs.');
    return result;
  }

  useReference(stage: StageName): void {
    this.runs.set(stage, (this.runs.get(stage) ?? 0) + 1); // a Run still on its way is void
    this.host.useReference(stage);
    this.status.set(stage, { ...this.statusOf(stage), mode: 'reference', reason: 'switched', sent: null });
    this.refresh();
  }

  stop(): void {
    for (const stage of STAGES) {
      this.runs.set(stage, (this.runs.get(stage) ?? 0) + 1);
      this.host.useReference(stage);
      this.toReference(stage, 'stopped');
    }
    this.refresh();
  }

  /** A stage is back on the reference; one that ran student code says why. */
  private toReference(stage: StageName, reason: TabStatus['reason']): void {
    const s = this.statusOf(stage);
    const ran = s.mode !== 'reference';
    const error = s.error?.kind === 'syntax' ? s.error : null; // the text still has it
    this.status.set(stage, {
      ...s,
      mode: 'reference',
      reason: ran || reason === 'runaway' ? reason : s.reason,
      sent: null,
      error,
    });
  }

  show(tab: TabName): void {
    if (tab === this.current && this.viewing === null) return;
    if (this.viewing !== null) {
      this.viewing = null;
      this.givenView.hide();
      this.editorBox.hidden = false;
    }
    if (tab !== this.current) {
      this.states.set(this.current, this.view.state);
      this.current = tab;
      this.view.setState(this.states.get(tab)!);
    }
    this.refresh();
  }

  /** Shows a given module, read only, in place of the current tab's code. */
  private showGiven(name: string): void {
    this.viewing = name;
    this.givenView.show(name);
    this.editorBox.hidden = true;
    this.refresh();
  }

  flush(): void {
    this.saver.flush();
  }

  destroy(): void {
    this.saver.flush();
    for (const f of this.cleanup) f();
    this.profiler.destroy();
    this.view.destroy();
    this.givenView.destroy();
    this.element.remove();
  }

  // ---- running ----------------------------------------------------------------

  private async runStage(stage: StageName): Promise<StageResult> {
    const source = this.getCode(stage);
    const helpers = this.getCode('helpers');
    const own = checkSource(source, 'stage', this.givenView.names());
    if (own) return this.syntaxError(stage, own);
    if (importsHelpers(source)) {
      const inHelpers = checkSource(helpers, 'helpers');
      if (inHelpers) return this.syntaxError(stage, { ...inHelpers, module: 'helpers' });
    }
    const token = (this.runs.get(stage) ?? 0) + 1;
    this.runs.set(stage, token);
    this.status.set(stage, { ...this.statusOf(stage), mode: 'sending', error: null });
    this.setError(stage, null);
    this.refresh();

    let result: StageResult;
    try {
      result = await this.host.setCode(stage, source, helpers, this.given);
    } catch (error) {
      result = { ok: false, error: { message: error instanceof Error ? error.message : String(error) } };
    }
    if (this.runs.get(stage) !== token) return result; // Stop, a switch or a newer Run came since
    if (result.ok) {
      this.status.set(stage, { mode: 'mine', reason: 'switched', sent: source, error: null });
      if (importsHelpers(source) && this.statusOf('helpers').error?.kind !== 'syntax') this.setError('helpers', null);
    } else {
      this.host.useReference(stage); // a stage that did not start is on the reference
      this.fail(stage, { ...result.error, kind: 'load' });
    }
    this.refresh();
    return result;
  }

  /** Shows a syntax error found before sending; nothing was sent. */
  private syntaxError(tab: TabName, error: LocatedError): StageResult {
    const shown: ShownError = { ...error, kind: 'syntax' };
    this.status.set(tab, { ...this.statusOf(tab), error: shown });
    const where = error.module === 'helpers' ? 'helpers' : tab;
    if (where !== tab) this.status.set(where, { ...this.statusOf(where), error: shown });
    this.setError(where, shown);
    if (where !== this.current && tab === this.current) this.show(where);
    this.refresh();
    return { ok: false, error };
  }

  /** A stage that failed to start or failed while running: it is on the reference now. */
  private fail(stage: StageName, error: ShownError): void {
    this.status.set(stage, { mode: 'error', reason: 'switched', sent: null, error });
    const where: TabName = error.module === 'helpers' ? 'helpers' : stage;
    if (where === 'helpers') this.status.set('helpers', { ...this.statusOf('helpers'), error });
    this.setError(where, error);
  }

  private onEvent(e: HostEvent): void {
    switch (e.type) {
      case 'stage-error':
        this.runs.set(e.stage, (this.runs.get(e.stage) ?? 0) + 1);
        this.fail(e.stage, { ...e.error, kind: e.kind });
        this.refresh();
        break;
      case 'runaway':
        for (const stage of STAGES) {
          this.runs.set(stage, (this.runs.get(stage) ?? 0) + 1);
          this.toReference(stage, stage === e.stage ? 'runaway' : 'restarted');
        }
        this.bannerText.textContent = runawayText(e.stage);
        this.banner.hidden = false;
        this.refresh();
        break;
      case 'profile':
        this.profiler.update(e);
        break;
    }
  }

  private async runCompare(): Promise<void> {
    this.compareButton.disabled = true;
    this.compareButton.textContent = 'Comparing…';
    try {
      const pictures = await this.host.compare();
      this.compare.show(pictures);
      this.profiler.setReference(pictures.referenceStages);
    } catch (error) {
      this.say(`Could not compare: ${error instanceof Error ? error.message : String(error)}`, 'problem');
    } finally {
      this.compareButton.disabled = false;
      this.compareButton.textContent = 'Compare';
    }
  }

  // ---- editing, saving, files ---------------------------------------------------

  private stateOf(tab: TabName): EditorState {
    return tab === this.current ? this.view.state : this.states.get(tab)!;
  }

  private statusOf(tab: TabName): TabStatus {
    return this.status.get(tab)!;
  }

  /** A transaction on any tab's state, shown or not; text changes are saved. */
  private apply(tab: TabName, spec: TransactionSpec): void {
    if (tab === this.current) {
      this.view.dispatch(spec); // the update listener saves
      return;
    }
    const tr = this.states.get(tab)!.update(spec);
    this.states.set(tab, tr.state);
    if (tr.docChanged) this.changed(tab, tr.state);
  }

  private changed(tab: TabName, state: EditorState): void {
    this.saver.edit(tab, state.doc.toString());
    if (tab === this.current) this.refreshStatusLine();
  }

  private setError(tab: TabName, error: ShownError | null): void {
    if (error === null && tab === 'helpers') this.status.set('helpers', { ...this.statusOf('helpers'), error: null });
    this.apply(tab, markError(this.stateOf(tab), error));
  }

  private resetToStarter(tab: TabName): void {
    if (this.getCode(tab) === this.starters[tab]) {
      this.say(`The ${tab} tab already holds the starter code.`);
      return;
    }
    const name = tab === 'helpers' ? 'helpers.js' : `${tab} stage`;
    if (
      !this.ask(
        `Replace your ${name} code with the starter code?\n\nYour text stays in the editor's undo history: press ${isMac ? '⌘' : 'Ctrl'}+Z to bring it back.`,
      )
    )
      return;
    this.show(tab);
    this.apply(tab, replaceAll(this.stateOf(tab), this.starters[tab]));
    this.say(
      `The ${name} is back to the starter code (${isMac ? '⌘' : 'Ctrl'}+Z undoes it). It runs when you press Run.`,
    );
  }

  private exportCode(): void {
    this.saver.flush();
    const code: CodeByTab = {};
    for (const tab of TABS) code[tab] = this.getCode(tab);
    this.say(`Exported every tab to ${downloadCode(this.lab, code)}.`);
  }

  private async importFile(): Promise<void> {
    const file = await readPicked(this.fileInput);
    if (!file) return;
    if ('error' in file) {
      this.say(`Could not read ${file.name}: ${file.error}; kept all your current code.`, 'problem');
      return;
    }
    const result = readCodeFile(file.text, this.lab);
    for (const tab of TABS) {
      const source = result.code[tab];
      if (source === undefined) continue;
      this.setText(tab, source);
      const s = this.statusOf(tab);
      if (s.mode === 'reference') this.status.set(tab, { ...s, reason: 'imported' });
    }
    this.saver.flush();
    this.say(importSummary(result, file.name), result.problems.length ? 'problem' : 'info');
    this.refresh();
  }

  /** A save's outcome: a failure is shown until that tab saves again. */
  private saved(tab: TabName, problem: string | null): void {
    if (problem) this.unsaved.set(tab, problem);
    else {
      this.unsaved.delete(tab);
      this.storageOff = null; // the store took it after all
    }
    this.showSaving();
  }

  private showSaving(): void {
    const text = [...this.unsaved.values()].pop() ?? this.storageOff;
    this.saving.textContent = text ?? '';
    this.saving.hidden = !text;
  }

  private say(text: string, tone: 'info' | 'problem' = 'info'): void {
    this.note.textContent = text;
    this.note.classList.toggle('problem', tone === 'problem');
    this.note.hidden = false;
  }

  // ---- showing the state ------------------------------------------------------

  /** The arrow keys move along the tabs, the given modules' included, round the ends. */
  private tabKey(e: KeyboardEvent, button: HTMLButtonElement): void {
    const step = e.key === 'ArrowRight' ? 1 : e.key === 'ArrowLeft' ? -1 : 0;
    if (!step) return;
    e.preventDefault();
    const buttons = [...this.tabButtons.values(), ...this.givenButtons.values()];
    const next = buttons[(buttons.indexOf(button) + step + buttons.length) % buttons.length];
    next.click();
    next.focus();
  }

  private goToError(): void {
    const error = this.statusOf(this.current).error;
    if (!error || error.line === undefined) return;
    const tab: TabName = error.module === 'helpers' ? 'helpers' : this.current;
    this.show(tab);
    goTo(this.view, error.line, error.column);
  }

  private running(): StageName[] {
    return STAGES.filter((s) => this.statusOf(s).mode === 'mine');
  }

  private refresh(): void {
    for (const tab of TABS) {
      const button = this.tabButtons.get(tab)!;
      const s = this.statusOf(tab);
      const selected = tab === this.current && this.viewing === null;
      button.setAttribute('aria-selected', String(selected));
      button.tabIndex = selected ? 0 : -1;
      button.dataset.mode =
        tab === 'helpers'
          ? s.error
            ? 'error'
            : 'helpers'
          : s.error?.kind === 'syntax' && s.mode !== 'mine'
            ? 'error'
            : s.mode;
    }
    for (const [name, button] of this.givenButtons) {
      button.setAttribute('aria-selected', String(name === this.viewing));
      button.tabIndex = name === this.viewing ? 0 : -1;
    }
    this.toolbar.hidden = this.viewing !== null;
    const stage = isStage(this.current);
    this.switcher.hidden = !stage;
    if (stage) {
      const mode = this.statusOf(this.current).mode;
      this.mineRadio.checked = mode === 'mine' || mode === 'sending';
      this.referenceRadio.checked = !this.mineRadio.checked;
    }
    this.refreshStatusLine();
    const error = this.viewing === null ? this.statusOf(this.current).error : null;
    this.message.hidden = !error;
    this.message.textContent = error ? errorText(error) : '';
    this.message.disabled = !error || error.line === undefined;
  }

  private refreshStatusLine(): void {
    if (this.viewing !== null) {
      this.statusLine.textContent = givenStatusText(this.viewing);
      this.statusLine.dataset.mode = 'given';
      return;
    }
    const tab = this.current;
    const s = this.statusOf(tab);
    const text = isStage(tab) ? stageStatusText(tab, s, this.getCode(tab)) : helpersStatusText(s, this.running());
    if (this.statusLine.textContent !== text) this.statusLine.textContent = text;
    this.statusLine.dataset.mode = s.error ? 'error' : s.mode;
  }
}

/** A given module's tab: its file name, marked as the lab's and read only. */
function givenTab(name: string): HTMLButtonElement {
  return h(
    'button',
    {
      type: 'button',
      role: 'tab',
      class: 'code-tab code-tab-given',
      id: `code-given-tab-${name.replace(/\.js$/, '')}`,
      'data-given': name,
      title: `${name} is given by the lab, read only: your stage imports it; it is not saved or exported with your code`,
    },
    name,
    h('span', { class: 'code-tab-badge' }, 'read only'),
  );
}
