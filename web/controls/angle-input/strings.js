/**
 * Interface words of the angle-input control, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'angle.invalid': {
    fr: '« {text} » n’est pas un nombre : entrez un angle en degrés, par exemple 30 ou -12,5.',
    en: '“{text}” is not a number: type an angle in degrees, for example 30 or -12.5.',
  },
  'angle.empty': { fr: 'Entrez un angle en degrés.', en: 'Type an angle in degrees.' },
  'angle.range': {
    fr: 'L’angle doit être compris entre {min}° et {max}°.',
    en: 'The angle must be between {min}° and {max}°.',
  },
  'angle.degrees': { fr: 'degrés', en: 'degrees' },
  'angle.valueText': { fr: '{value} degrés', en: '{value} degrees' },
  'angle.reset': { fr: 'Remettre à zéro', en: 'Reset to zero' },
};
