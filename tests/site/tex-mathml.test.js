import { describe, expect, it } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';
import { texToMathml, UnsupportedTex } from '../../web/content/tex-mathml.js';
import { renderTex } from '../../web/content/tex.js';
import katex from 'katex';

// The widgets' captions as MathML (web/content/tex-mathml.js). What each formula must become is written out here by
// hand, and its letters are compared with KaTeX's own MathML for the same TeX (an independent reading of it).
const inner = (tex) => texToMathml(tex).match(/<mrow>(.*)<\/mrow><annotation/)[1];
// The characters a formula shows, in order, from MathML markup (tags and the TeX annotation dropped).
const shown = (mathml) =>
  mathml
    .replace(/<annotation[^>]*>.*?<\/annotation>/g, '')
    .replace(/<[^>]+>/g, '')
    .replace(/&amp;/g, '&')
    .replace(/\s/g, '');

describe('TeX to MathML', () => {
  it('sets letters, digits and operators as MathML tokens', () => {
    expect(inner('x + 2 = y')).toBe('<mi>x</mi><mo>+</mo><mn>2</mn><mo>=</mo><mi>y</mi>');
    expect(inner('a - b')).toBe('<mi>a</mi><mo>−</mo><mi>b</mi>');
    expect(inner('3.25')).toBe('<mn>3.25</mn>');
    // the decimal comma TeX writes {,} stays inside the number
    expect(inner('30{,}5^\\circ')).toBe('<msup><mn>30,5</mn><mo>∘</mo></msup>');
  });

  it('attaches subscripts, superscripts, both and primes to the atom before them', () => {
    expect(inner('\\theta_x')).toBe('<msub><mi>θ</mi><mi>x</mi></msub>');
    expect(inner('p^{2}_{1}')).toBe(
      '<msubsup><mi>p</mi><mrow><mn>1</mn></mrow><mrow><mn>2</mn></mrow></msubsup>',
    );
    expect(inner("y''")).toBe('<msup><mi>y</mi><mo>′′</mo></msup>');
    // a prescript: the empty group carries the superscript, then R its subscript
    expect(inner('{}^{0}R_{1}')).toBe(
      '<msup><mrow></mrow><mrow><mn>0</mn></mrow></msup><msub><mi>R</mi><mrow><mn>1</mn></mrow></msub>',
    );
    expect(() => texToMathml('x_1_2')).toThrow(UnsupportedTex);
  });

  it('knows Greek letters, upright capitals, bold vectors, named functions, text and spaces', () => {
    expect(inner('\\varphi\\psi')).toBe('<mi>φ</mi><mi>ψ</mi>');
    expect(inner('\\Psi')).toBe('<mi mathvariant="normal">Ψ</mi>');
    expect(inner('\\mathbf{u}')).toBe('<mrow><mi mathvariant="normal" class="tex-bf">u</mi></mrow>');
    expect(inner('\\sin\\theta')).toBe(
      '<mi mathvariant="normal">sin</mi><mspace width="0.1667em"></mspace><mi>θ</mi>',
    );
    expect(inner('\\tan(x)')).toBe('<mi mathvariant="normal">tan</mi><mo>(</mo><mi>x</mi><mo>)</mo>');
    expect(inner('\\text{(core)}')).toBe('<mtext>(core)</mtext>');
    expect(inner('a\\,b')).toBe('<mi>a</mi><mspace width="0.1667em"></mspace><mi>b</mi>');
    expect(inner('\\frac{1}{2}')).toBe('<mfrac><mrow><mn>1</mn></mrow><mrow><mn>2</mn></mrow></mfrac>');
    expect(inner('u \\times v')).toBe('<mi>u</mi><mo>×</mo><mi>v</mi>');
  });

  it('escapes what it prints and keeps the source as an annotation', () => {
    const html = texToMathml('a < b');
    expect(html).toContain('<mo>&lt;</mo>');
    expect(html).toContain('<annotation encoding="application/x-tex">a &lt; b</annotation>');
    expect(texToMathml('x', true)).toMatch(/^<math class="tex" display="block">/);
  });

  it('refuses what it does not read, with the place', () => {
    for (const tex of ['\\begin{pmatrix}a\\end{pmatrix}', '{x', 'x}', 'a & b', '\\unknown', 'x^']) {
      expect(() => texToMathml(tex), tex).toThrow(UnsupportedTex);
    }
    expect(() => texToMathml('\\frob x')).toThrow(/\\frob at \d+ in "\\frob x"/);
  });

  it('shows the same characters as KaTeX for the same formula', () => {
    const formulas = [
      'R = R_z(\\Phi)\\,R_y(\\Theta)\\,R_x(\\Psi)',
      '{}^{1}R_{0} = {}^{0}R_{1}^{\\,T}',
      "R(\\theta', \\mathbf{u}')",
      'I + \\sin\\theta\\,U + (1 - \\cos\\theta)\\,U^2',
      'Q\\mathbf{v} = \\mathbf{u} \\times \\mathbf{v} = \\mathbf{u} \\times (I - P)\\,\\mathbf{v}',
      '\\tan(\\theta/2)\\,\\mathbf{u}',
      'q = [w, x, y, z]',
    ];
    for (const tex of formulas) {
      const fromKatex = katex.renderToString(tex, { output: 'mathml' });
      expect(shown(texToMathml(tex)), tex).toBe(shown(fromKatex).replace(/\u2061/g, ''));
    }
  });
});

describe('renderTex, the widgets’ captions', () => {
  it('gives MathML for the subset and, for anything else, the source in a placeholder that KaTeX fills', () => {
    expect(renderTex('\\theta')).toMatch(/^<math class="tex">/);
    const pending = renderTex('\\begin{pmatrix}a & b\\end{pmatrix}');
    expect(pending).toBe(
      '<span class="tex-pending" data-tex="\\begin{pmatrix}a &amp; b\\end{pmatrix}">\\begin{pmatrix}a &amp; b\\end{pmatrix}</span>',
    );
  });

  it('reads every formula the widgets and controls write as a literal, without KaTeX', () => {
    const root = fileURLToPath(new URL('../../web/', import.meta.url));
    const literals = [];
    for (const area of ['widgets', 'controls']) {
      for (const folder of readdirSync(join(root, area), { withFileTypes: true })) {
        if (!folder.isDirectory()) continue;
        for (const file of readdirSync(join(root, area, folder.name)).filter((f) => f.endsWith('.js'))) {
          const source = readFileSync(join(root, area, folder.name, file), 'utf8');
          for (const m of source.matchAll(/(?:renderTex\(|\btex: |nameTex: )'((?:[^'\\]|\\.)*)'/g))
            literals.push([`${folder.name}/${file}`, m[1].replace(/\\(.)/g, '$1')]);
        }
      }
    }
    expect(literals.length).toBeGreaterThan(30);
    for (const [file, tex] of literals) expect(() => texToMathml(tex), `${file}: ${tex}`).not.toThrow();
  });
});
