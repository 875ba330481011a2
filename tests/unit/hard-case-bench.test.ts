// The Node half of bench/hard-cases.mjs: the Vitest suites' findings as the benchmark
// reads them, the page cases' scenes as the page loads them, and their judges.
import { describe, expect, it } from 'vitest';
import { anchored, coreFindings, PAGE_CASES } from '../../bench/hard-cases.mjs';

describe('the hard cases for the benchmark', () => {
  it("reads a suite's findings: a row for each case and C++ variant, its invariant in words, and whether it held", () => {
    const rows = coreFindings('tests/unit/hard-cases-texture', ['texture']);
    expect(rows.map((r) => `${r.case} ${r.raster}`)).toEqual(
      ['9 grazing plane', '11 u + 0', '11 u + 10000'].flatMap((c) => [`${c} halfspace`, `${c} dda`]),
    );
    for (const r of rows) {
      expect(r.invariant).toMatch(/\w+ \w+/);
      expect(typeof r.holds).toBe('boolean');
      expect(typeof r.maxDiff).toBe('number');
    }
    expect(PAGE_CASES.map((c) => c.name)).toContain(rows[0].case); // the page's case 9 is the suite's
  }, 60_000);

  it('throws when a suite writes no findings: it could not measure', () => {
    expect(() => coreFindings('tests/unit/no-such-suite', ['texture'])).toThrow(/no findings from the texture suite/);
  }, 60_000);

  it("loads a page scene as given: the mesh's bounds are centred on the origin, so the page's centring moves nothing", () => {
    for (const { scene } of PAGE_CASES) {
      const { positions, indices } = anchored(scene);
      const f32 = Float32Array.from(positions);
      for (let k = 0; k < 3; k++) {
        let lo = Infinity,
          hi = -Infinity;
        for (let i = k; i < f32.length; i += 3) (lo = Math.min(lo, f32[i])), (hi = Math.max(hi, f32[i]));
        expect((lo + hi) / 2).toBe(0);
      }
      expect(indices.every((i) => i < positions.length / 3 - 2)).toBe(true); // the two anchors are no triangle's
    }
  });

  it('judges a renderer on what the page measures', () => {
    const fan = PAGE_CASES.find((c) => c.name === '1 fan 1000')!;
    const exact = {
      coverage: 0,
      maxDiff: 0,
      meanDiff: 0,
      psnr: Infinity,
      depthOrder: 0,
      covered: 2343,
      pixels: 4096,
      maxCount: 1,
    };
    expect(fan.holds(exact)).toBe(true);
    // A renderer that counts no overdraw has not shown each pixel drawn once: not measured.
    expect(fan.holds({ ...exact, maxCount: undefined })).toBeNull();
    expect(fan.holds({ ...exact, maxCount: 2 })).toBe(false); // a double hit on a shared edge
    expect(fan.holds({ ...exact, coverage: 1 / 4096 })).toBe(false); // a crack
    const coplanar = PAGE_CASES.find((c) => c.name === '7 coplanar, ortho, tilted')!;
    expect(coplanar.holds({ ...exact, sameTwice: true })).toBe(true);
    expect(coplanar.holds({ ...exact, sameTwice: true, depthOrder: 3 })).toBe(false);
  });
});
