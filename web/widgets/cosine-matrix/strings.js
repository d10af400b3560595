/**
 * Interface words of the cosine-matrix widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'cosine.title': { fr: 'La forme en cosinus de ⁰R₁', en: 'The cosine form of ⁰R₁' },
  'cosine.how': {
    fr: 'Survolez, touchez ou sélectionnez au clavier (Tab, puis les flèches) un coefficient : ligne r = axe r du repère 0, colonne c = axe c du repère 1.',
    en: 'Hover, tap or focus with the keyboard (Tab, then the arrow keys) an entry: row r = axis r of frame 0, column c = axis c of frame 1.',
  },
  'cosine.entry': {
    fr: 'Ligne {r}, colonne {c} : {a} · {b} = cos {angle}° = {value}',
    en: 'Row {r}, column {c}: {a} · {b} = cos {angle}° = {value}',
  },
  'cosine.rows': {
    fr: 'La ligne {r} donne les coordonnées de {a} dans le repère 1 ; la colonne {c} celles de {b} dans le repère 0.',
    en: 'Row {r} gives the coordinates of {a} in frame 1; column {c} those of {b} in frame 0.',
  },
  'cosine.scene': {
    fr: 'le repère 0, le repère 1, et l’angle entre les deux axes du coefficient choisi',
    en: 'frame 0, frame 1, and the angle between the two axes of the chosen entry',
  },
};
