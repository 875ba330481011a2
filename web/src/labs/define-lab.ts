// What a lab's folder says about it: web/src/labs/NN-name/lab.ts exports
// `defineLab({...})` as its default, and that is the whole of it that code sees
// (its text, starter and figures sit beside it, found by name). The registry
// (checks.ts) and the catalog (catalog.ts) gather the folders; nothing lists them.
import { STAGES } from '../engine/core';
import type { LabScene } from '../engine/lab-scene';
import type { Options } from '../engine/options';
import type { LabChecks } from './lab-check';
import type { StudentDrag } from './page/student-orbit';
import type { StudentShapes } from './page/student-shapes';

export interface LabDefinition extends LabChecks {
  title: string;
  /** The paper's assignment it follows, if any. */
  paper?: string;
  summary: string;
  /** The picture beside the text: what it shows, and the options it is drawn with. */
  scene: LabScene;
  view: Options;
  /** A function of the student's that turns the camera when the picture is dragged. */
  drag?: StudentDrag;
  /** The student's shapes, shown in the picture after a Run. */
  shapes?: StudentShapes;
}

/** A lab as its folder defines it, with the folder's name as its key. */
export interface Lab extends LabDefinition {
  /** "07-z-buffer": the folder's name, and the lab's in URLs and storage. */
  key: string;
}

/** A lab's definition, typed; its folder checks it when the registry gathers it (labsFromFolders). */
export function defineLab(definition: LabDefinition): LabDefinition {
  return definition;
}

/** The labs from their folders' lab.ts modules, by path ("./07-z-buffer/lab.ts"), in the order of their numbers. */
export function labsFromFolders(modules: Record<string, { default?: LabDefinition }>): Lab[] {
  const labs = Object.entries(modules).map(([path, module]) =>
    labInFolder(path.split('/').at(-2) ?? path, module.default),
  );
  const numbers = new Map<number, string>();
  for (const lab of labs) {
    const other = numbers.get(lab.number);
    if (other) throw new Error(`web/src/labs/${lab.key}: lab ${lab.number} is also web/src/labs/${other}`);
    numbers.set(lab.number, lab.key);
  }
  return labs.sort((a, b) => a.number - b.number);
}

/** One folder's lab, checked against the folder: its number is the folder's NN, its stages are the pipeline's. */
function labInFolder(folder: string, definition: LabDefinition | undefined): Lab {
  const where = `web/src/labs/${folder}/lab.ts`;
  const nn = /^(\d\d)-[a-z0-9-]+$/.exec(folder)?.[1];
  if (!nn) throw new Error(`web/src/labs/${folder}: a lab's folder is named NN-name, such as 07-z-buffer`);
  if (!definition) throw new Error(`${where} has no default export: it ends with export default defineLab({ ... })`);
  if (definition.number !== Number(nn))
    throw new Error(`${where} says number: ${definition.number}, but its folder is numbered ${nn}`);
  if (definition.stages.length === 0) throw new Error(`${where} names no stages: the student writes at least one`);
  const unknown = definition.stages.filter((s) => !(STAGES as readonly string[]).includes(s));
  if (unknown.length)
    throw new Error(
      `${where} names stages ${unknown.map((s) => `'${s}'`).join(', ')}; the stages are ${STAGES.join(', ')}`,
    );
  return { ...definition, key: folder };
}
