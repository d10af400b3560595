import { describe, expect, it } from 'vitest';
import { mkdtempSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import katex from 'katex';
import {
  formulaCharacters,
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

describe('unicode-range', () => {
  it('merges consecutive code points and sorts them', () => {
    expect(unicodeRange(['c', 'a', 'b', 'θ', 'x', 'a'])).toBe('U+61-63, U+78, U+3B8');
  });
});

describe('the subsets', () => {
  it('give each KaTeX font a smaller file, and a rule with its family, style and weight and the kept range', async () => {
    const out = mkdtempSync(join(tmpdir(), 'm3d-katex-'));
    const html = katex.renderToString(
      '{}^0R_1 = \\begin{pmatrix} \\cos\\theta & -\\sin\\theta \\end{pmatrix} \\in SO(3)',
    );
    const { fonts } = await writeKatexSubsets([html], out);
    const faces = katexFontFaces();
    expect(fonts).toBe(faces.length);
    expect(faces.length).toBeGreaterThan(15);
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
    // every rule carries the range, which holds the formula's own characters (θ is U+3B8, ∈ is U+2208)
    const ranges = [...css.matchAll(/unicode-range:([^}]+)\}/g)].map((m) => m[1]);
    expect(ranges).toHaveLength(faces.length);
    expect(ranges[0]).toContain('U+2208');
    expect(ranges[0]).toContain('U+3B1-3C9');
    // the same subsets again: nothing rewritten (a build running meanwhile never sees a file missing)
    const stamp = (file) => statSync(join(out, file)).mtimeMs;
    const before = stamp('katex-subsets.css');
    await new Promise((r) => setTimeout(r, 20));
    await writeKatexSubsets([html], out);
    expect(stamp('katex-subsets.css')).toBe(before);
  }, 30_000);
});
