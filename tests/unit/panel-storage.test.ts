// Autosave: every edit is saved within a second, per lab and tab; a flush saves at once.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import {
  AutoSaver,
  SAVE_DELAY_MS,
  clearCode,
  loadCode,
  saveCode,
  storageKey,
  type KeyValueStore,
} from '../../web/src/panel/storage';

class MemoryStore implements KeyValueStore {
  readonly map = new Map<string, string>();
  writes = 0;
  full = false;
  getItem(k: string) {
    return this.map.get(k) ?? null;
  }
  setItem(k: string, v: string) {
    if (this.full) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    this.writes++;
    this.map.set(k, v);
  }
  removeItem(k: string) {
    this.map.delete(k);
  }
}

describe('storage', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  it('keeps each lab and tab apart', () => {
    const s = new MemoryStore();
    expect(storageKey('demo', 'raster')).toBe('easel.code.demo.raster');
    saveCode(s, 'demo', 'raster', 'a');
    saveCode(s, 'lab2', 'raster', 'b');
    saveCode(s, 'demo', 'helpers', 'c');
    expect(loadCode(s, 'demo', 'raster')).toBe('a');
    expect(loadCode(s, 'lab2', 'raster')).toBe('b');
    expect(loadCode(s, 'demo', 'helpers')).toBe('c');
    expect(loadCode(s, 'demo', 'view')).toBeNull();
    clearCode(s, 'demo', 'raster');
    expect(loadCode(s, 'demo', 'raster')).toBeNull();
  });

  it('saves once typing pauses, well within a second, with the latest text', () => {
    const s = new MemoryStore();
    const saver = new AutoSaver(s, 'demo');
    saver.edit('raster', 'e');
    vi.advanceTimersByTime(100);
    saver.edit('raster', 'ex');
    vi.advanceTimersByTime(100);
    saver.edit('raster', 'exp');
    expect(s.writes).toBe(0);
    vi.advanceTimersByTime(SAVE_DELAY_MS);
    expect(loadCode(s, 'demo', 'raster')).toBe('exp');
    expect(s.writes).toBe(1);
    expect(SAVE_DELAY_MS).toBeLessThan(1000);
  });

  it('saves everything pending at once on flush (the page is hidden or closing)', () => {
    const s = new MemoryStore();
    const saver = new AutoSaver(s, 'demo');
    saver.edit('raster', 'r');
    saver.edit('helpers', 'h');
    expect(saver.hasPending).toBe(true);
    saver.flush();
    expect(loadCode(s, 'demo', 'raster')).toBe('r');
    expect(loadCode(s, 'demo', 'helpers')).toBe('h');
    expect(saver.hasPending).toBe(false);
    vi.advanceTimersByTime(1000);
    expect(s.writes).toBe(2); // the timer does not save again
  });

  it('says when the browser will not keep the text', () => {
    const s = new MemoryStore();
    s.full = true;
    const problems: (string | null)[] = [];
    const saver = new AutoSaver(s, 'demo', (_tab, p) => problems.push(p));
    saver.edit('view', 'v');
    saver.flush();
    expect(problems[0]).toMatch(/Could not save your view code.*quota.*Export it/);
  });

  it('reads nothing, rather than failing, when storage is off', () => {
    const off: KeyValueStore = {
      getItem() {
        throw new Error('denied');
      },
      setItem() {
        throw new Error('denied');
      },
      removeItem() {
        throw new Error('denied');
      },
    };
    expect(loadCode(off, 'demo', 'raster')).toBeNull();
    expect(saveCode(off, 'demo', 'raster', 'x')).toMatch(/denied/);
  });
});
