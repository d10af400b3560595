/**
 * Interface words of the coordinate-input control, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'coordinate.empty': { fr: 'Entrez un nombre.', en: 'Type a number.' },
  'coordinate.range': {
    fr: 'La coordonnée doit être comprise entre {min} et {max}.',
    en: 'The coordinate must be between {min} and {max}.',
  },
  'coordinate.unit': { fr: 'coordonnée', en: 'coordinate' },
};
