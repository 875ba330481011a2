// A lab's instructions: Markdown, with math between dollar signs typeset by KaTeX
// ($x$ in a line, $$...$$ on lines of its own) and figures that name files of the
// lab's figures/ folder. The texts are the labs' own, so the HTML is trusted.
import 'katex/dist/katex.min.css';
import katex from 'katex';
import { Marked, type TokenizerAndRendererExtension } from 'marked';

const tex = (text: string, displayMode: boolean) =>
  katex.renderToString(text, { displayMode, throwOnError: false, output: 'htmlAndMathml' });

const blockMath: TokenizerAndRendererExtension = {
  name: 'blockMath',
  level: 'block',
  start: (src) => src.indexOf('$$'),
  tokenizer(src) {
    const m = /^\$\$([\s\S]+?)\$\$[ \t]*(?:\n|$)/.exec(src);
    return m ? { type: 'blockMath', raw: m[0], text: m[1].trim() } : undefined;
  },
  renderer: (token) => `<div class="math">${tex(token.text, true)}</div>`,
};

const inlineMath: TokenizerAndRendererExtension = {
  name: 'inlineMath',
  level: 'inline',
  start: (src) => src.indexOf('$'),
  tokenizer(src) {
    const m = /^\$(?!\$)((?:\\\$|[^$\n])+?)\$/.exec(src);
    return m ? { type: 'inlineMath', raw: m[0], text: m[1] } : undefined;
  },
  renderer: (token) => tex(token.text, false),
};

/** The HTML of a lab's text; `figure(name)` is the URL of figures/<name>. */
export function renderInstructions(markdown: string, figure: (name: string) => string | undefined): string {
  const marked = new Marked({ extensions: [blockMath, inlineMath] });
  marked.use({
    walkTokens(token) {
      if (token.type === 'image' && token.href.startsWith('figures/'))
        token.href = figure(token.href.slice('figures/'.length)) ?? token.href;
    },
  });
  return marked.parse(markdown, { async: false });
}
