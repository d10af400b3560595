import { frenchTypography } from '../../content/french-typography.js';
import { STRINGS } from './strings.js';

/**
 * The number reader's refusal codes (wasm/src/number_reader.cpp, readingErrorCode) and their words, as plain data:
 * no DOM and no bundler feature, so the exercise panel, the grader in node and the class report all word a refusal
 * the same way.
 */

/** The key (in strings.js) of the words of each refusal code of the core. */
export const REFUSAL_KEYS = Object.freeze({
  empty: 'reader.empty',
  'too-long': 'reader.tooLong',
  'two-numbers': 'reader.twoNumbers',
  'thousands-separator': 'reader.thousandsSeparator',
  'second-decimal-point': 'reader.secondDecimalPoint',
  'unknown-word': 'reader.unknownWord',
  'unexpected-character': 'reader.unexpectedCharacter',
  'number-after-factor': 'reader.numberAfterFactor',
  'unbalanced-parenthesis': 'reader.unbalancedParenthesis',
  'missing-operand': 'reader.missingOperand',
  'degree-sign-not-allowed': 'reader.degreeSignNotAllowed',
  'degree-sign-not-last': 'reader.degreeSignNotLast',
  'pi-in-degrees': 'reader.piInDegrees',
  'not-finite': 'reader.notFinite',
});

/** Whether `code` is one of the reader's refusals (an exercise result may carry other invalid codes). */
export const isReaderRefusal = (code) => Object.hasOwn(REFUSAL_KEYS, code);

/**
 * A refusal in both languages: what was read ({fragment}, else the whole text) and why it is not a number.
 * @param {{ code: string, fragment?: string, text?: string }} refusal
 * @returns {{ fr: string, en: string }}
 */
export function refusalText({ code, fragment = '', text = '' }) {
  const words = STRINGS[isReaderRefusal(code) ? REFUSAL_KEYS[code] : 'reader.unknown'];
  const values = { fragment: fragment || text, text };
  const fill = (s) => s.replace(/\{(\w+)\}/g, (whole, name) => values[name] ?? whole);
  // French typography on the words, before the student's text is inserted as typed (as t() does).
  return { fr: fill(frenchTypography(words.fr)), en: fill(words.en) };
}
