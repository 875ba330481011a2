// Cost against work: the least-squares line, and which rows it is fitted to.
import { describe, expect, test } from 'vitest';
import { costFits, fitLine, ladderOf } from '../../web/src/ui/benchmarks/fit.js';
import { DRAGONS, ladder, row } from './bench-rows';

describe('fitLine', () => {
  test('goes through points on a line', () => {
    const line = fitLine([
      [0, 2],
      [1, 5],
      [4, 14],
      [10, 32],
    ]);
    expect(line!.slope).toBeCloseTo(3, 12);
    expect(line!.intercept).toBeCloseTo(2, 12);
  });

  test('is the least-squares line of scattered points', () => {
    // By hand: the means are (1.5, 1.5), Sxx = 5 and Sxy = 3, so the slope is 3/5
    // and the intercept 1.5 - 0.6 × 1.5.
    const line = fitLine([
      [0, 1],
      [1, 0],
      [2, 3],
      [3, 2],
    ]);
    expect(line!.slope).toBeCloseTo(0.6, 12);
    expect(line!.intercept).toBeCloseTo(0.6, 12);
  });

  test('needs two distinct x', () => {
    expect(fitLine([[1, 1]])).toBeNull();
    expect(
      fitLine([
        [2, 1],
        [2, 3],
      ]),
    ).toBeNull();
  });
});

test('ladderOf knows the dragon ladder and the teapot tessellations, and nothing else', () => {
  expect(ladderOf('dragon')).toBe('dragon');
  expect(ladderOf('dragon-48k')).toBe('dragon');
  expect(ladderOf('teapot')).toBe('teapot');
  expect(ladderOf('teapot-24')).toBe('teapot');
  expect(ladderOf('bunny')).toBeNull();
  expect(ladderOf('dragonfly')).toBeNull();
});

describe('costFits', () => {
  const rows = [
    ...ladder('easel:halfspace', DRAGONS, 4, 0.00008),
    ...ladder(
      'easel:halfspace',
      [
        ['teapot', 2256],
        ['teapot-12', 9120],
        ['teapot-24', 36672],
      ],
      1,
      0.0002,
    ),
    ...ladder('webgl2', DRAGONS, 10, 0.0007),
    // Not on a ladder, or not in Gouraud: left out of every fit.
    row({ model: 'bunny', renderer: 'easel:halfspace', triangles: 69451, medianMs: 500 }),
    row({ model: 'dragon-48k', renderer: 'easel:halfspace', mode: 'flat', triangles: 47794, medianMs: 500 }),
  ];

  test('gives the slope in microseconds per thousand triangles, per renderer and ladder', () => {
    const fits = costFits(rows);
    expect(fits.map((f) => `${f.renderer} ${f.ladder}`)).toEqual([
      'easel:halfspace dragon',
      'easel:halfspace teapot',
      'webgl2 dragon',
    ]);
    const [dragon, teapot, webgl2] = fits;
    expect(dragon.usPerKTriangles).toBeCloseTo(80, 6);
    expect(dragon.interceptMs).toBeCloseTo(4, 6);
    expect(teapot.usPerKTriangles).toBeCloseTo(200, 6);
    expect(webgl2.usPerKTriangles).toBeCloseTo(700, 6);
    expect(dragon.points.map((p) => p.model)).toEqual(DRAGONS.map(([m]) => m));
  });

  test('fits nothing with one model of a ladder', () => {
    expect(costFits([row({ model: 'dragon', renderer: 'canvas2d' })])).toEqual([]);
  });
});
