// Rows as the benchmark writes them, for the tests of its fit, plots and report.
import type { Row } from '../../web/src/ui/benchmarks/measure';

export function row(fields: Partial<Row> & Pick<Row, 'model' | 'renderer'>): Row {
  return {
    triangles: 1000,
    mode: 'gouraud',
    threads: 1,
    medianMs: 10,
    p95Ms: 12,
    fps: 100,
    stages: { raster: 5 },
    error: { coverage: 0, maxDiff: 1, meanDiff: 0.01, psnr: 60 },
    heapBytes: 64 * 2 ** 20,
    depthOrder: 0,
    versusWebgl2: null,
    streams: ['position', 'normal', 'color', 'depth'],
    streamBytes: 3.5 * 2 ** 20,
    trianglesDrawn: 500,
    frames: 100,
    renderMs: 8,
    ...fields,
  };
}

/** A ladder whose frame time is exactly `interceptMs + slope × triangles`. */
export function ladder(
  renderer: string,
  models: Array<[string, number]>,
  interceptMs: number,
  msPerTriangle: number,
): Row[] {
  return models.map(([model, triangles]) => {
    const medianMs = interceptMs + msPerTriangle * triangles;
    return row({ model, renderer, triangles, medianMs, fps: 1000 / medianMs });
  });
}

export const DRAGONS: Array<[string, number]> = [
  ['dragon-11k', 11102],
  ['dragon-48k', 47794],
  ['dragon-202k', 202520],
  ['dragon', 871414],
];
