/**
 * Text from a file (an id, a name, a course id, a file name), made safe to print on a terminal: control characters
 * (C0, DEL, C1: escape sequences that could move the cursor, recolour or rewrite the screen) and the bidirectional
 * overrides that reorder what is shown are written as \u escapes, and a very long value is cut.
 */
// eslint-disable-next-line no-control-regex -- matching control characters is the point
const UNSAFE = /[\u0000-\u001f\u007f-\u009f\u200e\u200f\u202a-\u202e\u2066-\u2069]/gu;

/** @param {unknown} value @param {number} [max] */
export function printable(value, max = 200) {
  const text = String(value ?? '');
  const cut = text.length > max ? `${text.slice(0, max)}…` : text;
  return cut.replace(UNSAFE, (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`);
}
