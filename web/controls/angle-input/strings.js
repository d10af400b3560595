/**
 * Interface words of the angle-input control, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'angle.empty': { fr: 'Entrez un angle en degrés.', en: 'Type an angle in degrees.' },
  'angle.range': {
    fr: 'L’angle doit être compris entre {min}° et {max}°.',
    en: 'The angle must be between {min}° and {max}°.',
  },
  'angle.degrees': { fr: 'degrés', en: 'degrees' },
  'angle.valueText': { fr: '{value} degrés', en: '{value} degrees' },
  'angle.reset': { fr: 'Remettre à zéro', en: 'Reset to zero' },
};
