/**
 * Interface words of the matrix-input control, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'matrixInput.empty': { fr: 'Ligne {r}, colonne {c} : case vide.', en: 'Row {r}, column {c}: empty.' },
  'matrixInput.refused': { fr: 'Ligne {r}, colonne {c} : {why}', en: 'Row {r}, column {c}: {why}' },
};
