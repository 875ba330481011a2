// Completion after `frame.` and hover docs on `frame.<field>` in the editor, both
// read from frame.d.ts (through frame-docs.ts): the one description of the frame.
import type { Completion, CompletionContext, CompletionResult, CompletionSource } from '@codemirror/autocomplete';
import type { Extension } from '@codemirror/state';
import { hoverTooltip } from '@codemirror/view';
import { javascriptLanguage } from '@codemirror/lang-javascript';
import { syntaxTree } from '@codemirror/language';
import declarations from './frame.d.ts?raw';
import {
  findMember,
  frameNames,
  memberAccessBefore,
  membersOf,
  parseDeclarations,
  resolveChain,
  wordAt,
  type DocMember,
  type DocTable,
} from './frame-docs';

export const frameDocs: DocTable = parseDeclarations(declarations);

// Enough text before the cursor for any reasonable chain of members.
const LOOK_BACK = 400;

function docNode(signature: string, doc: string): HTMLElement {
  const box = document.createElement('div');
  box.className = 'frame-doc';
  const sig = document.createElement('code');
  sig.className = 'frame-doc-signature';
  sig.textContent = signature;
  const text = document.createElement('p');
  text.className = 'frame-doc-text';
  text.textContent = doc;
  box.append(sig, text);
  return box;
}

function completion(m: DocMember): Completion {
  return {
    label: m.name,
    type: m.kind === 'method' ? 'method' : 'property',
    detail: m.kind === 'method' ? m.signature.slice(m.name.length) : m.type,
    info: () => docNode(`${m.owner}.${m.signature}`, m.doc),
    boost: m.kind === 'property' ? 1 : 0,
  };
}

export function frameCompletionSource(table: DocTable): CompletionSource {
  const cache = new Map<string, Completion[]>();
  return (context: CompletionContext): CompletionResult | null => {
    // Not in comments and strings: there `frame.` is prose.
    const node = syntaxTree(context.state).resolveInner(context.pos, -1);
    if (/Comment|String|Template/.test(node.name)) return null;
    const start = Math.max(0, context.pos - LOOK_BACK);
    const before = context.state.sliceDoc(start, context.pos);
    const access = memberAccessBefore(before, before.length, frameNames(context.state.doc.toString()));
    if (!access) return null;
    const owner = resolveChain(table, access.chain);
    if (!owner) return null;
    if (!cache.has(owner)) cache.set(owner, membersOf(table, access.chain).map(completion));
    return { from: start + access.from, options: cache.get(owner)!, validFor: /^[\w$]*$/ };
  };
}

export function frameHover(table: DocTable): Extension {
  return hoverTooltip((view, pos) => {
    const line = view.state.doc.lineAt(pos);
    const word = wordAt(line.text, pos - line.from);
    if (!word) return null;
    const end = line.from + word.to;
    const start = Math.max(0, end - LOOK_BACK);
    const before = view.state.sliceDoc(start, end);
    const name = line.text.slice(word.from, word.to);
    const roots = frameNames(view.state.doc.toString());
    let signature: string, doc: string;
    const access = memberAccessBefore(before, before.length, roots);
    if (access) {
      const member = findMember(table, access.chain, name);
      if (!member) return null;
      signature = `${member.owner}.${member.signature}`;
      doc = member.doc;
    } else if (roots.includes(name) && /^\s*[.)]/.test(line.text.slice(word.to))) {
      // The frame itself, where it is used (frame.x) or declared (function stage(frame)).
      signature = `${name}: ${table.root}`;
      doc = `${table.stageDoc} Type "${name}." for its fields.`;
    } else {
      return null;
    }
    return {
      pos: line.from + word.from,
      end,
      above: true,
      create: () => ({ dom: docNode(signature, doc) }),
    };
  });
}

/** Both, for the JavaScript language the editor uses. */
export function frameAssist(table: DocTable = frameDocs): Extension {
  return [javascriptLanguage.data.of({ autocomplete: frameCompletionSource(table) }), frameHover(table)];
}
