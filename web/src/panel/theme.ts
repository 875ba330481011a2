// The editor's dark theme, in the page's palette (ui/style.css): the panel's
// background, the fields' lines, the accent blue, and the profiler's stage colours
// for the syntax.
import { HighlightStyle, syntaxHighlighting } from '@codemirror/language';
import type { Extension } from '@codemirror/state';
import { EditorView } from '@codemirror/view';
import { tags as t } from '@lezer/highlight';

const c = {
  bg: '#11141a',
  gutter: '#11141a',
  line: '#232932',
  field: '#1c2129',
  text: '#e3e6ea',
  muted: '#8a94a2',
  faint: '#5d6673',
  accent: '#5aa9ff',
  danger: '#ff7b84',
  cyan: '#6fcfd8',
  green: '#7dd3a8',
  yellow: '#e6c46a',
  orange: '#f09a5e',
  purple: '#b48cf2',
  blue: '#9cc8ff',
};

const mono = "ui-monospace, 'SFMono-Regular', 'JetBrains Mono', 'DejaVu Sans Mono', Menlo, Consolas, monospace";

const editorTheme = EditorView.theme(
  {
    '&': { color: c.text, backgroundColor: c.bg, fontSize: '12px', height: '100%' },
    '.cm-scroller': { fontFamily: mono, lineHeight: '1.55' },
    '.cm-content': { caretColor: c.accent, padding: '8px 0' },
    '.cm-cursor, .cm-dropCursor': { borderLeftColor: c.accent, borderLeftWidth: '2px' },
    '&.cm-focused': { outline: 'none' },
    '&.cm-focused > .cm-scroller > .cm-selectionLayer .cm-selectionBackground, .cm-selectionBackground, .cm-content ::selection':
      { backgroundColor: 'rgba(90, 169, 255, 0.24)' },
    '.cm-activeLine': { backgroundColor: 'rgba(255, 255, 255, 0.028)' },
    '.cm-gutters': { backgroundColor: c.gutter, color: c.faint, border: 'none', borderRight: `1px solid ${c.line}` },
    '.cm-activeLineGutter': { backgroundColor: 'rgba(255, 255, 255, 0.04)', color: c.muted },
    '.cm-lineNumbers .cm-gutterElement': { padding: '0 8px 0 10px' },
    '.cm-foldPlaceholder': { backgroundColor: c.field, border: `1px solid ${c.line}`, color: c.muted },
    '.cm-matchingBracket, .cm-nonmatchingBracket': { backgroundColor: 'rgba(90, 169, 255, 0.18)', outline: 'none' },
    '.cm-searchMatch': { backgroundColor: 'rgba(230, 196, 106, 0.22)', outline: `1px solid rgba(230, 196, 106, 0.5)` },
    '.cm-searchMatch.cm-searchMatch-selected': { backgroundColor: 'rgba(230, 196, 106, 0.4)' },
    '.cm-selectionMatch': { backgroundColor: 'rgba(255, 255, 255, 0.07)' },
    '.cm-panels': { backgroundColor: c.field, color: c.text, borderColor: c.line },
    '.cm-panels input, .cm-panels button': {
      color: c.text,
      backgroundColor: c.bg,
      border: `1px solid ${c.line}`,
      borderRadius: '4px',
    },
    '.cm-tooltip': {
      backgroundColor: '#181c24',
      border: `1px solid ${c.line}`,
      borderRadius: '6px',
      color: c.text,
      boxShadow: '0 8px 24px rgba(0,0,0,0.45)',
    },
    '.cm-tooltip-autocomplete > ul': { fontFamily: mono, fontSize: '12px', maxHeight: '16em' },
    '.cm-tooltip-autocomplete > ul > li': { padding: '1px 8px !important' },
    '.cm-tooltip-autocomplete > ul > li[aria-selected]': { backgroundColor: 'rgba(90, 169, 255, 0.22)', color: c.text },
    '.cm-completionDetail': { color: c.muted, fontStyle: 'normal', marginLeft: '1em' },
    '.cm-completionMatchedText': { color: c.accent, textDecoration: 'none' },
    '.cm-completionInfo': { padding: '8px 10px', maxWidth: '340px' },
    '.cm-diagnostic-error': { borderLeftColor: c.danger },
    '.cm-lintRange-error': {
      backgroundImage: 'none',
      textDecoration: `underline wavy ${c.danger}`,
      textUnderlineOffset: '3px',
    },
    '.cm-lint-marker-error': { content: 'none' },
    '.cm-error-line': { backgroundColor: 'rgba(255, 123, 132, 0.1)' },
    '.cm-gutterElement.cm-error-gutter': { color: c.danger, fontWeight: '600' },
  },
  { dark: true },
);

const highlight = HighlightStyle.define([
  { tag: [t.keyword, t.controlKeyword, t.moduleKeyword, t.operatorKeyword, t.definitionKeyword], color: c.purple },
  { tag: [t.string, t.special(t.string), t.regexp], color: c.green },
  { tag: [t.number, t.bool, t.null, t.atom], color: c.orange },
  { tag: [t.comment, t.lineComment, t.blockComment, t.docComment], color: c.faint, fontStyle: 'italic' },
  { tag: [t.function(t.variableName), t.function(t.definition(t.variableName))], color: c.cyan },
  { tag: t.definition(t.variableName), color: c.text },
  { tag: [t.propertyName, t.function(t.propertyName)], color: c.blue },
  { tag: [t.typeName, t.className], color: c.yellow },
  { tag: [t.operator, t.punctuation, t.bracket, t.separator], color: c.muted },
  { tag: t.invalid, color: c.danger },
]);

export const darkTheme: Extension = [editorTheme, syntaxHighlighting(highlight)];
