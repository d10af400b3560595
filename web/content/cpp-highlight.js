import { escapeHtml } from '../lib/html.js';

/**
 * A small C++ highlighter for the code views (comments, strings, preprocessor lines, keywords, numbers, GLM names):
 * enough to read the lecture's GLM snippets, not a parser.
 */

const KEYWORDS = new Set(
  (
    'auto bool break case char class const constexpr continue default delete do double else enum explicit false ' +
    'float for if inline int long namespace new nullptr operator private protected public return short signed ' +
    'sizeof static struct switch template this true typedef typename unsigned using void while std'
  ).split(' '),
);
const TOKEN =
  /(\/\/[^\n]*|\/\*[\s\S]*?\*\/)|("(?:\\.|[^"\\\n])*"|'(?:\\.|[^'\\\n])*')|(^[ \t]*#[^\n]*)|(\b\d+\.?\d*(?:e[+-]?\d+)?f?\b|\.\d+f?\b)|([A-Za-z_]\w*)/gm;

/**
 * @param {string} source C++ code
 * @returns {string} HTML, with <span class="tok-…"> around tokens
 */
export function highlightCpp(source) {
  let html = '';
  let last = 0;
  for (const match of source.matchAll(TOKEN)) {
    html += escapeHtml(source.slice(last, match.index));
    const [text, comment, string, preprocessor, number, word] = match;
    const kind = comment
      ? 'comment'
      : string
        ? 'string'
        : preprocessor
          ? 'preprocessor'
          : number
            ? 'number'
            : KEYWORDS.has(word)
              ? 'keyword'
              : word.startsWith('glm') || /^(vec|mat|quat|dvec|dmat|dquat)\d?(x\d)?$/.test(word)
                ? 'type'
                : null;
    html += kind ? `<span class="tok-${kind}">${escapeHtml(text)}</span>` : escapeHtml(text);
    last = match.index + text.length;
  }
  return html + escapeHtml(source.slice(last));
}
