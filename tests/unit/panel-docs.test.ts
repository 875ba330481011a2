// The frame's description (web/src/panel/frame.d.ts): the editor's completion and
// hover text come from it, so it must describe every field and method a stage can
// use on the real StageFrame, and nothing that is not there.
import { beforeAll, describe, expect, it } from 'vitest';
import declarations from '../../web/src/panel/frame.d.ts?raw';
import {
  findMember,
  frameNames,
  memberAccessBefore,
  membersOf,
  parseDeclarations,
  resolveChain,
  wordAt,
} from '../../web/src/panel/frame-docs';
import { EaselCore } from '../../web/src/engine/core';
import { StageFrame } from '../../web/src/engine/worker/stage-frame';
import { loadModule } from './module';

const table = parseDeclarations(declarations);

// What StageFrame has that a stage does not use: the stage slot's refresh and the
// private plumbing over the module's memory.
const INTERNAL = new Set([
  'constructor',
  'refresh',
  'core',
  'm',
  'memory',
  'pointers',
  'scratch',
  'scratchView',
  'lengthOf',
  'take',
  'resize',
  'takeFramebuffer',
  'takeTexture',
  'readObjects',
  'readCamera',
  'view',
  'f32',
]);

describe('frame.d.ts', () => {
  let frame: StageFrame;
  beforeAll(async () => {
    const core = new EaselCore(await loadModule());
    core.loadShape('cube');
    core.beginFrame(0);
    frame = new StageFrame(core);
    frame.refresh({ shading: 'gouraud', zbuffer: true, cull: true });
    core.endFrame();
  });

  it('reads the stage signature and every interface', () => {
    expect(table.root).toBe('StageFrame');
    expect(table.stageDoc).toMatch(/once per frame/);
    expect([...table.interfaces.keys()]).toEqual([
      'StageFrame',
      'StageCamera',
      'StageMaterial',
      'StageLight',
      'StageObject',
      'PixelFault',
    ]);
  });

  it('documents every field and method of the real StageFrame, and only those', () => {
    const own = Object.keys(frame);
    const proto = Object.getOwnPropertyNames(StageFrame.prototype);
    const runtime = [...own, ...proto].filter((k) => !INTERNAL.has(k));
    const documented = table.interfaces.get('StageFrame')!.map((m) => m.name);
    expect([...documented].sort()).toEqual([...new Set(runtime)].sort());
  });

  it('documents the camera, material, lights and objects as they are', () => {
    const check = (name: string, value: object) =>
      expect(
        table.interfaces
          .get(name)!
          .map((m) => m.name)
          .sort(),
      ).toEqual(Object.keys(value).sort());
    check('StageCamera', frame.camera);
    check('StageMaterial', frame.material);
    check('StageObject', frame.objects[0]);
    check('StageLight', frame.lights[0]);
  });

  it('gives every member a doc comment, and methods their parameters', () => {
    for (const members of table.interfaces.values()) {
      for (const m of members) {
        expect(m.doc.length, `${m.owner}.${m.name}`).toBeGreaterThan(8);
        if (m.kind === 'method') expect(m.signature).toMatch(/^\w+\(.*\): .+$/);
      }
    }
    const methods = table.interfaces.get('StageFrame')!.filter((m) => m.kind === 'method');
    for (const m of methods) expect(typeof (frame as any)[m.name], m.name).toBe('function');
    expect(findMember(table, [], 'addVertices')!.signature).toBe('addVertices(n: number): number');
  });

  it('says the units, spaces and layouts a student needs', () => {
    const doc = (name: string) => findMember(table, [], name)!.doc;
    expect(doc('positions')).toMatch(/x y z per vertex.*object space.*world space.*view space/i);
    expect(doc('screenXY')).toMatch(/24\.8 fixed point/);
    expect(doc('color')).toMatch(/RGBA8 with R in the low byte/);
    expect(doc('viewMatrix')).toMatch(/column-major/);
    expect(findMember(table, ['lights', '[]'], 'vector')!.doc).toMatch(/View space/);
  });
});

describe('member chains for completion and hover', () => {
  const roots = ['frame', 'f'];
  const at = (text: string) => memberAccessBefore(text, text.length, roots);

  it('finds the frame and what follows it', () => {
    expect(at('const x = frame.')).toEqual({ chain: [], partial: '', from: 16 });
    expect(at('  frame.pos')).toEqual({ chain: [], partial: 'pos', from: 8 });
    expect(at('f.camera.ey')!.chain).toEqual(['camera']);
    expect(at('frame.lights[i + 1].')!.chain).toEqual(['lights', '[]']);
    expect(at('frame . camera . ')!.chain).toEqual(['camera']);
    expect(at('frame.camera?.e')!.chain).toEqual(['camera']);
  });

  it('ignores what is not the frame', () => {
    expect(at('other.')).toBeNull();
    expect(at('this.frame.')).toBeNull();
    expect(at('myframe.')).toBeNull();
    expect(at('frame')).toBeNull();
    expect(at('frame[0].')).toBeNull();
  });

  it('resolves chains to the interfaces of the table', () => {
    expect(resolveChain(table, [])).toBe('StageFrame');
    expect(resolveChain(table, ['camera'])).toBe('StageCamera');
    expect(resolveChain(table, ['objects', '[]'])).toBe('StageObject');
    expect(resolveChain(table, ['positions'])).toBeNull();
    expect(resolveChain(table, ['nothing'])).toBeNull();
    expect(membersOf(table, ['material']).map((m) => m.name)).toContain('shininess');
  });

  it("knows the stage's own name for the frame", () => {
    expect(frameNames('export default function raster(f) {}')).toEqual(['frame', 'f']);
    expect(frameNames('export default function (frame) {}')).toEqual(['frame']);
    expect(frameNames('const x = 1;')).toEqual(['frame']);
  });

  it('finds the word under the pointer', () => {
    expect(wordAt('frame.screenXY[0]', 9)).toEqual({ from: 6, to: 14 });
    expect(wordAt('a + b', 2)).toBeNull();
  });
});
