// The check the panel makes before it sends any code to the render thread: the
// source must parse as an ES2022 module, a stage must export its function as the
// default, and the only module a stage may import is ./helpers.js. A problem is
// reported at its line and column (both from 1) and nothing is sent.
import { parse, type Node, type Program } from 'acorn';
import type { CodeError } from './host';

export type ModuleKind = 'stage' | 'helpers';

export const HELPERS_MODULE = './helpers.js';

export function checkSource(source: string, kind: ModuleKind): CodeError | null {
  let program: Program;
  try {
    program = parse(source, { ecmaVersion: 2022, sourceType: 'module', locations: true });
  } catch (error) {
    return syntaxError(error);
  }
  for (const node of program.body) {
    if (node.type !== 'ImportDeclaration' && !(node.type === 'ExportAllDeclaration' || node.type === 'ExportNamedDeclaration')) continue;
    const from = (node as { source?: { value: unknown } | null }).source?.value;
    if (from === undefined || from === null) continue;
    if (kind === 'helpers') return at(node, 'helpers.js cannot import other modules: keep everything it needs in this file');
    if (from !== HELPERS_MODULE) return at(node, `A stage can import only from '${HELPERS_MODULE}' (the helpers tab), not from '${String(from)}'`);
  }
  if (kind === 'stage') {
    const exported = program.body.find((n) => n.type === 'ExportDefaultDeclaration');
    if (!exported) {
      return { message: 'The stage must be the default export: export default function stage(frame) { ... }', line: 1, column: 1 };
    }
    const d = (exported as { declaration: Node }).declaration;
    const callable = ['FunctionDeclaration', 'FunctionExpression', 'ArrowFunctionExpression', 'Identifier'].includes(d.type);
    if (!callable) return at(exported, 'The default export must be a function that takes the frame: export default function stage(frame) { ... }');
  }
  return null;
}

function at(node: Node, message: string): CodeError {
  return { message, line: node.loc!.start.line, column: node.loc!.start.column + 1 };
}

// acorn's SyntaxError carries loc { line (from 1), column (from 0) } and repeats it
// at the end of the message: "Unexpected token (3:4)".
function syntaxError(error: unknown): CodeError {
  const e = error as { message?: string; loc?: { line: number; column: number } };
  const message = String(e.message ?? error).replace(/\s*\(\d+:\d+\)$/, '');
  if (!e.loc) return { message };
  return { message, line: e.loc.line, column: e.loc.column + 1 };
}
