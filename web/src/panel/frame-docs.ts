// The editor's knowledge of the frame, read from frame.d.ts: the one description of
// StageFrame, kept by hand. This module parses its interfaces (each member with the
// doc comment above it) into a table, and answers "what can follow `frame.camera.`"
// and "what is `frame.screenXY`" for completion and hover. Pure functions, no DOM.

export interface DocMember {
  /** The interface it belongs to, e.g. 'StageFrame'. */
  owner: string;
  name: string;
  kind: 'property' | 'method';
  /** The property's type, or the method's return type. */
  type: string;
  /** What the editor shows: `positions: Float32Array`, `addVertices(n: number): number`. */
  signature: string;
  doc: string;
  readonly: boolean;
}

export interface DocTable {
  interfaces: Map<string, DocMember[]>;
  /** The interface the stage's parameter has. */
  root: string;
  /** The doc comment of the stage function itself. */
  stageDoc: string;
}

const MEMBER = /^(readonly\s+)?([A-Za-z_$][\w$]*)\s*(\(([^)]*)\))?\s*:\s*(.+?);\s*$/;

/** Reads `export interface X { ... }` blocks and the default-exported stage function. */
export function parseDeclarations(text: string): DocTable {
  const interfaces = new Map<string, DocMember[]>();
  let root = 'StageFrame';
  let stageDoc = '';
  let owner: string | null = null;
  let doc = '';
  let inComment = false;
  let comment: string[] = [];

  for (const raw of text.split('\n')) {
    const line = raw.trim();
    if (inComment || line.startsWith('/**')) {
      comment.push(line);
      inComment = !line.endsWith('*/');
      if (!inComment) {
        doc = cleanComment(comment.join('\n'));
        comment = [];
      }
      continue;
    }
    if (line === '' || line.startsWith('//')) continue;
    const stage = /^export\s+default\s+function\s+\w*\s*\(\s*\w+\s*:\s*(\w+)\s*\)/.exec(line);
    if (stage) {
      root = stage[1];
      stageDoc = doc;
    } else if (/^export\s+interface\s+(\w+)/.test(line)) {
      owner = /^export\s+interface\s+(\w+)/.exec(line)![1];
      interfaces.set(owner, []);
    } else if (line.startsWith('}')) {
      owner = null;
    } else if (owner) {
      const m = MEMBER.exec(line);
      if (m) {
        const [, ro, name, call, params, type] = m;
        const member: DocMember = {
          owner,
          name,
          kind: call ? 'method' : 'property',
          type: type.trim(),
          signature: call ? `${name}(${params.trim()}): ${type.trim()}` : `${name}: ${type.trim()}`,
          doc,
          readonly: !!ro,
        };
        interfaces.get(owner)!.push(member);
      }
    }
    doc = '';
  }
  return { interfaces, root, stageDoc };
}

function cleanComment(c: string): string {
  return c
    .replace(/^\/\*\*/, '')
    .replace(/\*\/$/, '')
    .split('\n')
    .map((l) => l.replace(/^\s*\*\s?/, '').trim())
    .join(' ')
    .replace(/\s+/g, ' ')
    .trim();
}

/**
 * The interface reached by a chain of member names from the stage's parameter:
 * [] is the frame, ['camera'] a StageCamera, ['objects', '[]'] a StageObject.
 * null when the chain leaves what the table knows (a number, an unknown name).
 */
export function resolveChain(table: DocTable, chain: string[]): string | null {
  let type: string | null = table.root;
  for (const step of chain) {
    if (type === null) return null;
    if (step === '[]') {
      const element: RegExpExecArray | null = /^(\w+)\[\]$/.exec(type);
      type = element ? element[1] : null;
      continue;
    }
    const member = table.interfaces.get(type)?.find((m) => m.name === step && m.kind === 'property');
    type = member ? member.type : null;
  }
  return type !== null && table.interfaces.has(type) ? type : null;
}

export function membersOf(table: DocTable, chain: string[]): DocMember[] {
  const owner = resolveChain(table, chain);
  return owner ? table.interfaces.get(owner)! : [];
}

export function findMember(table: DocTable, chain: string[], name: string): DocMember | null {
  return membersOf(table, chain).find((m) => m.name === name) ?? null;
}

export interface MemberAccess {
  /** The names between the frame and the member: ['camera'] in `frame.camera.eye`. */
  chain: string[];
  /** What is typed of the member so far, and where it starts. */
  partial: string;
  from: number;
}

/**
 * Reads back from `pos` in `text` for `<frame>.<a>[...].<b>.<partial>`, where <frame>
 * is one of `roots` (the stage's parameter names). null when the text there is not
 * such an access. Index expressions are skipped (any brackets, balanced, no nesting
 * across lines) and stand for an element: `frame.lights[i].` is ['lights', '[]'].
 */
export function memberAccessBefore(text: string, pos: number, roots: readonly string[]): MemberAccess | null {
  let i = pos;
  while (i > 0 && isIdent(text.charCodeAt(i - 1))) i--;
  const partial = text.slice(i, pos);
  const from = i;
  const chain: string[] = [];
  for (;;) {
    let j = skipSpaces(text, i);
    if (text[j - 1] !== '.') return null;
    j = skipSpaces(text, j - 1);
    if (text[j - 1] === '?') j--; // optional chaining: frame.camera?.eye
    let indices = 0;
    while (text[j - 1] === ']') {
      const open = matchingBracket(text, j - 1);
      if (open < 0) return null;
      indices++;
      j = skipSpaces(text, open);
    }
    let k = j;
    while (k > 0 && isIdent(text.charCodeAt(k - 1))) k--;
    if (k === j) return null;
    const name = text.slice(k, j);
    const b = skipSpaces(text, k);
    const head = text[b - 1] !== '.' || text[b - 2] === '.'; // not a member, or after a spread
    if (head) return indices === 0 && roots.includes(name) ? { chain, partial, from } : null;
    chain.unshift(name, ...Array<string>(indices).fill('[]'));
    i = k;
  }
}

// The [ that opens the ] at `close`, on the same line; -1 if none.
function matchingBracket(text: string, close: number): number {
  let depth = 0;
  for (let j = close; j >= 0; j--) {
    const c = text[j];
    if (c === ']') depth++;
    else if (c === '[' && --depth === 0) return j;
    else if (c === '\n') return -1;
  }
  return -1;
}

/** The word (identifier) around `pos`: its start and end, or null. */
export function wordAt(text: string, pos: number): { from: number; to: number } | null {
  let from = pos;
  let to = pos;
  while (from > 0 && isIdent(text.charCodeAt(from - 1))) from--;
  while (to < text.length && isIdent(text.charCodeAt(to))) to++;
  return from < to ? { from, to } : null;
}

/**
 * Names the stage's frame goes by in `source`: `frame` always, and the first
 * parameter of a default-exported function (`export default function raster(f)`).
 */
export function frameNames(source: string): string[] {
  const names = ['frame'];
  const m = /export\s+default\s+(?:async\s+)?function\s*[\w$]*\s*\(\s*([A-Za-z_$][\w$]*)/.exec(source);
  if (m && !names.includes(m[1])) names.push(m[1]);
  return names;
}

function skipSpaces(text: string, i: number): number {
  while (i > 0 && (text[i - 1] === ' ' || text[i - 1] === '\t')) i--;
  return i;
}

function isIdent(c: number): boolean {
  return (c >= 48 && c <= 57) || (c >= 65 && c <= 90) || (c >= 97 && c <= 122) || c === 95 || c === 36;
}
