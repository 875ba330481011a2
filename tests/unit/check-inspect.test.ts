// The pixel inspector on a check's picture (web/src/labs/check-inspect.ts), in Node
// on the real module: a picture check's result says which of its frames drew its
// pictures; the check run again tells a pixel's story in them, whose colours are
// the pictures' own, with the student's stage as the check ran it (what the lab
// hides hidden) beside the reference. In every lab, a check run again on its own
// draws its pictures again. A picture that is no frame's says so, and a stage that
// draws another picture when run again is refused.
import { beforeAll, describe, expect, it } from 'vitest';
import { EaselCore } from '../../web/src/engine/core';
import { InspectingRunner } from '../../web/src/labs/check-inspect';
import { LAB_CHECKS } from '../../web/src/labs/checks';
import type { CheckResult, Picture } from '../../web/src/labs/lab-check';
import { seededBugs, solution, testedLabs } from '../labs/submissions';
import { dataLoader, HELPERS } from './lab-check-run';
import { modelBytes } from './model-files';
import { loadModule } from './module';

let core: EaselCore;
beforeAll(async () => {
  core = new EaselCore(await loadModule());
});

/** A runner with `source` loaded as the lab's stage. */
async function runnerFor(lab: number, source: string): Promise<InspectingRunner> {
  const runner = new InspectingRunner(core);
  const checks = LAB_CHECKS.get(lab)!;
  for (const name of checks.models ?? []) runner.models.set(name, modelBytes(name));
  const stages = Object.fromEntries(checks.stages.map((stage) => [stage, source]));
  const failed = await runner.loadLab(checks, { stages, helpers: HELPERS }, undefined, dataLoader);
  if (failed) throw new Error(`${failed.stage} did not load: ${failed.error.message}`);
  return runner;
}

/** The pixel where the two pictures differ most, and its colour in each. */
function mostDiffering(p: Picture) {
  let best = -1,
    at = 0;
  for (let i = 0; i < p.yours.length; i += 4) {
    let d = 0;
    for (let k = 0; k < 3; k++) d += Math.abs(p.yours[i + k] - p.reference[i + k]);
    if (d > best) [best, at] = [d, i];
  }
  const rgb = (rgba: Uint8ClampedArray) => [rgba[at], rgba[at + 1], rgba[at + 2]];
  return { x: (at / 4) % p.width, y: Math.floor(at / 4 / p.width), yours: rgb(p.yours), reference: rgb(p.reference) };
}

function resultOf(results: CheckResult[], id: string): { check: number; picture: Picture } {
  const check = results.findIndex((r) => r.id === id);
  return { check, picture: results[check].picture! };
}

describe("a check's picture, inspected", () => {
  it("lab 8: the story of a differing pixel is the check's frame's, the student's view stage first", async () => {
    const bug = (await seededBugs(8)).find((b) => b.name === 'wrong-light-reversed')!;
    const runner = await runnerFor(8, bug.source);
    const lab = LAB_CHECKS.get(8)!;
    const results = runner.checkAll(lab);
    const { check, picture } = resultOf(results, 'picture');
    expect(results[check].pass).toBe(false);
    expect(picture.frames).toBeDefined();
    expect(picture.frames!.refused).toBeUndefined();
    // Numbers-only checks show no picture.
    expect(resultOf(results, 'vertex-normals').picture).toBeUndefined();

    const pixel = mostDiffering(picture);
    const { yours, reference, frames } = picture;
    const story = runner.tellPixel(lab, { check, frames: frames!, x: pixel.x, y: pixel.y, yours, reference });
    expect([story.x, story.y]).toEqual([pixel.x, pixel.y]);
    expect(story.pixel).toEqual(pixel.yours);
    expect(story.reference!.pixel).toEqual(pixel.reference);
    expect(story.shading!.mode).toBe('gouraud');
    expect(story.firstDifference!.stage).toBe('view');
    for (const corner of story.corners!) {
      expect(corner.object).toHaveLength(3);
      expect(corner.world).toHaveLength(3);
    }
    // The stream table: the view column is the student's, and the object and world
    // columns hold every stream the list gives, normals with positions.
    const table = story.streamTable!;
    expect(table.student).toEqual(['view']);
    expect(story.reference!.streamTable!.student).toEqual([]);
    const normal = table.corners[0].rows.normal;
    for (const stage of ['object', 'world'] as const) expect(normal[table.columns.indexOf(stage)]).toHaveLength(3);
    // Run again, the checks give the same results: the inspection left nothing behind.
    const again = runner.checkAll(lab);
    expect(again.map((r) => r.detail)).toEqual(results.map((r) => r.detail));
  });

  it('lab 6: pictures counted from coverage masks are no frames; a frame of another raster says why not', async () => {
    const bug = (await seededBugs(6)).find((b) => b.name === 'wrong-pixel-corners')!;
    const runner = await runnerFor(6, bug.source);
    const results = runner.checkAll(LAB_CHECKS.get(6)!);
    const pictures = results.filter((r) => r.picture).map((r) => r.picture!);
    expect(pictures.some((p) => p.frames === undefined)).toBe(true);
    for (const p of pictures) if (p.frames) expect(p.frames.refused).toMatch(/raster|wireframe/);
  });

  it('a stage that draws another picture when the check runs again is refused, naming why', async () => {
    // Each frame a little darker than the one before: the check's frames cannot be drawn again.
    const source = solution(8).replace(
      '  lightVertices(frame);\n}',
      '  lightVertices(frame);\n  drawn++;\n  for (let i = 0; i < frame.colors.length; i++) frame.colors[i] *= 0.99 ** drawn;\n}\nlet drawn = 0;',
    );
    const lab = LAB_CHECKS.get(8)!;
    const runner = await runnerFor(8, source);
    const { check, picture } = resultOf(runner.checkAll(lab), 'picture');
    const reloaded = await runnerFor(8, source);
    const { yours, reference, frames } = picture;
    expect(() => reloaded.tellPixel(lab, { check, frames: frames!, x: 120, y: 75, yours, reference })).toThrow(
      "inspect: the check 'picture' drew a different picture this time (does your stage keep something from one frame to the next?): run the checks again",
    );
  });

  it('in every lab, each failing picture check run again on its own draws the same pictures', async () => {
    const told: string[] = [];
    for (const number of testedLabs()) {
      const lab = LAB_CHECKS.get(number)!;
      for (const bug of await seededBugs(number)) {
        const runner = await runnerFor(number, bug.source);
        const results = runner.checkAll(lab);
        const inspectable = results.filter((r) => !r.pass && r.picture?.frames && !r.picture.frames.refused);
        for (const r of inspectable) {
          const { yours, reference, frames, width } = r.picture!;
          const { x, y } = mostDiffering(r.picture!);
          const at = { check: results.indexOf(r), frames: frames!, x, y, yours, reference };
          const p = 4 * (y * width + x);
          expect(runner.tellPixel(lab, at).pixel).toEqual([...yours.slice(p, p + 3)]);
          told.push(`${number} ${r.id}`);
        }
        if (inspectable.length) break; // one seeded bug a lab
      }
    }
    expect(told.length).toBeGreaterThanOrEqual(20);
  }, 240_000);
});
