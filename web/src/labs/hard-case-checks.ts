// What the checks on the hard-case scenes (hard-case-scenes.js) share:
// loading a scene where it was given, and one finding for many scenes, that of
// the scene that went worst.
import type { Finding } from './lab-check';
import type { LabRunner } from './lab-runner';
import { IDENTITY, setPose } from '../engine/lab-scene';
import type { Options } from '../engine/options';
import type { Scene } from './hard-case-scenes.js';

/** Loads a scene where it was given (loading centres a mesh: the pose puts it back), with its vertex colours if any; `options` over flat, z-buffered, unculled. */
export function loadHardCase(runner: LabRunner, s: Scene, options: Options, colors?: Float32Array): void {
  const positions = new Float32Array(s.points.flatMap((p) => [p[0], p[1], p[2] ?? 0]));
  runner.core.loadMesh({ positions, indices: Uint32Array.from(s.indices), colors });
  setPose(runner.core, 0, IDENTITY);
  runner.set({
    width: s.width,
    height: s.height,
    camera: s.camera,
    shading: 'flat',
    raster: 'halfspace',
    zbuffer: true,
    cull: false,
    debug: 'none',
    background: [0, 0, 0],
    ...options,
  });
}

/** The finding of the case that went worst, standing for all of them (its pictures shown). */
export function worstCase(compared: string, results: { name: string; finding: Finding }[]): Finding {
  const rank = (f: Finding) => (f.pass ? -1 : (f.numbers.differing ?? 0));
  const worst = results.reduce((w, r) => (rank(r.finding) > rank(w.finding) ? r : w));
  const failed = results.filter((r) => !r.finding.pass);
  const detail =
    failed.length === 0
      ? `all ${results.length} cases as the reference draws them`
      : `${failed.length} of ${results.length} cases differ (${failed.map((r) => r.name).join('; ')}); the worst is ${worst.name}: ${worst.finding.detail}`;
  return {
    ...worst.finding,
    pass: failed.length === 0,
    compared,
    detail,
    numbers: { ...worst.finding.numbers, cases: results.length, failing: failed.length },
  };
}
