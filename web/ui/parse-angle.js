/**
 * Reads an angle typed by the student, in degrees. Accepts a decimal point or a French decimal comma, a leading
 * sign, spaces and a trailing '°'. Never throws: bad input is a result the field shows as a message.
 * @param {string} text what was typed
 * @param {{ min: number, max: number }} range degrees, inclusive
 * @returns {{ ok: true, degrees: number } | { ok: false, reason: 'empty'|'invalid'|'range' }}
 */
export function parseDegrees(text, { min, max }) {
  const cleaned = String(text ?? '')
    .trim()
    .replace(/°$/, '')
    .replace(/\s+/g, '')
    .replace(/^−/, '-')
    .replace(',', '.');
  if (cleaned === '') return { ok: false, reason: 'empty' };
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(cleaned)) return { ok: false, reason: 'invalid' };
  const degrees = Number(cleaned);
  if (!Number.isFinite(degrees)) return { ok: false, reason: 'invalid' };
  if (degrees < min || degrees > max) return { ok: false, reason: 'range' };
  return { ok: true, degrees };
}
