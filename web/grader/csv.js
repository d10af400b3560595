/**
 * CSV output for spreadsheets and LMS imports. A cell that begins with =, +, -, @ (or a tab or carriage
 * return) would be run as a formula by a spreadsheet: it is prefixed with an apostrophe (OWASP's
 * advice for CSV injection). Numbers are written as numbers.
 */

const FORMULA_START = /^[=+\-@\t\r]/;

/** @param {unknown} value */
export function csvCell(value) {
  if (value === null || value === undefined) return '';
  if (typeof value === 'number') return Number.isFinite(value) ? String(Math.round(value * 1000) / 1000) : '';
  let text = String(value);
  if (FORMULA_START.test(text)) text = `'${text}`;
  return /[",\n\r;]/.test(text) ? `"${text.replaceAll('"', '""')}"` : text;
}

/** @param {unknown[][]} rows @returns {string} CRLF-separated, as RFC 4180 says */
export function toCsv(rows) {
  return rows.map((row) => row.map(csvCell).join(',')).join('\r\n') + '\r\n';
}
