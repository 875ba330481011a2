// Wrapped lines that keep their indentation: a long line wraps to where its text
// starts (after the indent, and after the `// ` of a comment), not to the left
// edge, so a wrapped comment still reads as one. Only the lines in view are
// decorated.
import { RangeSetBuilder } from '@codemirror/state';
import { Decoration, ViewPlugin, type DecorationSet, type EditorView, type ViewUpdate } from '@codemirror/view';

/** How many columns a wrapped continuation of `text` is indented by. */
export function hangingColumns(text: string): number {
  const m = /^(\s*)(\/\/ ?|\* ?|\/\*\* ?)?/.exec(text)!;
  const indent = m[1].replace(/\t/g, '  ').length;
  return indent + (m[2]?.length ?? 0);
}

const cache = new Map<number, Decoration>();
function decoration(columns: number): Decoration {
  let d = cache.get(columns);
  if (!d) {
    d = Decoration.line({
      attributes: { style: `padding-left: calc(${columns}ch + 6px); text-indent: -${columns}ch` },
    });
    cache.set(columns, d);
  }
  return d;
}

function build(view: EditorView): DecorationSet {
  const builder = new RangeSetBuilder<Decoration>();
  for (const { from, to } of view.visibleRanges) {
    for (let pos = from; pos <= to; ) {
      const line = view.state.doc.lineAt(pos);
      const columns = hangingColumns(line.text);
      if (columns > 0) builder.add(line.from, line.from, decoration(columns));
      pos = line.to + 1;
    }
  }
  return builder.finish();
}

export const hangingIndent = ViewPlugin.fromClass(
  class {
    decorations: DecorationSet;
    constructor(view: EditorView) {
      this.decorations = build(view);
    }
    update(u: ViewUpdate) {
      if (u.docChanged || u.viewportChanged) this.decorations = build(u.view);
    }
  },
  { decorations: (v) => v.decorations },
);
