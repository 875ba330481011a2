// The check registry: every lab folder's lab.ts (web/src/labs/NN-name/), found by
// name, in the order of the labs' numbers. This is what the check thread runs; the
// pages' texts and starters are added in catalog.ts, which the check thread does
// not load.
import { labsFromFolders, type Lab, type LabDefinition } from './define-lab';

export const LABS: readonly Lab[] = labsFromFolders(
  import.meta.glob<{ default?: LabDefinition }>('./[0-9][0-9]-*/lab.ts', { eager: true }),
);

export const LAB_CHECKS: ReadonlyMap<number, Lab> = new Map(LABS.map((lab) => [lab.number, lab]));
