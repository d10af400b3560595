import { existsSync, mkdirSync, readFileSync, readdirSync, renameSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import subsetFont from 'subset-font';

/**
 * KaTeX's fonts cut down to the characters the course's formulas use, at build time (issue 11, page weight).
 *
 * KaTeX's CSS declares one @font-face per font (KaTeX_Main, KaTeX_Math, KaTeX_AMS, …), each a whole font of
 * 5–28 KB gzipped, and a lesson page's formulas pull in five or six of them for a few dozen characters. This adds,
 * after KaTeX's own rules, a second @font-face for each font, same family, weight and style, pointing at a subset
 * and limited by `unicode-range` to the characters kept. A browser looks a character up in the faces of a family
 * from the last declared to the first (CSS Fonts 4, §4.5): a character of the course's formulas comes from the small
 * subset, and any other one — a formula a reader types, a widget's caption — falls back to KaTeX's full font, which
 * loads then as before. Nothing can render differently: the subset holds the full font's own glyphs.
 *
 * Written to web/styles/gen/ (not in git, like web/core/gen/): katex-subsets.css and its fonts, which
 * web/styles/site.css imports after KaTeX's CSS.
 */

const require = createRequire(import.meta.url);
const katexDist = dirname(require.resolve('katex/dist/katex.min.css'));
export const SUBSETS_DIR = fileURLToPath(new URL('../styles/gen/', import.meta.url));

const LATIN = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz';
const GREEK_LOWER = Array.from({ length: 0x3c9 - 0x3b1 + 1 }, (_, i) => String.fromCodePoint(0x3b1 + i)).join(
  '',
);
/**
 * Always kept beside what the prose uses, in the three faces the widgets' live captions are set in (MathML made by
 * web/content/tex-mathml.js, styled by tex.css), each with what the captions draw in it, so that a widget's first draw
 * does not fetch a full font: italic letters (θ_x, v_1, ψ) in KaTeX_Math; digits, operators, upright names (sin,
 * \text, lowercase) and capital Greek (Φ, Θ, Ψ) in KaTeX_Main; bold vectors (**u**, **v**) in bold KaTeX_Main.
 */
const CAPTION_CHARACTERS = {
  'KaTeX_Math|italic|400': LATIN + GREEK_LOWER,
  'KaTeX_Main|normal|400': '0123456789()[]+−=,./:;′″∘°×⋅abcdefghijklmnopqrstuvwxyzΓΔΘΛΞΠΣΥΦΨΩ',
  'KaTeX_Main|normal|700': 'abcdefghijklmnopqrstuvwxyz',
};

/**
 * What KaTeX's CSS (katex.min.css) says of the font of a span, by its classes: each rule a list of classes the span
 * must all have, and the family, style or weight it sets (the rest is inherited from the span around it).
 */
const FONT_RULES = [
  [['textbf'], { weight: '700' }],
  [['textit'], { style: 'italic' }],
  [['textrm'], { family: 'KaTeX_Main' }],
  [['textsf'], { family: 'KaTeX_SansSerif' }],
  [['texttt'], { family: 'KaTeX_Typewriter' }],
  [['mathnormal'], { family: 'KaTeX_Math', style: 'italic' }],
  [['mathit'], { family: 'KaTeX_Main', style: 'italic' }],
  [['mathrm'], { family: 'KaTeX_Main', style: 'normal' }],
  [['mathbf'], { family: 'KaTeX_Main', weight: '700' }],
  [['boldsymbol'], { family: 'KaTeX_Math', style: 'italic', weight: '700' }],
  [['amsrm'], { family: 'KaTeX_AMS' }],
  [['mathbb'], { family: 'KaTeX_AMS' }],
  [['textbb'], { family: 'KaTeX_AMS' }],
  [['mathcal'], { family: 'KaTeX_Caligraphic' }],
  [['mathfrak'], { family: 'KaTeX_Fraktur' }],
  [['textfrak'], { family: 'KaTeX_Fraktur' }],
  [['mathboldfrak'], { family: 'KaTeX_Fraktur', weight: '700' }],
  [['mathtt'], { family: 'KaTeX_Typewriter' }],
  [['mathscr'], { family: 'KaTeX_Script' }],
  [['textscr'], { family: 'KaTeX_Script' }],
  [['mathsf'], { family: 'KaTeX_SansSerif' }],
  [['mathboldsf'], { family: 'KaTeX_SansSerif', weight: '700' }],
  [['mathitsf'], { family: 'KaTeX_SansSerif', style: 'italic' }],
  [['mathsfit'], { family: 'KaTeX_SansSerif', style: 'italic' }],
  [['mainrm'], { family: 'KaTeX_Main', style: 'normal' }],
  [['delimsizing', 'size1'], { family: 'KaTeX_Size1' }],
  [['delimsizing', 'size2'], { family: 'KaTeX_Size2' }],
  [['delimsizing', 'size3'], { family: 'KaTeX_Size3' }],
  [['delimsizing', 'size4'], { family: 'KaTeX_Size4' }],
  [['op-symbol', 'small-op'], { family: 'KaTeX_Size1' }],
  [['op-symbol', 'large-op'], { family: 'KaTeX_Size2' }],
];
// `.delim-size1 > span`: the spans inside such a span (the pieces of a tall delimiter)
const CHILD_FONT_RULES = [
  ['delim-size1', 'KaTeX_Size1'],
  ['delim-size4', 'KaTeX_Size4'],
];

/** A face as `family|style|weight`, the family unquoted: KaTeX_Main|normal|400. */
export const faceKey = ({ family, style, weight }) => `${family.replace(/"/g, '')}|${style}|${weight}`;

const ENTITIES = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'", nbsp: '\u00a0' };

/**
 * The characters KaTeX typesets in some HTML: the text of every `katex-html` part (what is drawn with KaTeX's
 * fonts; the MathML beside it is for screen readers and uses none of them).
 * @param {string} html
 * @returns {Set<string>}
 */
export function formulaCharacters(html) {
  const chars = new Set();
  for (const set of formulaCharactersByFace(html).values()) for (const c of set) chars.add(c);
  return chars;
}

/**
 * The characters KaTeX typesets in some HTML, by the face that draws them (faceKey), as KaTeX's CSS picks it.
 * @param {string} html
 * @returns {Map<string, Set<string>>}
 */
export function formulaCharactersByFace(html) {
  const byFace = new Map();
  const add = (face, text) => {
    if (!text) return;
    const decoded = text.replace(/&(#x[0-9a-f]+|#[0-9]+|[a-z]+);/gi, (whole, name) => {
      if (name[0] !== '#') return ENTITIES[name] ?? whole;
      const hex = name[1] === 'x' || name[1] === 'X';
      return String.fromCodePoint(parseInt(name.slice(hex ? 2 : 1), hex ? 16 : 10));
    });
    const key = faceKey(face);
    if (!byFace.has(key)) byFace.set(key, new Set());
    for (const char of decoded) byFace.get(key).add(char);
  };
  const tag = /<(\/?)span\b([^>]*)>|<[^>]*>/g;
  let from = 0;
  for (;;) {
    const start = html.indexOf('<span class="katex-html"', from);
    if (start < 0) break;
    // Up to the </span> that closes this part: a stack of the open spans' faces (and what their children get).
    tag.lastIndex = start;
    const stack = [];
    let last = start;
    let face = { family: 'KaTeX_Main', style: 'normal', weight: '400' };
    let childFamily = null;
    for (let m = tag.exec(html); m; m = tag.exec(html)) {
      add(face, html.slice(last, m.index));
      last = tag.lastIndex;
      if (m[0].startsWith('<span')) {
        stack.push({ face, childFamily });
        const classes = new Set((/class="([^"]*)"/.exec(m[2] ?? '')?.[1] ?? '').split(/\s+/));
        face = { ...face, ...(childFamily ? { family: childFamily } : {}) };
        for (const [needed, sets] of FONT_RULES)
          if (needed.every((c) => classes.has(c))) face = { ...face, ...sets };
        childFamily = CHILD_FONT_RULES.find(([c]) => classes.has(c))?.[1] ?? null;
      } else if (m[1] === '/') {
        ({ face, childFamily } = stack.pop());
        if (stack.length === 0) break;
      }
    }
    from = last;
  }
  return byFace;
}

/**
 * @param {Iterable<string>} chars
 * @returns {string} a CSS unicode-range, consecutive code points merged (U+41-5A, U+3B8)
 */
export function unicodeRange(chars) {
  const points = [...new Set([...chars].map((c) => c.codePointAt(0)))].sort((a, b) => a - b);
  const ranges = [];
  for (const p of points) {
    const last = ranges[ranges.length - 1];
    if (last && p === last[1] + 1) last[1] = p;
    else ranges.push([p, p]);
  }
  const hex = (n) => n.toString(16).toUpperCase();
  return ranges.map(([a, b]) => (a === b ? `U+${hex(a)}` : `U+${hex(a)}-${hex(b)}`)).join(', ');
}

/** @returns {{ family: string, style: string, weight: string, file: string }[]} KaTeX's own @font-face rules */
export function katexFontFaces() {
  const css = readFileSync(join(katexDist, 'katex.min.css'), 'utf8');
  return [...css.matchAll(/@font-face\{([^}]*)\}/g)].map(([, body]) => {
    const get = (name) => body.match(new RegExp(`${name}:([^;]+)`))[1].trim();
    return {
      family: get('font-family'),
      style: get('font-style'),
      weight: get('font-weight'),
      file: body.match(/url\(fonts\/([^)]+\.woff2)\)/)[1],
    };
  });
}

/**
 * Writes the subsets and their CSS.
 * @param {string[]} htmls every page's rendered prose
 * @param {string} [outDir]
 * @returns {Promise<{ chars: number, fonts: number }>} chars: summed over the faces kept
 */
export async function writeKatexSubsets(htmls, outDir = SUBSETS_DIR) {
  const byFace = new Map(Object.entries(CAPTION_CHARACTERS).map(([key, chars]) => [key, new Set(chars)]));
  for (const html of htmls) {
    for (const [key, chars] of formulaCharactersByFace(html)) {
      if (!byFace.has(key)) byFace.set(key, new Set());
      for (const c of chars) byFace.get(key).add(c);
    }
  }
  mkdirSync(join(outDir, 'fonts'), { recursive: true });
  const rules = [];
  const files = [];
  let kept = 0;
  for (const face of katexFontFaces()) {
    // Each face is cut to what it draws: a face that draws nothing of the course gets no subset (its full font
    // stays the fallback, fetched only if a formula ever needs it).
    const chars = byFace.get(faceKey(face));
    if (!chars || chars.size === 0) continue;
    kept += chars.size;
    const range = unicodeRange(chars);
    const subset = await subsetFont(readFileSync(join(katexDist, 'fonts', face.file)), [...chars].join(''), {
      targetFormat: 'woff2',
    });
    writeIfChanged(join(outDir, 'fonts', face.file), subset);
    files.push(face.file);
    rules.push(
      `@font-face{font-display:block;font-family:${face.family};font-style:${face.style};` +
        `font-weight:${face.weight};src:url(./fonts/${face.file}) format("woff2");unicode-range:${range}}`,
    );
  }
  for (const stale of readdirSync(join(outDir, 'fonts'))) {
    if (!files.includes(stale)) rmSync(join(outDir, 'fonts', stale));
  }
  writeIfChanged(
    join(outDir, 'katex-subsets.css'),
    `/* Generated by web/content/katex-font-subsets.js: KaTeX's fonts cut to the course's formulas. */\n${rules.join('\n')}\n`,
  );
  return { chars: kept, fonts: rules.length };
}

/**
 * Writes only what differs: a build that finds the same subsets leaves the files alone (a dev server or a second
 * build running meanwhile never sees them missing or half written).
 */
function writeIfChanged(path, bytes) {
  const data = Buffer.from(bytes);
  if (existsSync(path) && readFileSync(path).equals(data)) return;
  writeFileSync(`${path}.tmp`, data);
  renameSync(`${path}.tmp`, path);
}
