// Standard and reversed window depth (docs/design.md, Depth), on the real module and
// the real render loop: what each clears to and keeps, that both draw the same
// pictures but for the pixels float depth cannot order, where reversed is the one
// nearer the exact reference, and that a student's screen or raster stage always
// gets the standard form it was taught.
import fs from 'node:fs';
import path from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { EaselCore } from '../../web/src/engine/core';
import type { DepthMode } from '../../web/src/engine/options';
import { loadModule, root } from './module';
import { RenderThread } from './render-thread';

let core: EaselCore;

beforeAll(async () => {
  core = new EaselCore(await loadModule());
});

/** The camera a little above the scene's bounds, looking at their centre, so that they
 * fill most of the view; near and far as a scene with a horizon would have them, 1,000 apart. */
function framed(): { eye: number[]; target: number[]; near: number; far: number } {
  const b = core.bounds();
  const target = [0, 1, 2].map((i) => (b[i] + b[i + 3]) / 2);
  const radius = Math.max(b[3] - b[0], b[4] - b[1]) / 2;
  const d = (b[5] - b[2]) / 2 + radius / (0.84 * Math.tan(Math.PI / 8));
  return { eye: [target[0], target[1] + 0.27 * d, target[2] + 0.96 * d], target, near: 0.01 * d, far: 10 * d };
}

function render(depth: DepthMode, options = {}) {
  core.set({ depth, ...options });
  core.render();
  return { rgba: core.pixels().rgba, depth: core.depth()!.slice() };
}

describe('reversed depth', () => {
  beforeAll(() => {
    core.loadShape('sphere', 32);
    core.set({ width: 160, height: 120, shading: 'gouraud', raster: 'halfspace', zbuffer: true, debug: 'none' });
    core.set({ camera: { eye: [0, 0, 3], target: [0, 0, 0] } });
  });

  it('clears to 0 (the far plane), and on a sphere seen head on the centre is nearer, so greater, than the rim', () => {
    for (const depth of ['standard', 'reversed'] as const) {
      const z = render(depth).depth;
      const centre = z[60 * 160 + 80],
        rim = z[60 * 160 + 80 + 35],
        corner = z[0];
      if (depth === 'standard') {
        expect(corner).toBe(1);
        expect(centre).toBeLessThan(rim);
      } else {
        expect(corner).toBe(0);
        expect(centre).toBeGreaterThan(rim);
      }
      expect(rim).not.toBe(corner); // the rim pixel is on the sphere
    }
    core.set({ depth: 'standard' });
  });

  it('shows the depth view near-bright in both forms, within one grey level of each other', () => {
    const a = render('standard', {
      debug: 'depth',
      camera: { eye: [0, 0, 3], target: [0, 0, 0], near: 1.5, far: 4.5 },
    });
    const b = render('reversed', { debug: 'depth' });
    core.set({ debug: 'none', depth: 'standard' });
    let most = 0;
    for (let i = 0; i < a.rgba.length; i += 4) most = Math.max(most, Math.abs(a.rgba[i] - b.rgba[i]));
    expect(most).toBeLessThanOrEqual(1);
    const centre = 4 * (60 * 160 + 80),
      rim = centre + 4 * 35;
    expect(b.rgba[centre]).toBeGreaterThan(b.rgba[rim]); // nearer is brighter
  });

  it('draws the same picture but for a few pixels, and there the reversed one is the exact reference’s more often', () => {
    const bytes = fs.readFileSync(path.join(root, 'web/public/models/dragon-48k.ply.gz'));
    core.loadModel(new Uint8Array(bytes));
    core.set({ width: 800, height: 600, camera: framed() });
    core.referenceRender();
    const figures = (depth: DepthMode) => {
      const picture = render(depth).rgba;
      return { picture, wrong: core.error().winnerDiffers };
    };
    const standard = figures('standard'),
      reversed = figures('reversed');
    core.set({ depth: 'standard' });
    let differ = 0;
    for (let i = 0; i < standard.picture.length; i += 4)
      if (standard.picture.subarray(i, i + 3).some((v, k) => v !== reversed.picture[i + k])) differ++;
    console.log(
      `dragon-48k at 800 x 600: ${differ} pixels differ between the forms; winner not the reference's: standard ${standard.wrong}, reversed ${reversed.wrong}`,
    );
    expect(differ).toBeLessThan(800 * 600 * 1e-4);
    expect(reversed.wrong).toBeLessThan(standard.wrong);
  });

  it('is refused by name when the form is not one it knows', () => {
    expect(() => core.set({ depth: 'backwards' as DepthMode })).toThrow(
      "depth: 'backwards' is not one of standard, reversed",
    );
  });
});

describe('the render loop', () => {
  it('draws the reference screen and raster stages with reversed depth, a student raster stage with the standard one', async () => {
    core.loadShape('sphere', 16);
    core.set({ width: 64, height: 48, camera: { eye: [0, 0, 3], target: [0, 0, 0] } });
    const thread = new RenderThread(core); // look.depth: reversed, as the demo starts
    await thread.frame();
    expect(core.depth()![0]).toBe(0);
    const cleared: number[] = [];
    const raster = (frame: unknown) => {
      cleared.push((frame as { depth: Float32Array }).depth[0]);
    };
    thread.slots.set(4, raster, { stageURL: '', helpersURL: null, givenURLs: {}, shifts: [] });
    await thread.frame();
    expect(cleared).toEqual([1]);
    thread.slots.clear(4);
    await thread.frame();
    expect(core.depth()![0]).toBe(0);
  });
});
