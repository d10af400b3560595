import { formatNumber } from './format.js';

/**
 * A column of three coordinates on one line, as a readout prints it: (1.000, −0.500, 2.000) in English,
 * (1,000 ; −0,500 ; 2,000) in French, where the comma is the decimal sign and a semicolon separates the numbers.
 * @param {number[]} v three numbers (from the core)
 * @param {'fr'|'en'} lang
 * @param {number} [digits]
 * @returns {string}
 */
export function formatVector(v, lang, digits = 3) {
  const separator = lang === 'fr' ? ' ; ' : ', ';
  return `(${v.map((x) => formatNumber(x, lang, digits)).join(separator)})`;
}

/**
 * A linear combination as the lesson writes it, v = v1 x + v2 y + v3 z: each coefficient with its sign between the
 * terms (1.00 x − 0.50 y + 2.00 z), the first one with its own sign only when negative.
 * @param {number[]} coefficients three numbers (from the core)
 * @param {string[]} names the three vectors' names, e.g. ['x', 'y', 'z'] or ['i₁', 'j₁', 'k₁']
 * @param {'fr'|'en'} lang
 * @param {number} [digits]
 * @returns {string}
 */
export function formatCombination(coefficients, names, lang, digits = 2) {
  return coefficients
    .map((value, i) => {
      const text = formatNumber(value, lang, digits);
      const negative = text.startsWith('−');
      const magnitude = negative ? text.slice(1) : text;
      if (i === 0) return `${negative ? '−' : ''}${magnitude} ${names[i]}`;
      return `${negative ? '−' : '+'} ${magnitude} ${names[i]}`;
    })
    .join(' ');
}

/**
 * The axis names of frames 0 and 1 in the letters a lesson uses: 'ijk' gives i₀ j₀ k₀ and i₁ j₁ k₁.
 * @param {string} letters three letters, 'xyz' or 'ijk'
 * @returns {{ names0: string[], names1: string[] }}
 */
export function frameAxisNames(letters) {
  return { names0: [...letters].map((l) => `${l}₀`), names1: [...letters].map((l) => `${l}₁`) };
}
