import { t } from '../i18n/i18n.js';

/**
 * The variant's values as the statement shows them. A statement is Markdown with KaTeX; `{{name}}` is replaced by
 * the value `name` rendered by its type (docs/exercises.md). A placeholder inside a formula (`$p^1 = {{p}}$`) becomes
 * bare TeX; outside one it becomes Markdown that carries its own `$…$`, so authors can write either.
 */

const EXACT_ROOTS = [1, 2, 3, 6];
const EXACT_DENOMINATORS = [1, 2, 4, 8];

const gcd = (a, b) => (b === 0 ? a : gcd(b, a % b));

/**
 * A number as TeX: exact when it is p·√q / r for small integers (the entries of nice rotations: ½, √3/2, √2/2,
 * √6/4…), else a decimal with at most `digits` decimals, a decimal comma in French.
 * @param {number} x
 * @param {'fr'|'en'} lang
 * @param {number} [digits]
 * @returns {string}
 */
export function numberTex(x, lang, digits = 3, frac = '\\tfrac') {
  if (Math.abs(x) < 1e-12) return '0';
  for (const r of EXACT_DENOMINATORS) {
    for (const q of EXACT_ROOTS) {
      const p = (x * r) / Math.sqrt(q);
      const n = Math.round(p);
      // 5e-6: the expected answers come as 6-digit decimals ("0.866025"), the statements' values as 12 digits.
      if (n === 0 || Math.abs(n) > 16 || Math.abs(p - n) > 5e-6) continue;
      const k = gcd(Math.abs(n), r);
      const num = Math.abs(n) / k;
      const den = r / k;
      const root = q === 1 ? '' : `\\sqrt{${q}}`;
      const top = q === 1 ? String(num) : num === 1 ? root : `${num}${root}`;
      const sign = n < 0 ? '-' : '';
      return den === 1 ? `${sign}${top}` : `${sign}${frac}{${top}}{${den}}`;
    }
  }
  return decimalTex(x, lang, digits);
}

/** A decimal in TeX, trailing zeros dropped; `{,}` keeps the French comma from adding a space. */
function decimalTex(x, lang, digits) {
  const text = String(Number(x.toFixed(digits)));
  return lang === 'fr' ? text.replace('.', '{,}') : text;
}

/** An angle in degrees as TeX (`30^\circ`); angles are multiples of nice steps, so no exact forms here. */
export function degreesTex(x, lang) {
  return `${decimalTex(x, lang, 2)}^\\circ`;
}

function unitTex(x, unit, lang) {
  if (unit === 'deg') return degreesTex(x, lang);
  if (unit === 'rad') return `${numberTex(x, lang)}\\,\\mathrm{rad}`;
  return numberTex(x, lang);
}

// In matrices and columns, fractions at full size and rows set apart: inline, KaTeX would set them in text style,
// and even at full size the rows of √3/4 over −1/2 touch without the extra gap.
const cellTex = (x, lang) => numberTex(x, lang, 3, '\\dfrac');
const stretched = (body) => `{\\def\\arraystretch{1.15}${body}}`;
const rowGap = (cells) => (cells.some((c) => c.includes('frac')) ? ' \\\\[0.6em] ' : ' \\\\ ');
function matrixTex(m, lang) {
  const rows = [0, 1, 2].map((r) => [0, 1, 2].map((c) => cellTex(m[3 * r + c], lang)));
  return stretched(
    `\\begin{bmatrix}${rows.map((row) => row.join(' & ')).join(rowGap(rows.flat()))}\\end{bmatrix}`,
  );
}
function columnTex(v, lang) {
  const cells = v.map((x) => cellTex(x, lang));
  return stretched(`\\begin{pmatrix}${cells.join(rowGap(cells))}\\end{pmatrix}`);
}
const quaternionTex = (q, lang) => `\\left[\\,${q.map((x) => numberTex(x, lang)).join(',\\ ')}\\,\\right]`;
const tripleTex = (angles, unit, lang) => `(${angles.map((a) => unitTex(a, unit, lang)).join(',\\ ')})`;
const EULER_NAMES = '(\\varphi,\\ \\theta,\\ \\psi)';

/** @param {'intrinsic'|'extrinsic'} kind @param {'fr'|'en'} lang */
export function kindWord(kind, lang) {
  return kind === 'extrinsic' ? t('exercises.extrinsic', lang) : t('exercises.intrinsic', lang);
}

/** Text values that read as symbols: `i_0`, `k_1`, an axis letter, a frame number. */
const isSymbol = (text) => /^([a-z](_[0-9])?|[0-9])$/.test(text);
const escapeMarkdown = (text) => text.replace(/[\\`*_{}[\]<>#+!|$]/g, (c) => `\\${c}`);
const escapeTexText = (text) => text.replace(/[\\{}$&#^_%~]/g, (c) => `\\${c}`);

/** A text value in the reader's words: the Euler kinds are translated, the rest (sequences, frame numbers) is as is. */
function textOf(value, lang) {
  return value === 'intrinsic' || value === 'extrinsic' ? kindWord(value, lang) : String(value);
}

/**
 * A value as bare TeX (for a placeholder inside a formula).
 * @param {{ type: string, value: any, unit?: string, sequence?: string, kind?: string }} v
 * @param {'fr'|'en'} lang
 */
export function valueTex(v, lang) {
  switch (v.type) {
    case 'matrix':
      return matrixTex(v.value, lang);
    case 'vector':
      return columnTex(v.value, lang);
    case 'quaternion':
      return quaternionTex(v.value, lang);
    case 'number':
      return unitTex(v.value, v.unit, lang);
    case 'angles':
      return tripleTex(v.value, v.unit ?? 'deg', lang);
    case 'euler':
      return `${EULER_NAMES} = ${tripleTex(v.value, v.unit ?? 'deg', lang)}`;
    default: {
      const text = textOf(v.value, lang);
      return isSymbol(text) ? text : `\\text{${escapeTexText(text)}}`;
    }
  }
}

/**
 * A value as Markdown (for a placeholder in running text): formulas carry their own `$…$`.
 * @param {{ type: string, value: any, unit?: string, sequence?: string, kind?: string }} v
 * @param {'fr'|'en'} lang
 */
export function valueMarkdown(v, lang) {
  if (v.type === 'euler')
    return `${v.sequence} ${kindWord(v.kind, lang)}, $${EULER_NAMES} = ${tripleTex(v.value, v.unit ?? 'deg', lang)}$`;
  if (v.type === 'text') {
    const text = textOf(v.value, lang);
    return isSymbol(text) ? `$${text}$` : escapeMarkdown(text);
  }
  return `$${valueTex(v, lang)}$`;
}

/**
 * Replaces every `{{name}}` of a Markdown template, inside formulas by TeX and elsewhere by Markdown.
 * @param {string} template
 * @param {Record<string, object>} values name → { type, value, … }
 * @param {'fr'|'en'} lang
 * @returns {string} Markdown
 */
export function fillTemplate(template, values, lang) {
  let out = '';
  let inMath = false;
  for (let i = 0; i < template.length;) {
    if (template.startsWith('{{', i)) {
      const end = template.indexOf('}}', i);
      const name = end < 0 ? '' : template.slice(i + 2, end).trim();
      if (end >= 0 && Object.hasOwn(values, name)) {
        out += inMath ? valueTex(values[name], lang) : valueMarkdown(values[name], lang);
        i = end + 2;
        continue;
      }
    }
    const c = template[i];
    if (c === '\\') {
      out += template.slice(i, i + 2); // an escaped character, `\$` included, never opens or closes a formula
      i += 2;
      continue;
    }
    if (c === '$') {
      const fence = template.startsWith('$$', i) ? '$$' : '$';
      inMath = !inMath;
      out += fence;
      i += fence.length;
      continue;
    }
    out += c;
    i += 1;
  }
  return out;
}

/** @param {string} template @returns {string[]} the names of its placeholders */
export function placeholders(template) {
  return [...template.matchAll(/\{\{\s*([\w-]+)\s*\}\}/g)].map((m) => m[1]);
}

const ANGLE_TEX = { phi: '\\varphi', theta: '\\theta', psi: '\\psi' };

/**
 * The label of a choice as Markdown: the exercise's words for it where its lesson data gives them ("options" in
 * lesson.json: is it a rotation? which freedom is lost?), else a formula for an axis, the name itself for a sequence.
 * @param {string} option
 * @param {'fr'|'en'} lang
 * @param {Record<string, { fr: string, en: string }>} [words] the exercise's "options"
 */
export function optionMarkdown(option, lang, words) {
  if (words && Object.hasOwn(words, option)) return words[option][lang];
  if (isSymbol(option)) return `$${option}$`;
  return option;
}

/** An item of an order answer ("Z:phi") as TeX: R_Z(φ). */
export function orderItemTex(item) {
  const [axis, angle] = item.split(':');
  return `R_{${axis}}(${ANGLE_TEX[angle] ?? angle})`;
}

/**
 * The expected answer of a variant as Markdown, for the worked solution (`{{answer}}`).
 * @param {{ type: string, unit?: string, sequence?: string, kind?: string }} answer the variant's answer type
 * @param {{ fields?: string[], choice?: string, order?: string[] }} expected
 * @param {'fr'|'en'} lang
 * @param {Record<string, { fr: string, en: string }>} [optionWords] the exercise's "options"
 */
export function answerMarkdown(answer, expected, lang, optionWords) {
  const numbers = (expected.fields ?? []).map(Number);
  switch (answer.type) {
    case 'matrix':
      return `$${matrixTex(numbers, lang)}$`;
    case 'vector':
      return `$${columnTex(numbers, lang)}$`;
    case 'quaternion':
      return `$${quaternionTex(numbers, lang)}$`;
    case 'number':
      return `$${unitTex(numbers[0], answer.unit, lang)}$`;
    case 'axis-angle':
      return `$\\theta = ${unitTex(numbers[3], answer.unit ?? 'deg', lang)},\\ \\mathbf{u} = ${columnTex(numbers.slice(0, 3), lang)}$`;
    case 'principal-rotation':
      return `$R_{${expected.choice}}(${unitTex(numbers[0], answer.unit ?? 'deg', lang)})$`;
    case 'euler': {
      const sequence = expected.choice ?? answer.sequence;
      return `${sequence} ${kindWord(answer.kind, lang)}, $${EULER_NAMES} = ${tripleTex(numbers, answer.unit ?? 'deg', lang)}$`;
    }
    case 'choice':
      return `**${optionMarkdown(expected.choice, lang, optionWords)}**`;
    case 'order':
      return `$${expected.order.map(orderItemTex).join('\\,')}$`;
    default:
      return escapeMarkdown(JSON.stringify(expected));
  }
}
