// What a renderer of the page's own (the WebGL2 baseline) takes from the module:
// a frame whose constants are set and whose stages may not run, the versions that
// say when to upload the scene again, and the faces layout it builds for flat
// shading, on the real module.
import { beforeAll, describe, expect, it } from 'vitest';
import { EaselCore } from '../../web/src/engine/core';
import { StageFrame } from '../../web/src/engine/worker/stage-frame';
import { faceAttributes, glMode } from '../../web/src/engine/baselines/webgl2-raster';
import { loadModule } from './module';

let core: EaselCore;

beforeAll(async () => {
  core = new EaselCore(await loadModule());
});

const look = { shading: 'gouraud', zbuffer: true, cull: true };

describe('an outside frame', () => {
  it('sets the camera, lights and list, fills no stream, and lets no stage run', () => {
    core.loadShape('cube');
    core.set({ width: 64, height: 48, shading: 'textured', camera: { eye: [0, 0, 5], target: [0, 0, 0] } });
    core.render(); // the last frame's streams, so stale ones would show
    const frame = new StageFrame(core);
    core.beginOutsideFrame(1);
    try {
      frame.refresh(look);
      expect(frame.viewMatrix[14]).toBeCloseTo(-5, 5); // the eye 5 units down +z
      expect(frame.projMatrix[11]).toBe(-1); // perspective
      expect(frame.lights.length).toBeGreaterThan(0);
      expect(frame.listPositions.length).toBe(frame.listUVs.length * 1.5); // 3 floats a vertex, 2 uv
      expect(frame.listNormals.length).toBe(frame.listPositions.length);
      expect(frame.objects.length).toBe(1);
      expect(() => core.runStage('object')).toThrow(/already run/);
      expect(() => core.beginFrame(0)).toThrow(/previous frame has not ended/);
    } finally {
      core.endFrame();
    }
    expect(core.stats().trianglesDrawn).toBe(12); // every triangle handed over
    expect(core.depth()).toBeNull(); // the page's renderer keeps its own depth
    expect(() => core.beginOutsideFrame(2 as 0)).toThrow(/target must be 0 or 1/);
  });

  it('says when the list or the texture changed, and which sampler to use', () => {
    const m = core.module;
    const list = m._easel_scene_version(0),
      texture = m._easel_scene_version(1);
    core.set({ shading: 'phong' });
    expect(m._easel_scene_version(0)).toBe(list); // options are not the list
    core.makeTexture('bricks', 64);
    expect(m._easel_scene_version(1)).toBe(texture + 1);
    core.loadShape('sphere', 8);
    expect(m._easel_scene_version(0)).toBeGreaterThan(list);
    core.set({ texture: { filter: 'nearest', wrap: 'clamp' } });
    expect(m._easel_texture_sampler()).toBe(0 + 2 * 1);
    core.set({ texture: { filter: 'bilinear', wrap: 'repeat' } });
    expect(m._easel_texture_sampler()).toBe(1);
  });
});

describe('the WebGL2 layouts', () => {
  it('gives each triangle its own corners, centroid, edge cross product and mean colour', () => {
    const positions = new Float32Array([0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0, 6]);
    const colors = new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1]);
    const f = faceAttributes(positions, colors, new Uint32Array([0, 1, 2, 0, 3, 1]));
    expect(Array.from(f.position.slice(9, 18))).toEqual([0, 0, 0, 0, 0, 6, 2, 0, 0]);
    for (let corner = 0; corner < 3; corner++) {
      expect(Array.from(f.normal.slice(3 * corner, 3 * corner + 3))).toEqual([0, 0, 6]); // (2,0,0) x (0,3,0)
      expect(Array.from(f.centroid.slice(3 * corner, 3 * corner + 3)).map((v) => +v.toFixed(6))).toEqual([
        0.666667, 1, 0,
      ]);
      expect(Array.from(f.normal.slice(9 + 3 * corner, 12 + 3 * corner))).toEqual([0, 12, 0]); // (0,0,6) x (2,0,0)
    }
    expect(Array.from(f.albedo.slice(9, 12)).map((v) => +v.toFixed(6))).toEqual([0.666667, 0.666667, 0.333333]);
    expect(faceAttributes(positions, new Float32Array(0), new Uint32Array([0, 1, 2])).albedo.length).toBe(0);
  });

  it('picks the debug view over the shading', () => {
    expect(glMode('phong', 'none')).toBe('PHONG');
    expect(glMode('flat', 'triangles')).toBe('TRIANGLES');
    expect(glMode('wireframe', 'none')).toBe('WIRE');
    expect(glMode('bump', 'normals')).toBe('NORMALS');
  });
});
