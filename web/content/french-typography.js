/**
 * French typography, applied where French text is rendered (the lessons' prose at build time, the exercises'
 * statements and feedback as they are written, the interface strings as they are looked up), so no author has to
 * type the invisible characters by hand:
 * - a narrow no-break space (U+202F) before ; : ! ? and inside « », so the sign never wraps onto a line of its own;
 * - a curly apostrophe (’) between two letters: l'axe → l’axe.
 *
 * Maths ($…$, $$…$$, \(…\)), code (`…`), placeholders ({name}, {{name}}) and addresses (https://…, www.…, e-mail)
 * are left exactly as they are: a prime in $y'$ is not an apostrophe, and `a ? b : c` is C++. Running the rules
 * twice changes nothing (the tests check it). The rules live here and nowhere else.
 */

export const NNBSP = '\u202f';

/**
 * What the rules never touch, in the order tried: display then inline maths, LaTeX-style maths, inline code,
 * placeholders, addresses. A lone `$` (a price, a typo) protects nothing.
 */
const PROTECTED =
  /(\$\$[\s\S]*?\$\$|\$[^$\n]+?\$|\\\([\s\S]*?\\\)|`[^`\n]*`|\{\{[^}\n]*\}\}|\{[A-Za-z][\w.]*\}|\b(?:https?|ftp|file):\/\/[^\s<>"«»]*|\bwww\.[^\s<>"«»]+|[\w.+-]+@[\w-]+(?:\.[\w-]+)+)/u;

/** Any space a writer may have put before a sign or inside guillemets: plain, no-break, narrow, thin. */
const SPACES = '[ \\u00a0\\u202f\\u2009]';

/**
 * The rules on text that holds nothing protected.
 * @param {string} text
 */
function applyRules(text) {
  return (
    text
      // l'axe, aujourd'hui: a straight apostrophe between letters is an apostrophe
      .replace(/(?<=\p{L})'(?=\p{L})/gu, '’')
      // a space already there before ; : ! ? becomes the narrow no-break one
      .replace(new RegExp(`${SPACES}+([;:!?])`, 'gu'), `${NNBSP}$1`)
      // none there: only after a word or a closing sign, and only when the sign ends the word or opens ?! (so
      // 10:30 and a::b stay as they are)
      .replace(/(?<=[\p{L}\p{N})\]»’%°])([;:!?])(?=[\s)\]»!?]|$)/gu, `${NNBSP}$1`)
      // inside « »
      .replace(new RegExp(`«${SPACES}*`, 'gu'), `«${NNBSP}`)
      .replace(new RegExp(`${SPACES}*»`, 'gu'), `${NNBSP}»`)
  );
}

/**
 * French text with its typography: narrow no-break spaces before ; : ! ? and inside « », curly apostrophes.
 * Maths, code, placeholders and addresses are kept as they are.
 * @param {string} text
 * @returns {string}
 */
export function frenchTypography(text) {
  if (typeof text !== 'string' || text === '') return text;
  return text
    .split(PROTECTED)
    .map((part, i) => (i % 2 === 1 ? part : applyRules(part)))
    .join('');
}

/**
 * `text` in `lang`'s typography: French gets the rules above, English is returned as it is.
 * @param {string} text
 * @param {string} lang
 */
export function typeset(text, lang) {
  return lang === 'fr' ? frenchTypography(text) : text;
}

/**
 * markdown-it plugin: French typography on the text of a rendered document, token by token. Maths, inline code,
 * code blocks and raw HTML are tokens of their own and are never seen; a link's visible text is left alone when it
 * is the address itself (linkify). Text split across tokens (`**mot**!`) keeps what the writer typed.
 * @param {import('markdown-it')} md
 */
export function frenchTypographyPlugin(md) {
  md.core.ruler.push('french_typography', (state) => {
    for (const block of state.tokens) {
      if (block.type !== 'inline' || !block.children) continue;
      let autolink = false;
      for (const token of block.children) {
        if (token.type === 'link_open') autolink = token.markup === 'linkify' || token.markup === 'autolink';
        else if (token.type === 'link_close') autolink = false;
        else if (token.type === 'text' && !autolink) token.content = frenchTypography(token.content);
      }
      block.children = keepSignsWithFormulas(block.children, state.Token);
    }
  });
}

/** A formula and the sign after it (a narrow space and ; : ! ? or »). */
const SIGN_AFTER_FORMULA = new RegExp(`^${NNBSP}[;:!?»]+`);
/** Longer formulas may need their own line breaks (KaTeX breaks after = and +): they are left free. */
const SHORT_FORMULA = 24;

/**
 * A formula is a box the line may break after, whatever follows (a word joiner does not hold in Chromium):
 * `$x$ : la` could put ": la" at the start of the next line. A short formula and its sign go in one span that
 * does not break (class "nobr", web/styles/base.css).
 * @param {object[]} children an inline token's children
 * @param {new (type: string, tag: string, nesting: number) => object} Token
 */
function keepSignsWithFormulas(children, Token) {
  const out = [];
  for (let i = 0; i < children.length; i++) {
    const token = children[i];
    const next = children[i + 1];
    const sign =
      token.type === 'math_inline' &&
      token.content.length <= SHORT_FORMULA &&
      next?.type === 'text' &&
      next.content.match(SIGN_AFTER_FORMULA);
    if (!sign) {
      out.push(token);
      continue;
    }
    const html = (content) => Object.assign(new Token('html_inline', '', 0), { content });
    const signText = Object.assign(new Token('text', '', 0), { content: sign[0] });
    next.content = next.content.slice(sign[0].length);
    out.push(html('<span class="nobr">'), token, signText, html('</span>'));
  }
  return out;
}
