// Never losing work: every tab's text is kept in localStorage, per lab and tab,
// from the main thread, so no trouble in the render thread can take it. Edits are
// saved 300 ms after typing pauses (well within a second) and at once when the page
// is hidden or closed. Only text is kept: saved code never runs by itself.
import type { TabName } from './tabs';

/** The part of the Web Storage API used here (localStorage, or a Map in tests). */
export interface KeyValueStore {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

export const SAVE_DELAY_MS = 300;

/** The browser's localStorage, looked up at each call: where the browser refuses the
 * page its storage (site data blocked), even reading window.localStorage throws,
 * and that must be a save that failed, not a page that failed to start. */
export const browserStorage: KeyValueStore = {
  getItem: (key) => window.localStorage.getItem(key),
  setItem: (key, value) => window.localStorage.setItem(key, value),
  removeItem: (key) => window.localStorage.removeItem(key),
};

export function storageKey(lab: string, tab: TabName): string {
  return `easel.code.${lab}.${tab}`;
}

/** The saved text of a tab, or null when nothing is saved (or storage is unavailable). */
export function loadCode(store: KeyValueStore, lab: string, tab: TabName): string | null {
  try {
    return store.getItem(storageKey(lab, tab));
  } catch {
    return null;
  }
}

/** Saves a tab's text; returns null, or why it could not be saved (storage full or off). */
export function saveCode(store: KeyValueStore, lab: string, tab: TabName, text: string): string | null {
  try {
    store.setItem(storageKey(lab, tab), text);
    return null;
  } catch (error) {
    return `Could not save your ${tab} code: ${refusal(error)}. Saving is off: ${KEEP_IT}`;
  }
}

/** Null when the store can be read; otherwise that saving is off, why, and what to do. */
export function storageProblem(store: KeyValueStore, lab: string): string | null {
  try {
    store.getItem(storageKey(lab, 'raster'));
    return null;
  } catch (error) {
    return `Saving is off: ${refusal(error)}. ${KEEP_IT[0].toUpperCase()}${KEEP_IT.slice(1)}`;
  }
}

const KEEP_IT =
  'your code stays in the editor while this page is open, but is not kept in this browser. Export it to a file (the Export button below the editor) to keep it.';

/** What the browser's refusal means, in words, with its own name for it. */
function refusal(error: unknown): string {
  const name = error instanceof DOMException || error instanceof Error ? error.name : '';
  if (name === 'QuotaExceededError') return 'this browser’s storage for the site is full (over its quota)';
  if (name === 'SecurityError') return 'this browser does not let the site store anything (SecurityError)';
  return `this browser refused to store it (${error instanceof Error ? error.message : String(error)})`;
}

export function clearCode(store: KeyValueStore, lab: string, tab: TabName): void {
  try {
    store.removeItem(storageKey(lab, tab));
  } catch {
    // nothing saved to clear
  }
}

/**
 * Debounced saving: edit() records the latest text of a tab and saves it once typing
 * has paused for `delay` ms; flush() saves everything pending now (call it when the
 * page is hidden or unloads). onResult hears each save: null, or the problem.
 */
export class AutoSaver {
  private readonly pending = new Map<TabName, string>();
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor(
    private readonly store: KeyValueStore,
    private readonly lab: string,
    private readonly onResult: (tab: TabName, problem: string | null) => void = () => {},
    private readonly delay = SAVE_DELAY_MS,
  ) {}

  edit(tab: TabName, text: string): void {
    this.pending.set(tab, text);
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = setTimeout(() => this.flush(), this.delay);
  }

  get hasPending(): boolean {
    return this.pending.size > 0;
  }

  flush(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    for (const [tab, text] of this.pending) this.onResult(tab, saveCode(this.store, this.lab, tab, text));
    this.pending.clear();
  }
}
