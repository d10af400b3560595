/**
 * CSV output for spreadsheets and LMS imports. A cell a spreadsheet would run as a formula is neutralised with an
 * apostrophe (OWASP's advice for CSV injection): one that begins with = + - @ (their full-width forms too), a tab or
 * a carriage return, after any spaces; and, because a spreadsheet set to another separator (French Excel splits on
 * `;`) cuts one cell into several, every piece after a `;`, `,`, tab or line break that would begin so as well.
 * Numbers are written as numbers.
 */

const FORMULA = '=+\\-@\\uff1d\\uff0b\\uff0d\\uff20';
// a lone sign ("-", Moodle's "no value") is text in every spreadsheet: left as it is
const FORMULA_START = new RegExp(`^\\s*([${FORMULA}\\t\\r]).`, 'su');
const FORMULA_AFTER_SPLIT = new RegExp(`([;,\\t\\r\\n])([ ]*)(?=[${FORMULA}])`, 'gu');

/** @param {unknown} value */
export function csvCell(value) {
  if (value === null || value === undefined) return '';
  if (typeof value === 'number') return Number.isFinite(value) ? String(Math.round(value * 1000) / 1000) : '';
  let text = String(value).replace(FORMULA_AFTER_SPLIT, "$1$2'");
  if (FORMULA_START.test(text)) text = `'${text}`;
  return /[",\n\r;]/.test(text) ? `"${text.replaceAll('"', '""')}"` : text;
}

/** @param {unknown[][]} rows @returns {string} CRLF-separated, as RFC 4180 says */
export function toCsv(rows) {
  return rows.map((row) => row.map(csvCell).join(',')).join('\r\n') + '\r\n';
}
