// The runaway watchdog's decisions, and the compare view's heat map: pure
// functions of what the main thread can see.
import { describe, expect, it } from 'vitest';
import { heatMap } from '../../web/src/engine/picture-diff';
import {
  LOAD_GRACE_MS,
  Watchdog,
  blame,
  slowestStudentStage,
  type WatchInputs,
} from '../../web/src/engine/page/watchdog';

const RASTER = 1 << 4;
const WORLD = 1 << 1;

function seen(over: Partial<WatchInputs>): WatchInputs {
  return {
    now: 0,
    active: RASTER,
    sharedStage: -1,
    sharedMs: 0,
    continuous: true,
    changePending: false,
    held: 0,
    lastFrameAt: 0,
    lastFrameStudent: RASTER,
    loadSent: -1,
    setCodeStage: -1,
    setCodeSent: 0,
    ...over,
  };
}

describe('the watchdog', () => {
  it('calls a stage in use with no frame for 2 s a runaway, and not before', () => {
    const w = new Watchdog();
    w.reset(0);
    expect(w.check(seen({ now: 1000 }))).toBeNull();
    expect(w.check(seen({ now: 2000 }))).toBeNull();
    expect(w.check(seen({ now: 2100 }))).toEqual({ stage: 4, ms: 2100 });
    // A frame that arrived meanwhile starts the count again.
    expect(w.check(seen({ now: 2100, lastFrameAt: 1500 }))).toBeNull();
  });

  it('waits for nothing when no student stage is in use', () => {
    const w = new Watchdog();
    w.reset(0);
    expect(w.check(seen({ now: 10_000, active: 0 }))).toBeNull();
  });

  it('expects no frame when paused with nothing to show, or with both buffers held', () => {
    const w = new Watchdog();
    w.reset(0);
    expect(w.check(seen({ now: 5000, continuous: false }))).toBeNull();
    expect(w.check(seen({ now: 6000, held: 2 }))).toBeNull();
    // A change not yet shown is a frame expected, counted from when it became so.
    expect(w.check(seen({ now: 7000, continuous: false, changePending: true }))).toBeNull();
    expect(w.check(seen({ now: 9100, continuous: false, changePending: true }))).toEqual({ stage: 4, ms: 3100 });
  });

  it('lets a model load keep frames away, for a while', () => {
    const w = new Watchdog();
    w.reset(0);
    expect(w.check(seen({ now: 5000, loadSent: 100 }))).toBeNull();
    expect(w.check(seen({ now: 100 + LOAD_GRACE_MS - 1, loadSent: 100 }))).toBeNull();
    expect(w.check(seen({ now: 100 + LOAD_GRACE_MS + 2100, loadSent: 100 }))?.stage).toBe(4);
  });

  it('believes the shared watch: the stage in student code, and for how long', () => {
    const w = new Watchdog();
    w.reset(0);
    // A load on its way does not excuse a stage seen running for over 2 s.
    expect(w.check(seen({ now: 3000, loadSent: 0, sharedStage: 1, sharedMs: 2050 }))).toEqual({ stage: 1, ms: 2050 });
    expect(w.check(seen({ now: 3000, loadSent: 0, sharedStage: 1, sharedMs: 1900 }))).toBeNull();
  });

  it('calls a setCode unanswered for 2 s a runaway of that stage (its module is stuck loading)', () => {
    const w = new Watchdog();
    w.reset(0);
    expect(w.check(seen({ now: 2500, active: 0, setCodeStage: 2, setCodeSent: 1000 }))).toBeNull();
    expect(w.check(seen({ now: 3100, active: 0, setCodeStage: 2, setCodeSent: 1000 }))).toEqual({ stage: 2, ms: 2100 });
    // Behind a load, a setCode may wait longer.
    expect(w.check(seen({ now: 3100, active: 0, setCodeStage: 2, setCodeSent: 1000, loadSent: 900 }))).toBeNull();
  });

  it('blames the stage that came since the last frame, else the first in use', () => {
    expect(blame(WORLD | RASTER, RASTER)).toBe(1);
    expect(blame(WORLD | RASTER, WORLD)).toBe(4);
    expect(blame(WORLD | RASTER, WORLD | RASTER)).toBe(1);
    expect(blame(0, RASTER)).toBe(4);
    expect(slowestStudentStage(WORLD | RASTER, [1, 2500, 1, 1, 30])).toBe(1);
  });
});

describe('the heat map', () => {
  it('marks differing pixels red on the reference dimmed, and counts them', () => {
    const reference = new Uint8ClampedArray([100, 200, 50, 255, 10, 10, 10, 255, 255, 255, 255, 255]);
    const student = new Uint8ClampedArray([100, 200, 50, 255, 10, 11, 10, 255, 255, 255, 255, 0]);
    const { heat, differing } = heatMap(student, reference);
    expect(differing).toBe(1); // alpha is not compared
    expect([...heat]).toEqual([30, 60, 15, 255, 255, 0, 0, 255, 76, 76, 76, 255]);
  });
});
