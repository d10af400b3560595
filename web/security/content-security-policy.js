/**
 * The site's Content-Security-Policy, written once: the built pages carry it in a <meta> tag (so it holds on any
 * static host), and docs/security.md gives the same policy as HTTP headers for hosts that set them, with the
 * directives a <meta> tag cannot carry (frame-ancestors). tests/e2e/csp.test.js checks every built page has it and
 * that nothing in the site violates it.
 *
 * What each directive allows, and why no more:
 * - script-src 'self' 'wasm-unsafe-eval': the site's own modules, and compiling its two WebAssembly modules; no
 *   inline script, no eval (the emscripten glue is built with -sDYNAMIC_EXECUTION=0, so embind needs no
 *   `new Function`).
 * - style-src 'self' + style-src-attr 'unsafe-inline': style sheets only from the site and no <style> element; but
 *   style attributes are allowed, because KaTeX's HTML (the lessons' formulas, rendered at build time and inserted
 *   as markup) positions every glyph with inline `style="height:…;vertical-align:…"`, and without them the formulas
 *   collapse. An attribute cannot run code, so this admits no script.
 * - connect-src 'self': the wasm and the lessons' data are fetched from the site, nothing else is.
 * - img-src 'self' data: blob:, font-src 'self': the favicon and small inlined images, the KaTeX fonts.
 * - object-src 'none', base-uri 'none', form-action 'none', default-src 'none' for everything not named.
 */
export const META_POLICY = [
  "default-src 'none'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "style-src 'self'",
  "style-src-attr 'unsafe-inline'",
  "img-src 'self' data: blob:",
  "font-src 'self'",
  "connect-src 'self'",
  "manifest-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

/** The header form: the same, plus what only a header can say (no page of the course is meant to be framed). */
export const HEADER_POLICY = `${META_POLICY}; frame-ancestors 'none'`;

/**
 * A vite plugin that puts the policy first in every built page's <head>. Build only: vite's dev server injects
 * its client and style elements inline, which the policy (rightly) refuses.
 * @returns {import('vite').Plugin}
 */
export function contentSecurityPolicyPlugin() {
  return {
    name: 'content-security-policy',
    apply: 'build',
    transformIndexHtml: () => [
      {
        tag: 'meta',
        attrs: { 'http-equiv': 'Content-Security-Policy', content: META_POLICY },
        injectTo: 'head-prepend',
      },
    ],
  };
}
