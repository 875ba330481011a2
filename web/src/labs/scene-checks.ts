// The picture every lab ends on: the lab's own scene, posed at one moment, drawn to
// the end with the student's stages and with the reference's, at one size.
import type { Options } from '../engine/options';
import type { StageName } from '../engine/core';
import { pictureFinding, type Check } from './lab-check';
import type { LabRunner, Snapshot } from './lab-runner';
import { LAB_BACKGROUND, buildScene, poseScene, type LabScene } from '../engine/lab-scene';

/** The size, background and view every picture check draws with, before the lab's options. */
export const PICTURE: Options = { width: 240, height: 150, background: LAB_BACKGROUND, debug: 'none' };

/** The lab's scene at time t under `options`, drawn with the student's stages and with the reference's. */
export function drawScene(
  runner: LabRunner,
  scene: LabScene,
  t: number,
  options: Options,
): { yours: Snapshot; reference: Snapshot } {
  runner.set({ ...PICTURE, ...options });
  buildScene(runner.core, scene);
  poseScene(runner.core, scene, t);
  return { yours: runner.run(true, 'raster'), reference: runner.run(false, 'raster') };
}

export interface PictureCheck {
  id: string;
  title: string;
  scene: LabScene;
  t: number;
  options: Options;
  /** Pixels that may differ: a vertex a float's rounding away from the reference's may
   * snap to the next 1/256 pixel and move an edge over a pixel centre. */
  allowed: number;
  /** The stage the lab asks for, named in the report; or the whole of what was compared. */
  stage?: StageName;
  compared?: string;
}

/** The picture check: at most `allowed` pixels differ, and the report shows where. */
export function pictureCheck(c: PictureCheck): Check {
  const compared =
    c.compared ??
    `the picture of the lab's scene at t = ${c.t} s, drawn to the end after your ${c.stage} stage, against the reference's`;
  return {
    id: c.id,
    title: c.title,
    run(runner) {
      const { yours, reference } = drawScene(runner, c.scene, c.t, c.options);
      return pictureFinding(compared, yours.width, yours.height, yours.pixels, reference.pixels, c.allowed);
    },
  };
}
