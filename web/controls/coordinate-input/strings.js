/**
 * Interface words of the coordinate-input control, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'coordinate.empty': { fr: 'Entrez un nombre.', en: 'Type a number.' },
  'coordinate.invalid': {
    fr: '« {text} » n’est pas un nombre : entrez par exemple 1,5 ou -0.25.',
    en: '“{text}” is not a number: type for example 1.5 or -0.25.',
  },
  'coordinate.range': {
    fr: 'La coordonnée doit être comprise entre {min} et {max}.',
    en: 'The coordinate must be between {min} and {max}.',
  },
  'coordinate.unit': { fr: 'coordonnée', en: 'coordinate' },
};
