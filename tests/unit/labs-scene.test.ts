// A lab's scene on the real module: built with one object per motion, posed at a
// time, and what a stage sees of each object's transforms on its frame, the very
// parts the matrices are made of.
import { beforeAll, describe, expect, it } from 'vitest';
import { EaselCore } from '../../web/src/engine/core';
import { buildScene, poseAt, poseScene, type LabScene } from '../../web/src/engine/lab-scene';
import { StageFrame } from '../../web/src/engine/worker/stage-frame';
import { loadModule } from './module';

let core: EaselCore;
beforeAll(async () => {
  core = new EaselCore(await loadModule());
});

const scene: LabScene = {
  shape: 'tetrahedron',
  objects: [
    { translate: [-1, 0, 0], pulse: { amount: 0.5, period: 2 } },
    { scale: [0.5, 2, 1], spin: [0, 90, 0], world: { rotate: [10, 0, 0], translate: [0, 1, 0] }, orbit: [0, 0, 30] },
  ],
};

describe('a lab scene', () => {
  it('has one object per motion, and the counts of all of them', () => {
    expect(buildScene(core, scene)).toEqual({ vertices: 24, triangles: 8 });
    expect(core.module._easel_object_count()).toBe(2);
  });

  it("shows a mesh it is given instead of its shape (a student's own shapes)", () => {
    const mesh = { positions: new Float32Array([0, 0, 0, 2, 0, 0, 0, 3, 0]), indices: new Uint32Array([0, 1, 2]) };
    // A tetrahedron each would be 12 vertices and 4 triangles.
    expect(buildScene(core, { ...scene, mesh })).toEqual({ vertices: 6, triangles: 2 });
  });

  it("shows a stage each object's transforms at the time it was posed", () => {
    buildScene(core, scene);
    poseScene(core, scene, 0.5);
    core.set({ shading: 'wireframe' });
    const frame = new StageFrame(core);
    core.beginFrame(0);
    try {
      frame.refresh({ shading: 'wireframe', zbuffer: false, cull: true });
      scene.objects.forEach((motion, i) => {
        const p = poseAt(motion, 0.5),
          o = frame.objects[i];
        const f32 = (v: number[]) => Array.from(Float32Array.from(v));
        expect([o.scale, o.rotate, o.translate, o.worldRotate, o.worldTranslate].map((a) => Array.from(a))).toEqual(
          [p.scale, p.rotate, p.translate, p.worldRotate, p.worldTranslate].map(f32),
        );
      });
      expect(Array.from(frame.objects[1].rotate)).toEqual([0, 45, 0]);
      expect(Array.from(frame.objects[1].worldRotate)).toEqual([10, 0, 15]);
    } finally {
      core.endFrame();
    }
  });
});
