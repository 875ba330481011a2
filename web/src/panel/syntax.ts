// The check the panel makes before it sends any code to the render thread: the
// source must parse as a module, a stage must export its function as the default,
// and the only modules a stage may import are ./helpers.js and those the page gives
// (`given`, file names; the render thread checks the same again:
// engine/student-code.ts). A problem is reported at its line and column (both from
// 1) and nothing is sent.
import type { Node } from 'acorn';
import { parseModule, refusedImport, type ModuleKind } from '../engine/student-code';
import type { LocatedError } from '../engine/student-code';

export function checkSource(source: string, kind: ModuleKind, given: readonly string[] = []): LocatedError | null {
  const parsed = parseModule(source);
  if (!parsed.ok) return parsed.error;
  const program = parsed.program;
  const refused = refusedImport(program, kind, given);
  if (refused) return refused;
  if (kind === 'stage') {
    const exported = program.body.find((n) => n.type === 'ExportDefaultDeclaration');
    if (!exported) {
      return {
        message: 'The stage must be the default export: export default function stage(frame) { ... }',
        line: 1,
        column: 1,
      };
    }
    const d = (exported as { declaration: Node }).declaration;
    const callable = ['FunctionDeclaration', 'FunctionExpression', 'ArrowFunctionExpression', 'Identifier'].includes(
      d.type,
    );
    if (!callable)
      return at(
        exported,
        'The default export must be a function that takes the frame: export default function stage(frame) { ... }',
      );
  }
  return null;
}

function at(node: Node, message: string): LocatedError {
  return { message, line: node.loc!.start.line, column: node.loc!.start.column + 1 };
}
