import katex from 'katex';

/**
 * KaTeX, for the rare live formula that web/content/tex-mathml.js does not read: a module apart, so that KaTeX's JS
 * is fetched only when such a formula is met (web/content/tex.js).
 * @param {string} tex
 * @param {boolean} [display]
 * @returns {string} HTML (an error shows as red source, never throws)
 */
export function renderKatex(tex, display = false) {
  return katex.renderToString(tex, { throwOnError: false, displayMode: display });
}
