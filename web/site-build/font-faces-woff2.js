/**
 * A PostCSS plugin for the site's CSS: every `@font-face` keeps only its WOFF2 sources. KaTeX's CSS lists each font
 * three times (woff2, woff, ttf); every browser the site supports (it needs MathML Core and ES modules) takes the
 * first, so the other two are 0.5 KB gzipped of every page's CSS, and 40 font files in the build, for nothing
 * (issue 11, page weight). A face without a WOFF2 source is left as it is.
 * @returns {{ postcssPlugin: string, AtRule: Record<string, (rule: any) => void> }}
 */
export function fontFacesWoff2Only() {
  return {
    postcssPlugin: 'font-faces-woff2-only',
    AtRule: {
      'font-face': (rule) => {
        rule.walkDecls('src', (decl) => {
          const woff2 = woff2Sources(decl.value);
          if (woff2.length) decl.value = woff2.join(',');
        });
      },
    },
  };
}
fontFacesWoff2Only.postcss = true;

/** The sources of a `src` value (commas inside url(…) or format(…) do not split) that say format("woff2"). */
export function woff2Sources(value) {
  return value
    .split(/,(?![^(]*\))/)
    .map((s) => s.trim())
    .filter((s) => /format\(\s*['"]woff2['"]\s*\)/.test(s));
}
