// Yours beside the reference: when two of a pixel's story values are the same. A
// stage written in JavaScript rounds otherwise than the reference's C++ in the last
// float bits; that is no difference a student made. Integers are exact.
import { describe, expect, it } from 'vitest';
import { sameValue } from '../../web/src/engine/story-difference';

/** x moved by n float steps (ulps of a 32-bit float). */
function ulps(x: number, n: number): number {
  const f = new Float32Array([x]);
  const bits = new Int32Array(f.buffer);
  bits[0] += n;
  return f[0];
}

describe('sameValue', () => {
  it('takes numbers a few float steps apart as the same, near zero too', () => {
    const y = Math.fround(0.0013379598967731);
    expect(sameValue(y, ulps(y, 4))).toBe(true);
    expect(sameValue(-0.2606437206, ulps(-0.2606437206, -3))).toBe(true);
    expect(sameValue(0, 1e-10)).toBe(true);
    expect(sameValue([0.5, 0.25, ulps(0.125, 2)], [0.5, 0.25, 0.125])).toBe(true);
    // A small coordinate of a vector carries the float steps of its largest.
    const view = [-0.0006604995578527451, -0.0003328553575556725, -0.2598366439342499];
    expect(sameValue(view, [-0.0006604995578527451, -0.0003328472375869751, -0.25983667373657227])).toBe(true);
    expect(sameValue(view[1], -0.0003328472375869751)).toBe(false); // alone, it is its own scale
  });

  it('takes numbers further apart than a millionth of them as different', () => {
    expect(sameValue(0.1, 0.1 + 1e-6)).toBe(false); // the world stage off by 1e-6 at the bunny's size
    expect(sameValue(0.8398, -0.8398)).toBe(false);
    expect(sameValue(0, 1e-6)).toBe(false);
    expect(sameValue(1, ulps(1, 100))).toBe(false);
    expect(sameValue([0.3067, 0.9271, 0.2153], [0.3067, -0.9271, 0.2153])).toBe(false); // a normal flipped
  });

  it('takes integers as exact, however large: fixed point and edge functions', () => {
    expect(sameValue(1822847, 1822848)).toBe(false);
    expect(sameValue(13098924, 13098924)).toBe(true);
    expect(sameValue(2 ** 46, 2 ** 46 + 1)).toBe(false);
  });

  it('compares arrays and records whole, and nothing else loosely', () => {
    expect(sameValue({ t: 0.616027, plane: 'near' }, { t: 0.616027, plane: 'near' })).toBe(true);
    expect(sameValue({ t: 0.616027, plane: 'near' }, { t: 0.616027, plane: 'far' })).toBe(false);
    expect(sameValue({ t: 1 }, { t: 1, v: 2 })).toBe(false);
    expect(sameValue([1, 2], [1, 2, 3])).toBe(false);
    expect(sameValue(null, 0)).toBe(false);
    expect(sameValue(null, null)).toBe(true);
    expect(sameValue('inside', 'inside')).toBe(true);
    expect(sameValue([1, 2], { 0: 1, 1: 2 })).toBe(false);
  });
});
