import { t } from '../../i18n/i18n.js';
import { refusalText } from './refusals.js';

export { REFUSAL_KEYS, isReaderRefusal, refusalText } from './refusals.js';

/**
 * What a person types in a field, read by the course's one number reader: the rotation core's `readNumber`
 * (wasm/src/number_reader.cpp; the exercise engine reads answer boxes with the same C++). There is no reader in
 * JavaScript: this module only holds the core's function and words its refusals.
 *
 * The core is loaded once per page (web/app/core.js hands it here with `useNumberReader`); widgets, and so their
 * fields, are only mounted once it is there.
 */

/** @type {((text: string, unit: string) => { ok: boolean, value: number, code: string, fragment: string, at: number }) | null} */
let coreReadNumber = null;

/**
 * Gives the fields the core's reader. Called when the rotation core has loaded (and by tests that build fields).
 * @param {{ readNumber: Function }} core
 */
export function useNumberReader(core) {
  coreReadNumber = core.readNumber;
}

/**
 * @typedef {{ ok: true, value: number }
 *   | { ok: false, code: string, fragment: string, at: number, text: string }} Reading
 *   a refusal keeps what was typed (`text`, trimmed) for its message
 */

/**
 * Reads one field. Never throws on what was typed (any value is read as its text).
 * @param {unknown} text what the field holds
 * @param {'plain'|'degrees'|'radians'} [unit] what the field asks for: "90°" is read only in degrees, π never there
 * @returns {Reading}
 */
export function readTypedNumber(text, unit = 'plain') {
  if (!coreReadNumber)
    throw new Error('readTypedNumber: the rotation core is not loaded yet (useNumberReader)');
  const typed = typeof text === 'string' ? text : String(text ?? '');
  const reading = coreReadNumber(typed, unit);
  if (reading.ok) return { ok: true, value: reading.value };
  return { ok: false, code: reading.code, fragment: reading.fragment, at: reading.at, text: typed.trim() };
}

/**
 * A refusal in words, in `lang` (refusals.js holds the codes and both languages).
 * @param {{ code: string, fragment?: string, text?: string }} refusal
 * @param {'fr'|'en'} lang
 * @returns {string}
 */
export function refusalWords(refusal, lang) {
  return refusalText(refusal)[lang];
}

/**
 * The value read, as a box shows it before the answer is checked: "lu : 0,7071", "read as 90°". Four decimals at
 * most (four significant digits below 10⁻⁴), the decimal comma in French.
 * @param {number} value
 * @param {'fr'|'en'} lang
 * @param {'plain'|'degrees'|'radians'} [unit]
 */
export function readAsWords(value, lang, unit = 'plain') {
  const rounded =
    Math.abs(value) >= 1e-4 || value === 0 ? String(Number(value.toFixed(4))) : value.toPrecision(4);
  let text = rounded.replace('-', '−');
  if (lang === 'fr') text = text.replace('.', ',');
  return t('reader.readAs', lang, { value: unit === 'degrees' ? `${text}°` : text });
}
