/**
 * Interface words of the euler-explorer widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'explorer.title': { fr: 'Les 12 séquences d’angles d’Euler', en: 'The 12 Euler-angle sequences' },
  'explorer.scene': {
    fr: 'le repère 0 et l’objet tourné par la séquence choisie',
    en: 'frame 0 and the object turned by the chosen sequence',
  },
  'explorer.independent': {
    fr: 'Colonne {column} (surlignée) : elle ne dépend pas de {columnAngle}. Ligne {row} : elle ne dépend pas de {rowAngle}.',
    en: 'Column {column} (highlighted) does not depend on {columnAngle}. Row {row} does not depend on {rowAngle}.',
  },
};
