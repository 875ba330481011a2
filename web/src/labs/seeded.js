// @ts-check
// The one seeded generator of the project's test inputs: the labs' checks, the
// hard cases' scenes and the benchmark draw their numbers from it, so the same
// seed gives the same inputs everywhere.

/**
 * Mulberry32: a small, fast generator of numbers in [0, 1); the same seed gives
 * the same numbers.
 * @param {number} seed
 * @returns {() => number}
 */
export function seeded(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
