/**
 * The words of a misconception code, in a language, from lessons/misconceptions.json (lesson data).
 * Globbed so that the page still builds while the file is being written; a code without words gets
 * null and the page says so.
 */
const files = import.meta.glob('../../lessons/misconceptions.json', { eager: true, import: 'default' });
const table = Object.values(files)[0] ?? {};

/** @param {string} code @param {'fr'|'en'} lang @returns {string | null} */
export function explainMisconception(code, lang) {
  const entry = table.misconceptions?.[code] ?? table[code];
  const words = entry?.[lang] ?? entry?.explanation?.[lang] ?? entry?.message?.[lang];
  return typeof words === 'string' ? words : null;
}
