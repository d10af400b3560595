import './tex.css';
import { texToMathml, UnsupportedTex } from './tex-mathml.js';

/**
 * One TeX formula for the page, typeset in the browser: the widgets' live captions (^0R_1, θ_x, the product of
 * rotations so far), whose TeX depends on the reader's input. They come out as MathML (web/content/tex-mathml.js),
 * which the browser lays out at once, so a lesson page draws its widgets without loading KaTeX's JS (77 KB gzipped;
 * the prose arrives typeset at build time, web/content/prose-build.js). A formula outside that subset of TeX is
 * typeset by KaTeX, loaded the first time one is met: until then it shows as its source, in place.
 * The exercise panels, which load KaTeX with markdown-it anyway, use web/content/markdown.js's renderTex.
 * @param {string} tex
 * @param {boolean} [display]
 * @returns {string} HTML (an unknown command shows as red source, as KaTeX shows it; never throws)
 */
export function renderTex(tex, display = false) {
  try {
    return texToMathml(tex, display);
  } catch (error) {
    if (!(error instanceof UnsupportedTex)) throw error;
    return withKatex(String(tex), display);
  }
}

/** @type {null | ((tex: string, display: boolean) => string)} */
let katexRender = null;
let katexLoading = null;

function withKatex(tex, display) {
  if (katexRender) return katexRender(tex, display);
  katexLoading ??= import('./tex-katex.js').then(({ renderKatex }) => {
    katexRender = renderKatex;
    fillPending();
    // a caption made before KaTeX came but put in the page after this sweep: one more, at the next frame
    if (typeof requestAnimationFrame === 'function') requestAnimationFrame(fillPending);
  });
  const escaped = tex
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;');
  return `<span class="tex-pending" data-tex="${escaped}"${display ? ' data-display="true"' : ''}>${escaped}</span>`;
}

function fillPending() {
  if (typeof document === 'undefined') return;
  for (const el of document.querySelectorAll('.tex-pending')) {
    el.outerHTML = katexRender(el.dataset.tex, el.dataset.display === 'true');
  }
}

/** Resolves once KaTeX is loaded, when a formula needed it (for tests and for callers that wait). */
export const katexReady = () => katexLoading ?? Promise.resolve();
