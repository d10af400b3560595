/**
 * Interface words of the matrix-view control, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'matrix.label': { fr: 'Matrice {name}', en: 'Matrix {name}' },
  'matrix.cell': { fr: 'ligne {r}, colonne {c}', en: 'row {r}, column {c}' },
  'matrix.isRotation': {
    fr: 'Rotation : RᵀR = I à {orth} près, det R = {det}',
    en: 'Rotation: RᵀR = I within {orth}, det R = {det}',
  },
};
