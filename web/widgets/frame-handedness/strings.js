/**
 * Interface words of the frame-handedness widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'handedness.title': { fr: 'Repère direct ou indirect', en: 'Right-handed or left-handed' },
  'handedness.flipLegend': { fr: 'Inverser un axe', en: 'Flip an axis' },
  'handedness.flip': { fr: 'inverser {axis}', en: 'flip {axis}' },
  'handedness.scene': {
    fr: 'le repère x, y, z et le produit vectoriel x × y (flèche jaune)',
    en: 'the frame x, y, z and the cross product x × y (yellow arrow)',
  },
  'handedness.right': {
    fr: 'Repère direct (main droite) : det = {det}',
    en: 'Right-handed frame: det = {det}',
  },
  'handedness.left': {
    fr: 'Repère indirect (main gauche) : det = {det}',
    en: 'Left-handed frame: det = {det}',
  },
  'handedness.noFlip': {
    fr: 'Aucun axe inversé : le repère du cours.',
    en: 'No axis flipped: the course’s frame.',
  },
  'handedness.oneFlip': {
    fr: 'Un axe inversé : l’image du repère dans un miroir, aucune rotation n’y mène.',
    en: 'One axis flipped: the frame’s mirror image, which no rotation reaches.',
  },
  'handedness.twoFlips': {
    fr: 'Deux axes inversés : un demi-tour autour de {axis}, une vraie rotation.',
    en: 'Two axes flipped: a half-turn about {axis}, a genuine rotation.',
  },
  'handedness.threeFlips': {
    fr: 'Trois axes inversés : un demi-tour suivi d’un miroir, encore indirect.',
    en: 'Three axes flipped: a half-turn and a mirror, left-handed again.',
  },
};
