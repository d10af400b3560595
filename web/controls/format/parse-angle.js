/**
 * Reads an angle typed by the student, in degrees. Accepts a decimal point or a French decimal comma, a leading
 * sign, spaces and a trailing '°'. Never throws: bad input is a result the field shows as a message.
 * @param {string} text what was typed
 * @param {{ min: number, max: number }} range degrees, inclusive
 * @returns {{ ok: true, degrees: number } | { ok: false, reason: 'empty'|'invalid'|'range' }}
 */
export function parseDegrees(text, range) {
  const result = parseDecimal(
    String(text ?? '')
      .trim()
      .replace(/°$/, ''),
    range,
  );
  return result.ok ? { ok: true, degrees: result.value } : result;
}

/**
 * Reads a plain number typed by the student (a coordinate, a matrix entry): the same grammar as an angle without
 * the degree sign. Never throws.
 * @param {string} text what was typed
 * @param {{ min?: number, max?: number }} [range] inclusive; unbounded by default
 * @returns {{ ok: true, value: number } | { ok: false, reason: 'empty'|'invalid'|'range' }}
 */
export function parseDecimal(text, { min = -Infinity, max = Infinity } = {}) {
  const cleaned = String(text ?? '')
    .trim()
    .replace(/\s+/g, '')
    .replace(/^−/, '-')
    .replace(',', '.');
  if (cleaned === '') return { ok: false, reason: 'empty' };
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(cleaned)) return { ok: false, reason: 'invalid' };
  const value = Number(cleaned);
  if (!Number.isFinite(value)) return { ok: false, reason: 'invalid' };
  if (value < min || value > max) return { ok: false, reason: 'range' };
  return { ok: true, value };
}
