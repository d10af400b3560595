// How a variant's values reach the statement: exact forms of nice numbers, placeholders inside and outside
// formulas, the expected answer of each answer type, and KaTeX errors made visible to the lesson tests.
import { describe, expect, it } from 'vitest';
import {
  answerMarkdown,
  fillTemplate,
  numberTex,
  optionMarkdown,
  orderItemTex,
  placeholders,
  valueMarkdown,
} from '../../web/exercises/values.js';
import { renderMarkdown } from '../../web/content/markdown.js';

describe('numbers in statements', () => {
  it('writes the entries of nice rotations exactly', () => {
    expect(numberTex(0.866025403784, 'en')).toBe('\\tfrac{\\sqrt{3}}{2}');
    expect(numberTex(-0.5, 'en')).toBe('-\\tfrac{1}{2}');
    expect(numberTex(0.433012701892, 'en')).toBe('\\tfrac{\\sqrt{3}}{4}');
    expect(numberTex(-0.75, 'fr')).toBe('-\\tfrac{3}{4}');
    expect(numberTex(0.707106781187, 'en')).toBe('\\tfrac{\\sqrt{2}}{2}');
    expect(numberTex(0.612372435696, 'en')).toBe('\\tfrac{\\sqrt{6}}{4}');
    expect(numberTex(1, 'en')).toBe('1');
    expect(numberTex(-3, 'en')).toBe('-3');
    expect(numberTex(0, 'en')).toBe('0');
    // the expected answers come rounded to 6 digits
    expect(numberTex(0.866025, 'en')).toBe('\\tfrac{\\sqrt{3}}{2}');
  });

  it('falls back to a short decimal, with a comma in French', () => {
    expect(numberTex(0.965925826289, 'en')).toBe('0.966');
    expect(numberTex(0.965925826289, 'fr')).toBe('0{,}966');
    expect(numberTex(-0.3, 'en')).toBe('-0.3');
  });
});

describe('placeholders', () => {
  const values = {
    R: { type: 'matrix', value: [1, 0, 0, 0, 0, -1, 0, 1, 0] },
    p: { type: 'vector', value: [1, -2, 3] },
    from: { type: 'text', value: '1' },
    kind: { type: 'text', value: 'intrinsic' },
    axis0: { type: 'text', value: 'i_0' },
    euler: { type: 'euler', sequence: 'ZYX', kind: 'extrinsic', value: [30, -45, 90], unit: 'deg' },
    q: { type: 'quaternion', value: [0.5, 0.5, -0.5, 0.5] },
    angle: { type: 'number', value: 60, unit: 'deg' },
  };

  it('become bare TeX inside a formula and carry their own $…$ outside', () => {
    expect(fillTemplate('$p^{ {{from}} } = {{p}}$', values, 'en')).toBe(
      '$p^{ 1 } = {\\def\\arraystretch{1.15}\\begin{pmatrix}1 \\\\ -2 \\\\ 3\\end{pmatrix}}$',
    );
    expect(fillTemplate('Frame {{from}}, axis {{axis0}}.', values, 'en')).toBe('Frame $1$, axis $i_0$.');
    expect(fillTemplate('$R = {{R}}$', values, 'en')).toMatch(
      /^\$R = \{\\def\\arraystretch\{1.15\}\\begin\{bmatrix\}1 & 0 & 0 \\\\ 0 & 0 & -1/,
    );
    expect(fillTemplate('$$R = {{R}}$$ then {{p}}', values, 'en')).toMatch(
      /\$\$ then \$\{\\def\\arraystretch\{1.15\}\\begin\{pmatrix\}/,
    );
  });

  it('translate the Euler kinds and show a triple with its sequence and kind', () => {
    expect(fillTemplate('{{kind}}', values, 'fr')).toBe('intrinsèque');
    expect(valueMarkdown(values.euler, 'en')).toBe(
      'ZYX extrinsic, $(\\varphi,\\ \\theta,\\ \\psi) = (30^\\circ,\\ -45^\\circ,\\ 90^\\circ)$',
    );
    expect(valueMarkdown(values.angle, 'en')).toBe('$60^\\circ$');
    expect(valueMarkdown(values.q, 'en')).toBe(
      '$\\left[\\,\\tfrac{1}{2},\\ \\tfrac{1}{2},\\ -\\tfrac{1}{2},\\ \\tfrac{1}{2}\\,\\right]$',
    );
  });

  it('leave unknown names and escaped dollars alone', () => {
    expect(fillTemplate('{{nope}} costs \\$5 {{from}}', values, 'en')).toBe('{{nope}} costs \\$5 $1$');
    expect(placeholders('a {{R}} b {{ p }} c')).toEqual(['R', 'p']);
  });
});

describe('expected answers in solutions', () => {
  it('renders every answer type', () => {
    expect(answerMarkdown({ type: 'number', unit: 'deg' }, { fields: ['30'] }, 'en')).toBe('$30^\\circ$');
    expect(
      answerMarkdown({ type: 'axis-angle', unit: 'deg' }, { fields: ['0.5', '0', '-0.5', '120'] }, 'en'),
    ).toBe(
      '$\\theta = 120^\\circ,\\ \\mathbf{u} = {\\def\\arraystretch{1.15}\\begin{pmatrix}\\dfrac{1}{2} \\\\[0.6em] 0 \\\\[0.6em] -\\dfrac{1}{2}\\end{pmatrix}}$',
    );
    expect(
      answerMarkdown({ type: 'principal-rotation', unit: 'deg' }, { choice: 'z', fields: ['-45'] }, 'en'),
    ).toBe('$R_{z}(-45^\\circ)$');
    expect(
      answerMarkdown(
        { type: 'euler', kind: 'extrinsic', chooseSequence: true },
        { choice: 'ZXY', fields: ['120', '0', '90'] },
        'fr',
      ),
    ).toBe('ZXY extrinsèque, $(\\varphi,\\ \\theta,\\ \\psi) = (120^\\circ,\\ 0^\\circ,\\ 90^\\circ)$');
    const reflection = {
      reflection: { fr: 'pas une rotation : une réflexion', en: 'not a rotation: a reflection' },
    };
    expect(answerMarkdown({ type: 'choice' }, { choice: 'reflection' }, 'en', reflection)).toMatch(
      /^\*\*not a rotation: a reflection/,
    );
    expect(answerMarkdown({ type: 'order' }, { order: ['Y:phi', 'X:theta', 'Z:psi'] }, 'en')).toBe(
      '$R_{Y}(\\varphi)\\,R_{X}(\\theta)\\,R_{Z}(\\psi)$',
    );
    expect(answerMarkdown({ type: 'quaternion' }, { fields: ['0.866025', '0', '-0.3', '-0.4'] }, 'en')).toBe(
      '$\\left[\\,\\tfrac{\\sqrt{3}}{2},\\ 0,\\ -0.3,\\ -0.4\\,\\right]$',
    );
  });

  it('labels options in the reader’s words', () => {
    const words = { sum: { fr: 'seule la somme compte', en: 'only the sum matters' } };
    expect(optionMarkdown('sum', 'fr', words)).toBe('seule la somme compte');
    expect(optionMarkdown('sum', 'en', words)).toBe('only the sum matters');
    // without the exercise's words an option reads as itself: no kind's words live in shared code
    expect(optionMarkdown('sum', 'en')).toBe('sum');
    expect(optionMarkdown('x', 'en')).toBe('$x$');
    expect(optionMarkdown('ZYZ', 'en')).toBe('ZYZ');
    expect(orderItemTex('Z:phi')).toBe('R_{Z}(\\varphi)');
  });
});

it('a broken formula shows up as katex-error (what the lesson tests look for)', () => {
  expect(renderMarkdown('$\\notACommand{$', 'en')).toMatch(/katex-error/);
  expect(renderMarkdown('$\\tfrac{\\sqrt{3}}{2}$', 'en')).not.toMatch(/katex-error/);
});
