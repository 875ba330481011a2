// window.easelLabs: the labs pages driven without the mouse, for tests and for the
// grader (scripts/grade.mjs). grade() runs the same checks the Check button runs,
// on a submission's text, and returns what a report needs: every check's result,
// its pictures as PNG files (data URLs), and the score.
import type { CheckResult, Picture } from '../lab-check';
import type { CameraOptions } from '../../engine/options';
import type { PixelStory } from '../../engine/pixel-story';
import type { StageResult } from '../../engine/stage-host';
import { BUILT } from '../catalog';
import type { LabChecker } from '../checker';
import { readSubmission } from '../submission';

export interface GradedCheck extends Omit<CheckResult, 'picture'> {
  /** PNG data URLs of the student's picture, the reference's and the differences. */
  figures?: { yours: string; reference: string; diff: string };
}

export interface GradeReport {
  lab: number;
  ok: boolean;
  /** Why nothing could be checked (a file that holds no stage of the lab). */
  error?: string;
  notes: string[];
  checks: GradedCheck[];
  passed: number;
  total: number;
  /** passed / total, 0 to 1. */
  score: number;
}

/** What the lab page adds: its code panel and Check button. */
export interface LabPageControls {
  setCode(stage: string, source: string): Promise<StageResult>;
  check(): Promise<CheckResult[]>;
  /** The camera the picture is drawn from, as the drag last left it. */
  camera(): CameraOptions;
  /** The story of pixel (x, y) of the picture shown (the pixel inspector, as window.easel.inspect). */
  inspect(x: number, y: number): Promise<PixelStory>;
  /** The story of pixel (x, y) of check `id`'s picture, in the frame the check drew (its scene,
   * options and size, the student's stages as it ran them), beside the reference's: as a click
   * on that picture shows it. From the checks' last run. */
  inspectCheck(id: string, x: number, y: number): Promise<PixelStory>;
}

export interface EaselLabs {
  ready: Promise<void>;
  labs(): { number: number; key: string; title: string }[];
  /** A lab's checks, in order. */
  checks(lab: number): { id: string; title: string }[];
  grade(lab: number, submission: string): Promise<GradeReport>;
  /** Only on a lab's page. */
  page: LabPageControls | null;
}

declare global {
  interface Window {
    easelLabs: EaselLabs;
  }
}

export function installLabAutomation(
  ready: Promise<void>,
  checker: LabChecker,
  page: LabPageControls | null,
): EaselLabs {
  const api: EaselLabs = {
    ready,
    page,
    labs: () => BUILT.map((l) => ({ number: l.number, key: l.key, title: l.title })),
    checks: (lab) => checksOf(lab).map(({ id, title }) => ({ id, title })),
    grade: (lab, submission) => grade(checker, lab, submission),
  };
  window.easelLabs = api;
  return api;
}

function builtLab(number: number) {
  const lab = BUILT.find((l) => l.number === number);
  if (!lab) throw new Error(`there is no lab ${number}; the labs are ${BUILT.map((l) => l.number).join(', ')}`);
  return lab;
}

function checksOf(number: number) {
  return builtLab(number).checks;
}

async function grade(checker: LabChecker, number: number, text: string): Promise<GradeReport> {
  const lab = builtLab(number);
  if (typeof text !== 'string') throw new Error('grade: the submission must be text');
  const submission = readSubmission(text, { stages: lab.stages, key: lab.key });
  if (!submission.ok)
    return { lab: number, ok: false, error: submission.error, notes: [], checks: [], passed: 0, total: 0, score: 0 };
  const results = await checker.check(number, submission.code);
  const passed = results.filter((r) => r.pass).length;
  return {
    lab: number,
    ok: true,
    notes: submission.notes,
    checks: results.map(graded),
    passed,
    total: results.length,
    score: results.length ? passed / results.length : 0,
  };
}

function graded({ picture, ...result }: CheckResult): GradedCheck {
  return picture
    ? {
        ...result,
        figures: {
          yours: png(picture, picture.yours),
          reference: png(picture, picture.reference),
          diff: png(picture, picture.diff),
        },
      }
    : result;
}

function png(p: Picture, rgba: Uint8ClampedArray): string {
  const canvas = document.createElement('canvas');
  canvas.width = p.width;
  canvas.height = p.height;
  canvas.getContext('2d')!.putImageData(new ImageData(new Uint8ClampedArray(rgba), p.width, p.height), 0, 0);
  return canvas.toDataURL('image/png');
}
