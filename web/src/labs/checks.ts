// Every lab's checks, by lab number: what the check thread runs. The pages'
// texts and starters are in catalog.ts, which the check thread does not load.
import type { LabChecks } from '../engine/lab-check';
import { lab as lab01 } from './01-transformations/lab';
import { lab as lab02 } from './02-shapes/lab';
import { lab as lab03 } from './03-world-space/lab';
import { lab as lab04 } from './04-view-space/lab';
import { lab as lab05 } from './05-perspective-and-cameras/lab';
import { lab as lab06 } from './06-triangle-rasterization/lab';
import { lab as lab07 } from './07-z-buffer/lab';
import { lab as lab08 } from './08-gouraud-shading/lab';
import { lab as lab09 } from './09-clipping/lab';
import { lab as lab10 } from './10-phong-shading/lab';
import { lab as lab11 } from './11-texture-mapping/lab';
import { lab as lab12 } from './12-bump-mapping/lab';
import { lab as lab13 } from './13-performance/lab';
import { lab as lab14 } from './14-robustness/lab';

export const LAB_CHECKS: ReadonlyMap<number, LabChecks> = new Map([lab01, lab02, lab03, lab04, lab05, lab06, lab07, lab08, lab09, lab10, lab11, lab12, lab13, lab14].map((lab) => [lab.number, lab]));
