import { describe, expect, it } from 'vitest';
import { mkdtempSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import katex from 'katex';
import {
  faceKey,
  formulaCharacters,
  formulaCharactersByFace,
  katexFontFaces,
  unicodeRange,
  writeKatexSubsets,
} from '../../web/content/katex-font-subsets.js';

const katexFonts = join(dirname(createRequire(import.meta.url).resolve('katex/dist/katex.min.css')), 'fonts');

describe('the characters KaTeX draws', () => {
  it('are those of the drawn part of each formula, not its MathML, nor the text around it', () => {
    const html = `<p>Texte Ω ${katex.renderToString('\\theta \\leq \\mathbb{R}')} puis ζ.</p>`;
    const chars = formulaCharacters(html);
    for (const c of ['θ', '≤', 'R']) expect(chars.has(c), c).toBe(true);
    // ζ and Ω stand outside the formula; "\" and "{" are only in its TeX annotation
    for (const c of ['ζ', 'Ω', '\\', '{', 'T']) expect(chars.has(c), c).toBe(false);
  });

  it('decodes HTML entities', () => {
    expect([...formulaCharacters(katex.renderToString('a < b \\& c'))].sort()).toEqual(
      expect.arrayContaining(['<', '&']),
    );
  });
});

describe('the face that draws each character', () => {
  it('follows KaTeX’s classes: italic letters in KaTeX_Math, bold in bold Main, ℝ in AMS, the rest in Main', () => {
    const byFace = formulaCharactersByFace(katex.renderToString('\\mathbf{u} \\in \\mathbb{R}^3 + x'));
    const of = (key) => [...(byFace.get(key) ?? [])].sort().join('');
    expect(of('KaTeX_Main|normal|700')).toBe('u');
    expect(of('KaTeX_AMS|normal|400')).toBe('R');
    expect(of('KaTeX_Math|italic|400')).toBe('x');
    expect(of('KaTeX_Main|normal|400')).toContain('∈');
    expect(of('KaTeX_Main|normal|400')).toContain('3');
  });

  it('gives a sized delimiter’s characters to its size font', () => {
    const byFace = formulaCharactersByFace(
      katex.renderToString('\\left(\\frac{a}{b}\\right)', { displayMode: true }),
    );
    expect([...(byFace.get('KaTeX_Size2|normal|400') ?? [])].sort().join('')).toBe('()');
  });
});

describe('unicode-range', () => {
  it('merges consecutive code points and sorts them', () => {
    expect(unicodeRange(['c', 'a', 'b', 'θ', 'x', 'a'])).toBe('U+61-63, U+78, U+3B8');
  });
});

describe('the subsets', () => {
  it('give each KaTeX font that draws something a smaller file, and a rule with its family, style, weight and range', async () => {
    const out = mkdtempSync(join(tmpdir(), 'm3d-katex-'));
    const html = katex.renderToString(
      '{}^0R_1 = \\begin{pmatrix} \\cos\\theta & -\\sin\\theta \\end{pmatrix} \\in SO(3) \\subset \\mathbb{R}^{3 \\times 3}',
    );
    const { fonts } = await writeKatexSubsets([html], out);
    // the faces this formula uses, and the widgets' captions' three (Main, Math italic, bold Main)
    const used = new Set([...formulaCharactersByFace(html).keys(), 'KaTeX_Main|normal|700']);
    const faces = katexFontFaces().filter((face) => used.has(faceKey(face)));
    expect(katexFontFaces().length).toBeGreaterThan(15);
    expect(fonts).toBe(faces.length);
    expect(faces.map(faceKey)).toEqual(
      expect.arrayContaining([
        'KaTeX_AMS|normal|400',
        'KaTeX_Main|normal|400',
        'KaTeX_Main|normal|700',
        'KaTeX_Math|italic|400',
      ]),
    );
    // a face that draws nothing here gets no subset (Fraktur, Script, Typewriter…)
    expect(faces.length).toBeLessThan(8);
    const css = readFileSync(join(out, 'katex-subsets.css'), 'utf8');
    for (const face of faces) {
      const full = statSync(join(katexFonts, face.file)).size;
      const subset = statSync(join(out, 'fonts', face.file)).size;
      expect(subset, face.file).toBeLessThan(full);
      expect(css).toContain(
        `font-family:${face.family};font-style:${face.style};font-weight:${face.weight};src:url(./fonts/${face.file})`,
      );
    }
    expect(readdirSync(join(out, 'fonts')).sort()).toEqual(faces.map((f) => f.file).sort());
    // each rule carries its face's range: ∈ (U+2208) drawn by Main, ℝ's R (U+52) alone in AMS, and the captions'
    // lowercase Greek (U+3B1-3C9) kept in Math italic
    const rangeOf = (family, style, weight) =>
      css.match(
        new RegExp(
          `font-family:${family};font-style:${style};font-weight:${weight};[^}]*unicode-range:([^}]+)\\}`,
        ),
      )[1];
    expect(rangeOf('KaTeX_Main', 'normal', '400')).toContain('U+2208');
    expect(rangeOf('KaTeX_AMS', 'normal', '400')).toBe('U+52');
    expect(rangeOf('KaTeX_Math', 'italic', '400')).toContain('U+3B1-3C9');
    // the same subsets again: nothing rewritten (a build running meanwhile never sees a file missing)
    const stamp = (file) => statSync(join(out, file)).mtimeMs;
    const before = stamp('katex-subsets.css');
    await new Promise((r) => setTimeout(r, 20));
    await writeKatexSubsets([html], out);
    expect(stamp('katex-subsets.css')).toBe(before);
  }, 30_000);
});
