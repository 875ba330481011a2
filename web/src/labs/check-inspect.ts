// The pixel inspector on a check's picture. A check sets its scene up in code (a
// mesh it made, its poses, options, camera and size, what it hides from the
// student's stage, edits between stages), so the scene is not sent anywhere: the
// check thread runs the check again, and when it reaches the frame that drew the
// picture, it tells the pixel's story there, with the student's stages as the
// check runs them, and again in the check's reference frame. The lab's live
// picture, in the render thread, is never touched.
//
// A check's frames are numbered from its first, so that the frame behind a picture
// is found again: the checks are seeded, and run again they draw the same frames.
import { STAGES, type StageName } from '../engine/core';
import type { PixelStory } from '../engine/pixel-story';
import { firstDifference } from '../engine/story-difference';
import { type SpacesBeforeView, type VertexStreams, withSpaces } from '../engine/worker/inspect-frame';
import type { PixelInCheck } from './check-protocol';
import { runChecks, type Check, type CheckResult, type LabChecks, type PictureFrames } from './lab-check';
import { LabRunner, type Edit, type Snapshot } from './lab-runner';

/** The stories of one pixel in the two frames of a check's picture, as they are told. */
interface Probe {
  check: Check;
  at: PixelInCheck;
  students: StageName[]; // the lab's stages, which the student's code runs in its frames
  yours?: PixelStory;
  reference?: PixelStory;
}

/** Thrown through the check once both stories are told: the rest of it need not run. */
const TOLD = new Error('told');

export class InspectingRunner extends LabRunner {
  private drawn = 0; // frames of the current check so far
  private readonly pictures = new WeakMap<Uint8ClampedArray, { frame: number; refused?: string }>();
  private probe: Probe | null = null;

  /** Runs a lab's checks (runChecks); a result whose picture is two of its check's frames says which. */
  checkAll(lab: LabChecks, started: (id: string) => void = () => {}): CheckResult[] {
    const results = runChecks(lab, this, (id) => {
      this.drawn = 0; // a check's frames are numbered from its first
      started(id);
    });
    return results.map((r) => {
      const frames = r.picture && this.framesOf(r.picture);
      return frames ? { ...r, picture: { ...r.picture!, frames } } : r;
    });
  }

  override run(student: boolean, until: StageName, edit?: Edit): Snapshot {
    const frame = this.drawn++;
    const probe = this.probe;
    const wanted = probe && frame === (student ? probe.at.frames.yours : probe.at.frames.reference);
    // The object and world positions, which a frame does not keep, from the same stages on their own first.
    const spaces = wanted ? this.spacesBeforeView(student, edit) : null;
    const snapshot = super.run(student, until, edit);
    if (until === 'raster') this.pictures.set(snapshot.pixels, { frame, refused: this.refusal() });
    if (probe && spaces) {
      this.tell(probe, student, snapshot, spaces);
      if (probe.yours && probe.reference) throw TOLD;
    }
    return snapshot;
  }

  /** The frames behind a picture, when both of its pictures are frames of the check's. */
  private framesOf(picture: { yours: Uint8ClampedArray; reference: Uint8ClampedArray }): PictureFrames | undefined {
    const yours = this.pictures.get(picture.yours),
      reference = this.pictures.get(picture.reference);
    if (!yours || !reference) return undefined;
    const refused = yours.refused ?? reference.refused;
    return { yours: yours.frame, reference: reference.frame, ...(refused && { refused }) };
  }

  /**
   * Runs check `at.check` of a lab (the student's code loaded) again, up to the
   * frames of its picture, and tells pixel (x, y)'s story in each: the student's
   * beside the reference's, with the first value that differs.
   */
  tellPixel(lab: LabChecks, at: PixelInCheck): PixelStory {
    const check = lab.checks[at.check];
    if (!check) throw new Error(`inspect: lab ${lab.number} has no check number ${at.check}`);
    if (at.frames.refused) throw new Error(`inspect: ${at.frames.refused}`);
    this.setHide(lab.hide ?? null);
    const start = performance.now();
    const probe: Probe = { check, at, students: [...lab.stages] };
    this.probe = probe;
    this.drawn = 0;
    try {
      check.run(this);
    } catch (error) {
      if (error !== TOLD) throw error;
    } finally {
      this.probe = null;
    }
    if (!probe.yours || !probe.reference)
      throw new Error(`inspect: the check '${check.id}' did not draw its picture's frames again`);
    const first = [...lab.stages].sort((a, b) => STAGES.indexOf(a) - STAGES.indexOf(b))[0];
    return {
      ...probe.yours,
      ms: performance.now() - start,
      reference: probe.reference,
      firstDifference: firstDifference(probe.yours, probe.reference, first),
    };
  }

  /** The pixel's story in the frame just drawn, once it is sure to be the picture's frame. */
  private tell(probe: Probe, student: boolean, snapshot: Snapshot, spaces: SpacesBeforeView): void {
    const { at } = probe;
    if (!samePixels(snapshot.pixels, student ? at.yours : at.reference))
      throw new Error(
        `inspect: the check '${probe.check.id}' drew a different picture this time (does your stage keep something from one frame to the next?): run the checks again`,
      );
    const story = withSpaces(this.core.inspect(at.x, at.y), spaces, student ? probe.students : []);
    if (student) probe.yours = story;
    else probe.reference = story;
  }

  /** The vertex streams after the object stage and after the world stage, each in a frame of its own. */
  private spacesBeforeView(student: boolean, edit?: Edit): SpacesBeforeView {
    const object = super.run(student, 'object', edit),
      world = super.run(student, 'world', edit);
    return {
      object: object.positions,
      world: world.positions,
      streams: { object: streams(object), world: streams(world) },
    };
  }

  /** Why the frame just drawn is not one the inspector can tell; undefined when it is. */
  private refusal(): string | undefined {
    if (this.look.shading === 'wireframe') return 'the picture is a wireframe, which draws no triangles';
    if (this.core.debug !== 'none') return `the picture shows the '${this.core.debug}' debug view`;
    if (this.core.raster !== 'halfspace')
      return `the picture is drawn by the '${this.core.raster}' raster; the inspector tells the half-space raster's story`;
    return undefined;
  }
}

/** A snapshot's vertex streams, by the names the stream table gives them. */
function streams(s: Snapshot): VertexStreams {
  return { position: s.positions, normal: s.normals, color: s.colors, uv: s.uvs, tangent: s.tangents };
}

function samePixels(a: Uint8ClampedArray, b: Uint8ClampedArray): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
