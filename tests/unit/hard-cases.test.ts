// Hard cases of coverage (cases 1-6; docs/design.md, Correctness and error), each a scene (web/src/labs/hard-case-scenes.js)
// with the invariant it must keep, drawn by the C++ raster variants and compared with
// the reference. Every variant is judged and reported in the table printed at the end;
// the half-space rasterizer must keep every invariant (where the DDA scanline one
// breaks one, that is a finding about it, not a failure of the suite).
//
// Scenes in screen pixels use an orthographic camera mapping world units to pixels:
// vertices at multiples of 1/256 pass the float transforms exactly, so pipeline and
// reference snap them alike and coverage must agree to the pixel. Under perspective
// the pipeline's float transforms may snap a vertex one subpixel from the
// reference's double ones (an edge moves 1/256 pixel): those differences are bounded.
import { describe, expect, it } from 'vitest';
import {
  DEGENERATE,
  FAN,
  FAR_OFF_SCREEN,
  GRIDS,
  NEAR_PLANE,
  nearPlaneTogether,
  perspectiveSubpixel,
  randomSubpixel,
  SLIVER_PAIRS,
  viewScene,
} from '../../web/src/labs/hard-case-scenes.js';
import { core, drawScene, eachRaster, errorFigures, measure, type Raster, show, useHardCases } from './hard-case-kit';

useHardCases('coverage');

/** A variant's overdraw counts against the reference's coverage, then its shaded frame's error. */
function measureCoverage(raster: Raster) {
  core.set({ raster, debug: 'overdraw' });
  core.render();
  const counts = core.overdraw().counts,
    reference = core.referenceCoverage();
  let differ = 0,
    doubles = 0,
    gaps = 0,
    extra = 0,
    max = 0,
    covered = 0;
  counts.forEach((c, p) => {
    const r = reference[p];
    (differ += +(c !== r)),
      (doubles += +(c > 1 && r <= 1)),
      (gaps += +(r > 0 && c === 0)),
      (extra += +(r === 0 && c > 0));
    (max = Math.max(max, c)), (covered += +(c > 0));
  });
  return { counts, reference, differ, doubles, gaps, extra, max, covered, error: measure(raster).error };
}

type Coverage = ReturnType<typeof measureCoverage>;

const coverageFigures = (m: Coverage) => {
  const { maxDiff, psnr, depthOrder } = errorFigures(m.error);
  return {
    covered: m.covered,
    differ: m.differ,
    doubles: m.doubles,
    gaps: m.gaps,
    extra: m.extra,
    maxCount: m.max,
    maxDiff,
    psnr,
    depthOrder,
  };
};

/** Judges every variant on the scene drawn last. */
function judge(label: string, invariant: string, check: (m: Coverage) => void) {
  eachRaster(label, invariant, measureCoverage, coverageFigures, check);
}

const exactCoverage = (m: Coverage) => expect(m.differ).toBe(0);

describe('1. a closed mesh and a 1,000-triangle fan at non-integer positions', () => {
  it('covers every pixel of a culled sphere once, and twice with both layers', () => {
    core.loadShape('sphere', 40);
    core.setObjectTransform(0, { translate: [0.1234, -0.0771, 0.0532], rotate: [11.3, 27.9, 4.1] });
    for (const cull of [true, false]) {
      const layers = cull ? 1 : 2;
      drawScene({ width: 160, height: 120, cull, camera: { eye: [0.313, 0.221, 3.107], target: [0.1, -0.05, 0] } });
      judge(
        `1 sphere cull=${cull}`,
        `every covered pixel drawn exactly ${layers === 1 ? 'once' : 'twice'} (no crack, no seam); coverage within 1e-3 of the reference (float transforms)`,
        (m) => {
          expect(m.max).toBe(layers);
          expect(m.counts.every((c) => c === 0 || c === layers)).toBe(true);
          expect(m.covered).toBeGreaterThan(4000);
          expect(m.differ).toBeLessThan(m.covered * 1e-3); // float transforms: an edge may move 1/256 pixel
        },
      );
    }
  });

  it('covers a fan of 1,000 thin triangles about a non-integer centre exactly once', () => {
    show(FAN.scene);
    const [cx, cy] = FAN.centre;
    expect(
      core
        .referenceCoverage()
        .every((c, p) => c === 1 || Math.hypot((p % 64) + 0.5 - cx, Math.floor(p / 64) + 0.5 - cy) > FAN.radius - 0.1),
    ).toBe(true);
    judge('1 fan 1000', "every pixel of the disc drawn exactly once: the reference's coverage", (m) => {
      expect(m.max).toBe(1);
      exactCoverage(m);
    });
  });
});

describe('2. a jittered grid of shared edges at random subpixel offsets', () => {
  for (const [name, scene] of Object.entries(GRIDS))
    it(`covers every pixel inside the grid exactly once: ${name}`, () => {
      show(scene);
      expect(core.referenceCoverage().every((c) => c <= 1)).toBe(true);
      judge(`2 ${name}`, "every pixel inside the grid drawn exactly once: the reference's coverage", (m) => {
        expect(m.max).toBe(1);
        exactCoverage(m);
        expect(m.covered).toBeGreaterThan(scene.width * scene.height * 0.7);
      });
    });
});

// ---- 3, 4: the near plane, the eye, and far off screen -----------------------

const samePicture = "the picture equals the reference's: its coverage and its depth order";

describe('3. triangles crossing the near plane, behind the eye, with a vertex at w = 0', () => {
  for (const [name, points] of Object.entries(NEAR_PLANE))
    it(`${name}: the picture equals the reference's`, () => {
      show(viewScene({ points, indices: [0, 1, 2] }));
      judge(`3 ${name}`, samePicture, (m) => {
        exactCoverage(m);
        expect(m.error.coverage).toBe(0);
        expect(m.error.depthOrder).toBe(0);
      });
    });

  it('all of them at once, interleaved with depth', () => {
    show(nearPlaneTogether());
    judge('3 together', samePicture, (m) => {
      exactCoverage(m);
      expect(m.error.depthOrder).toBe(0);
    });
  });
});

describe('4. a triangle whose vertices lie 10^7 pixels off screen', () => {
  // The screen stage clips these to its guard band in double, blended from the inside
  // vertex: a new vertex there is within ~1e-9 pixel of the edge, then snapped to
  // 1/256 as every vertex is. A centre within that snapping of an edge could go
  // either way; in these scenes none does.
  for (const [name, scene] of Object.entries(FAR_OFF_SCREEN))
    it(`${name}: covers what the reference covers`, () => {
      show(scene);
      expect(core.referenceCoverage().some((c) => c > 0)).toBe(true);
      judge(`4 ${name}`, 'covers what the reference covers, no integer overflow', exactCoverage);
    });
});

// ---- 5, 6: degenerate, sliver and subpixel triangles ------------------------

describe('5. degenerate triangles: zero area, repeated and collinear vertices', () => {
  it('draw no pixels and put no NaN in any buffer, in every shading', () => {
    for (const [where, scene] of Object.entries(DEGENERATE))
      for (const shading of ['flat', 'gouraud', 'phong'] as const) {
        show(scene, { shading });
        expect(core.referenceCoverage().every((c) => c === 0)).toBe(true);
        judge(`5 ${where}, ${shading}`, 'no pixels, no NaN in any buffer', (m) => {
          expect(m.covered).toBe(0);
          expect(m.error.maxDiff).toBe(0);
        });
      }
  });
});

describe('6. slivers (aspect 10^6) and subpixel triangles', () => {
  it('slivers whose long edge runs through pixel centres: the reference coverage, each centre once', () => {
    for (const [k, { centres, scene }] of SLIVER_PAIRS.entries()) {
      show(scene);
      judge(
        `6 sliver pair #${k} through centres`,
        "the reference's coverage: each centre on the shared edge drawn once",
        (m) => {
          exactCoverage(m);
          expect(m.max).toBe(1);
          expect(m.covered).toBe(centres);
        },
      );
    }
  });

  it('random subpixel triangles and slivers: the reference coverage', () => {
    show(randomSubpixel(99));
    judge('6 random subpixel and slivers', "the reference's coverage", (m) => {
      exactCoverage(m);
      expect(m.covered).toBeGreaterThan(20);
    });
  });

  it('the same in 3D under perspective: coverage within the snapping of float transforms', () => {
    show(perspectiveSubpixel(2024));
    judge(
      '6 perspective subpixel and slivers',
      "coverage within 1% of the reference's (float transforms snap a vertex a subpixel apart)",
      (m) => {
        expect(m.covered).toBeGreaterThan(100);
        expect(m.differ).toBeLessThanOrEqual(m.covered * 0.01);
      },
    );
  });
});
