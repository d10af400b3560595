/**
 * A number to `digits` significant digits, as a precision readout shows it: the shortest text of that rounding (no
 * trailing zeros), in scientific notation below 10⁻³, a true minus sign, the decimal comma in French; NaN and
 * infinities as JavaScript writes them.
 * @param {number} value
 * @param {'fr'|'en'} lang
 * @param {number} digits 1 to 100
 * @returns {string}
 */
export function formatSignificant(value, lang, digits) {
  if (!Number.isFinite(value)) return String(value);
  const text =
    Math.abs(value) >= 1e-3 || value === 0
      ? String(Number(value.toPrecision(digits)))
      : value.toExponential(digits - 1);
  return (lang === 'fr' ? text.replace('.', ',') : text).replace('-', '−');
}
