import MarkdownIt from 'markdown-it';
import texmath from 'markdown-it-texmath';
import container from 'markdown-it-container';
import katex from 'katex';
import { t } from '../i18n/i18n.js';
import { frenchTypographyPlugin, typeset } from './french-typography.js';

import { renderKatex } from './tex-katex.js';

/**
 * A TeX formula typeset by KaTeX, as the statements around it: the exercise panels' live formulas (they load KaTeX
 * with markdown-it). The widgets' captions use web/content/tex.js, which needs no KaTeX.
 * @param {string} tex
 * @param {boolean} [display]
 */
export const renderTex = (tex, display = false) => renderKatex(tex, display);

/**
 * markdown-it plugin: a trailing `{#id}` on any heading becomes its id (the lessons' step headings use it; markdown-it
 * has no attribute syntax of its own).
 */
function headingIds(md) {
  md.core.ruler.push('heading_ids', (state) => {
    const tokens = state.tokens;
    for (let i = 0; i < tokens.length - 1; i++) {
      if (tokens[i].type !== 'heading_open') continue;
      const inline = tokens[i + 1];
      const match = inline.content.match(/\s*\{#([A-Za-z0-9_-]+)\}\s*$/);
      if (!match) continue;
      tokens[i].attrSet('id', match[1]);
      inline.content = inline.content.slice(0, match.index);
      const last = inline.children?.[inline.children.length - 1];
      if (last?.type === 'text') last.content = last.content.replace(/\s*\{#[A-Za-z0-9_-]+\}\s*$/, '');
    }
  });
}

/**
 * `::: erratum [what the slide is]` … `:::` becomes a visible note. The lesson's text says what the slide reads, the
 * correct form, and why (the errata: docs/conventions.md); here it only gets its frame and label.
 * @param {MarkdownIt} md
 * @param {'fr'|'en'} lang
 */
function erratumBlocks(md, lang) {
  md.use(container, 'erratum', {
    render(tokens, idx) {
      const token = tokens[idx];
      if (token.nesting !== 1) return '</div></aside>\n';
      const what = typeset(token.info.trim().replace(/^erratum\s*/, ''), lang);
      const label = md.utils.escapeHtml(
        what ? `${t('lesson.erratum', lang)} — ${what}` : t('lesson.erratum', lang),
      );
      return `<aside class="erratum" role="note"><p class="erratum-label">${label}</p><div class="erratum-body">\n`;
    },
  });
}

const renderers = new Map();

/**
 * The Markdown renderer of the lessons: CommonMark without raw HTML, formulas in `$…$` and `$$…$$` typeset by KaTeX
 * (bundled, offline), `{#id}` headings and `::: erratum` notes; French text gets French typography
 * (web/content/french-typography.js) outside maths and code. It runs at build time for the lessons' prose
 * (web/content/prose-build.js) and in the browser only for what is written live: the exercises, whose panels load
 * with the exercise engine.
 * @param {'fr'|'en'} lang the language of the erratum label
 * @returns {MarkdownIt}
 */
export function markdownRenderer(lang) {
  if (!renderers.has(lang)) {
    const md = new MarkdownIt({ html: false, linkify: true, typographer: false });
    md.use(texmath, { engine: katex, delimiters: 'dollars', katexOptions: { throwOnError: false } });
    md.use(headingIds);
    if (lang === 'fr') md.use(frenchTypographyPlugin);
    erratumBlocks(md, lang);
    renderers.set(lang, md);
  }
  return renderers.get(lang);
}

/**
 * @param {string} markdown
 * @param {'fr'|'en'} lang
 * @returns {string} HTML
 */
export function renderMarkdown(markdown, lang) {
  return markdownRenderer(lang).render(markdown);
}

/**
 * A heading title as inline HTML (it may hold $…$).
 * @param {string} title
 * @param {'fr'|'en'} lang
 */
export function renderInline(title, lang) {
  return markdownRenderer(lang).renderInline(title);
}
