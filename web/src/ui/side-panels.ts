// The demo's side panels, the code and the settings, fold to a narrow rail so that
// the picture can have the window. Each remembers whether it is folded. With no
// choice remembered, the settings start folded in a window narrower than
// UNFOLDED_FROM pixels (a laptop's 1280 or 1366), where the picture needs the room
// most; the rail's button says what it opens.
import { h } from './dom';

export type Side = 'code' | 'settings';
const UNFOLDED_FROM = 1440;
const LABELS: Record<Side, string> = { code: 'Code', settings: 'Settings' };

/** The part of the Web Storage API kept here (localStorage). */
interface Store {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

// localStorage looked up at each call: where the browser refuses the page its
// storage, reading the property throws, and the panels must fold all the same.
const pageStore: Store = {
  getItem: (key) => window.localStorage.getItem(key),
  setItem: (key, value) => window.localStorage.setItem(key, value),
};

export const foldKey = (side: Side) => `easel.folded.${side}`;

/** Gives `panel` a button that folds it, on `app` as the class folded-<side>. */
export function makeFoldable(app: HTMLElement, panel: HTMLElement, side: Side, store: Store = pageStore): void {
  const arrow = h('span', { class: 'fold-arrow', 'aria-hidden': 'true' });
  const button = h(
    'button',
    { class: `fold fold-${side}`, type: 'button' },
    arrow,
    h('span', { class: 'fold-label' }, LABELS[side]),
  );
  const show = (folded: boolean) => {
    app.classList.toggle(`folded-${side}`, folded);
    // The arrow points the way the panel will move: the code panel is on the left.
    arrow.textContent = folded === (side === 'code') ? '\u203a' : '\u2039';
    button.setAttribute('aria-expanded', String(!folded));
    button.title = `${folded ? 'Show' : 'Hide'} the ${LABELS[side].toLowerCase()}`;
  };
  const stored = read(store, foldKey(side));
  show(stored === null ? side === 'settings' && window.innerWidth < UNFOLDED_FROM : stored === '1');
  button.addEventListener('click', () => {
    const folded = !app.classList.contains(`folded-${side}`);
    show(folded);
    write(store, foldKey(side), folded ? '1' : '0');
  });
  panel.prepend(button);
}

// Storage may be off or full: the panels still fold, for this visit.
function read(store: Store, key: string): string | null {
  try {
    return store.getItem(key);
  } catch {
    return null;
  }
}

function write(store: Store, key: string, value: string): void {
  try {
    store.setItem(key, value);
  } catch {
    // kept for this visit only
  }
}
