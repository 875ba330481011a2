// A lab whose student writes the shapes (lab 2): after every Run that compiled,
// the picture shows their own cube(), cylinder(), cone() and sphere(), made in the
// render thread (watched like a stage: the page never runs student code itself)
// and set two by two on a turntable, so that every side comes round. Until their
// code runs, or where a function throws or returns no mesh, the picture is the
// lab's own scene and the note under it says why.
import type { MeshInput, StageName } from '../../engine/core';
import type { LabScene } from '../../engine/lab-scene';
import type { CameraOptions } from '../../engine/options';
import type { Renderer } from '../../engine/page/renderer';
import type { StageHost } from '../../engine/stage-host';
import { asMesh, type Mesh } from '../02-shapes/shape-checks';
import { callStudent } from './student-call';

export interface StudentShapes {
  stage: StageName;
  /** The functions the stage's module exports, each called with its arguments for one shape. */
  calls: { name: string; args: number[] }[];
  /** Where the picture looks at them from. */
  camera: CameraOptions;
}

const SPACING = 1.4; // from the turntable's centre, along x and z: shapes of radius 1 clear each other
const TURN: [number, number, number] = [0, 24, 0]; // degrees a second

/** What the picture needs: the render thread, the student's stages, and a note under the picture. */
export interface PictureParts {
  renderer: Renderer;
  host: StageHost;
  say: (text: string) => void;
  /** The lab's own shape, for the note. */
  base: string;
  /** Puts a scene in the picture, seen from the camera. */
  show: (scene: LabScene, camera: CameraOptions) => Promise<void>;
  /** Puts the lab's own scene back, with its camera. */
  back: () => Promise<void>;
}

/** The picture of a lab whose student writes shapes: call refresh() whenever their code may have changed. */
export class ShapesInPicture {
  private showing = false;
  private done = Promise.resolve();

  constructor(
    private readonly shapes: StudentShapes,
    private readonly parts: PictureParts,
  ) {}

  /** Shows the student's shapes if their stage runs and makes every one, the lab's scene if not (one refresh after another). */
  refresh(): void {
    this.done = this.done.then(() => this.show()).catch((error: unknown) => this.parts.say(String(error)));
  }

  private async show(): Promise<void> {
    const { renderer, host, say, base } = this.parts;
    const { stage, calls } = this.shapes;
    const made = host.active().includes(stage as StageName)
      ? await studentShapesScene(renderer, this.shapes, base)
      : null;
    let problem = typeof made === 'string' ? made : null;
    if (made && typeof made !== 'string') {
      try {
        await this.parts.show(made, this.shapes.camera);
        this.showing = true;
        return say(
          `The picture shows your shapes, turning: ${calls.map((c) => `${c.name}(${c.args.join(', ')})`).join(', ')}.`,
        );
      } catch (error) {
        problem = `the pipeline refused them: ${error instanceof Error ? error.message : String(error)}`;
      }
    }
    if (this.showing) await this.parts.back();
    this.showing = false;
    say(
      problem
        ? `The picture shows the lab's ${base}, because ${problem}.`
        : `The picture shows the lab's ${base}; your shapes take its place once your ${stage} stage runs.`,
    );
  }
}

/** The student's shapes as one scene, or what kept them out. */
async function studentShapesScene(renderer: Renderer, shapes: StudentShapes, base: string): Promise<LabScene | string> {
  const meshes: Mesh[] = [];
  for (const { name, args } of shapes.calls) {
    const made = await callStudent(renderer, shapes.stage, name, args, (value) =>
      asMesh(value, `${name}(${args.join(', ')})`),
    );
    if (!('value' in made)) return made.problem ?? `your code exports no function ${name}`;
    meshes.push(made.value);
  }
  return { shape: base, mesh: onTurntable(meshes), objects: [{ orbit: TURN }] };
}

/** The meshes in one, the k-th at a corner of a square round the origin (two by two). */
function onTurntable(meshes: Mesh[]): MeshInput {
  const vertices = meshes.reduce((n, m) => n + m.positions.length / 3, 0);
  const positions = new Float32Array(3 * vertices),
    normals = new Float32Array(3 * vertices);
  const indices = new Uint32Array(meshes.reduce((n, m) => n + m.indices.length, 0));
  let v = 0,
    t = 0;
  meshes.forEach((m, k) => {
    const x = k % 2 ? SPACING : -SPACING,
      z = k < 2 ? SPACING : -SPACING;
    for (let i = 0; i < m.positions.length; i += 3) {
      positions[3 * v + i] = m.positions[i] + x;
      positions[3 * v + i + 1] = m.positions[i + 1];
      positions[3 * v + i + 2] = m.positions[i + 2] + z;
    }
    normals.set(m.normals, 3 * v);
    for (let i = 0; i < m.indices.length; i++) indices[t + i] = m.indices[i] + v;
    v += m.positions.length / 3;
    t += m.indices.length;
  });
  return { positions, normals, indices };
}
