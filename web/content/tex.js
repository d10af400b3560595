import katex from 'katex';

/**
 * One TeX formula as HTML, typeset in the browser: the widgets' live captions (^0R_1, θ_x, the product so far),
 * whose TeX depends on the reader's input. This module holds KaTeX alone, without markdown-it, so a lesson page that
 * shows widgets loads only KaTeX's JS; the lessons' prose arrives already rendered (web/content/prose-build.js).
 * @param {string} tex
 * @param {boolean} [display]
 * @returns {string} HTML (a KaTeX error shows as red source, never throws)
 */
export function renderTex(tex, display = false) {
  return katex.renderToString(tex, { throwOnError: false, displayMode: display });
}
