// The code editor: CodeMirror 6 with JavaScript, the dark theme, frame completion
// and hover docs, Ctrl/Cmd+Enter to run, and errors shown where they are (a wavy
// underline, a gutter marker and a tinted line). One EditorView shows one tab's
// EditorState at a time; each tab keeps its own state, so its own undo history.
// A lab's given modules get a read-only state of their own (createReadOnlyState).
import { autocompletion, closeBrackets, closeBracketsKeymap, completionKeymap } from '@codemirror/autocomplete';
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import { javascript } from '@codemirror/lang-javascript';
import { bracketMatching, indentOnInput, indentUnit } from '@codemirror/language';
import { lintKeymap, setDiagnostics, type Diagnostic } from '@codemirror/lint';
import { highlightSelectionMatches, searchKeymap } from '@codemirror/search';
import {
  EditorState,
  Prec,
  RangeSet,
  StateEffect,
  StateField,
  type Extension,
  type Text,
  type TransactionSpec,
} from '@codemirror/state';
import {
  Decoration,
  EditorView,
  GutterMarker,
  drawSelection,
  dropCursor,
  gutterLineClass,
  highlightActiveLine,
  highlightActiveLineGutter,
  highlightSpecialChars,
  keymap,
  lineNumbers,
  rectangularSelection,
  type DecorationSet,
} from '@codemirror/view';
import { frameAssist } from './frame-completion';
import { hangingIndent } from './hanging-indent';
import type { LocatedError } from '../engine/student-code';
import { darkTheme } from './theme';

// CodeMirror's basic setup without code folding: a narrow panel keeps the room
// for code.
const setup: Extension = [
  lineNumbers(),
  highlightActiveLineGutter(),
  highlightSpecialChars(),
  history(),
  drawSelection(),
  dropCursor(),
  EditorState.allowMultipleSelections.of(true),
  indentOnInput(),
  bracketMatching(),
  closeBrackets(),
  autocompletion(),
  rectangularSelection(),
  highlightActiveLine(),
  highlightSelectionMatches(),
  keymap.of([
    ...closeBracketsKeymap,
    ...defaultKeymap,
    ...searchKeymap,
    ...historyKeymap,
    ...completionKeymap,
    ...lintKeymap,
    indentWithTab,
  ]),
];

// The line of the latest error, tinted, with its number in red; it moves with
// edits above it.
const setErrorLine = StateEffect.define<number | null>();

class ErrorLineNumber extends GutterMarker {
  elementClass = 'cm-error-gutter';
}
const errorNumber = new ErrorLineNumber();

const errorGutter = StateField.define<RangeSet<GutterMarker>>({
  create: () => RangeSet.empty,
  update(markers, tr) {
    markers = markers.map(tr.changes);
    for (const e of tr.effects) {
      if (e.is(setErrorLine)) markers = e.value === null ? RangeSet.empty : RangeSet.of([errorNumber.range(e.value)]);
    }
    return markers;
  },
  provide: (f) => gutterLineClass.from(f),
});

const errorLine = StateField.define<DecorationSet>({
  create: () => Decoration.none,
  update(lines, tr) {
    lines = lines.map(tr.changes);
    for (const e of tr.effects) {
      if (!e.is(setErrorLine)) continue;
      lines =
        e.value === null
          ? Decoration.none
          : Decoration.set([Decoration.line({ class: 'cm-error-line' }).range(e.value)]);
    }
    return lines;
  },
  provide: (f) => EditorView.decorations.from(f),
});

export interface EditorHooks {
  /** The text changed (typing, undo, reset, import). */
  change(state: EditorState): void;
  /** Ctrl/Cmd+Enter. */
  run(): void;
}

export function createState(text: string, hooks: EditorHooks): EditorState {
  const extensions: Extension[] = [
    Prec.highest(keymap.of([{ key: 'Mod-Enter', run: () => (hooks.run(), true), preventDefault: true }])),
    setup,
    javascript(),
    frameAssist(),
    darkTheme,
    errorLine,
    errorGutter,
    indentUnit.of('  '),
    EditorView.lineWrapping, // a narrow panel wraps long lines rather than hide them
    hangingIndent,
    EditorState.tabSize.of(2),
    EditorView.updateListener.of((u) => {
      if (u.docChanged) hooks.change(u.state);
    }),
  ];
  return EditorState.create({ doc: text, extensions });
}

/** A given module's text as the editor shows it: highlighted and explained like the
 * student's own, searchable and selectable, and refusing every edit. */
export function createReadOnlyState(text: string): EditorState {
  return EditorState.create({
    doc: text,
    extensions: [
      lineNumbers(),
      highlightSpecialChars(),
      drawSelection(),
      highlightActiveLine(),
      highlightSelectionMatches(),
      keymap.of([...defaultKeymap, ...searchKeymap]),
      javascript(),
      frameAssist(),
      darkTheme,
      EditorView.lineWrapping,
      hangingIndent,
      EditorState.tabSize.of(2),
      EditorState.readOnly.of(true),
    ],
  });
}

/** Offset of a 1-based line and column in `doc`, clamped into the document. */
export function offsetOf(doc: Text, line: number, column = 1): number {
  const l = doc.line(Math.min(Math.max(1, line), doc.lines));
  return Math.min(l.from + Math.max(0, column - 1), l.to);
}

/** The transaction that shows `error` (or clears every mark, for null). */
export function markError(state: EditorState, error: LocatedError | null): TransactionSpec {
  if (!error || error.line === undefined) {
    return { effects: [...effectsOf(setDiagnostics(state, [])), setErrorLine.of(null)] };
  }
  const doc = state.doc;
  const from = offsetOf(doc, error.line, error.column ?? 1);
  const line = doc.lineAt(from);
  // Underline the word (or character) at the column, or the whole line without one.
  let to = error.column === undefined ? line.to : from;
  if (error.column !== undefined) {
    while (to < line.to && /[\w$]/.test(doc.sliceString(to, to + 1))) to++;
    if (to === from) to = Math.min(from + 1, line.to);
  }
  const diagnostic: Diagnostic = {
    from: error.column === undefined ? line.from : from,
    to,
    severity: 'error',
    message: error.message,
  };
  const spec = setDiagnostics(state, [diagnostic]);
  return { effects: [...effectsOf(spec), setErrorLine.of(line.from)] };
}

function effectsOf(spec: TransactionSpec): StateEffect<unknown>[] {
  const e = spec.effects;
  return e === undefined ? [] : Array.isArray(e) ? [...e] : [e as StateEffect<unknown>];
}

/** Replaces the whole text as one undoable change. */
export function replaceAll(state: EditorState, text: string): TransactionSpec {
  return { changes: { from: 0, to: state.doc.length, insert: text }, userEvent: 'input.replace' };
}

/** Puts the cursor at a 1-based line and column and scrolls it into view. */
export function goTo(view: EditorView, line: number, column = 1): void {
  const pos = offsetOf(view.state.doc, line, column);
  view.dispatch({ selection: { anchor: pos }, effects: EditorView.scrollIntoView(pos, { y: 'center' }) });
  view.focus();
}
