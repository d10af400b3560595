/**
 * A number as a readout shows it: fixed decimals, a true minus sign, the decimal comma in French, and no "−0".
 * @param {number} value
 * @param {'fr'|'en'} lang
 * @param {number} [digits]
 * @returns {string}
 */
export function formatNumber(value, lang, digits = 3) {
  if (!Number.isFinite(value)) return String(value);
  let text = value.toFixed(digits);
  if (/^-0\.?0*$/.test(text)) text = text.slice(1);
  if (lang === 'fr') text = text.replace('.', ',');
  return text.replace('-', '−');
}

/**
 * A small positive number (an error) in scientific notation, e.g. 2.2e-16.
 * @param {number} value
 * @param {'fr'|'en'} lang
 */
export function formatError(value, lang) {
  const text = value === 0 ? '0' : value.toExponential(1);
  return lang === 'fr' ? text.replace('.', ',') : text;
}
