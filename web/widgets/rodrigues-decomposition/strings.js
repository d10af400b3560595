/**
 * Interface words of the rodrigues-decomposition widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'decomposition.title': {
    fr: 'Le long de l’axe, à travers, et tourné de 90°',
    en: 'Along the axis, across it, and turned by 90°',
  },
  'decomposition.scene': {
    fr: 'l’axe u, le vecteur v, ses parties P v et (I − P) v, u × v, et après votre réponse l’image R v',
    en: 'the axis u, the vector v, its parts P v and (I − P) v, u × v, and after your answer the image R v',
  },
  'decomposition.hint': {
    fr: 'Glisser la pointe de v : la déplacer (Maj : de haut en bas). Glisser ailleurs : tourner la vue. Survolez une ligne de la dérivation pour allumer ses vecteurs.',
    en: 'Drag the tip of v: move it (Shift: up and down). Drag elsewhere: turn the view. Hover a line of the derivation to light its vectors.',
  },
  'decomposition.vector': { fr: 'Le vecteur v', en: 'The vector v' },
  'decomposition.question': {
    fr: 'Quand v tourne autour de u, quelle partie de v ne bouge pas ?',
    en: 'When v turns about u, which part of v does not move?',
  },
  'decomposition.choice.along': { fr: 'P v, le long de l’axe', en: 'P v, along the axis' },
  'decomposition.choice.across': { fr: '(I − P) v, à travers l’axe', en: '(I − P) v, across the axis' },
  'decomposition.choice.turned': { fr: 'u × v', en: 'u × v' },
  'decomposition.choice.none': { fr: 'aucune', en: 'none' },
  'decomposition.derivation': { fr: 'La dérivation, ligne à ligne', en: 'The derivation, line by line' },
  'decomposition.lengths': {
    fr: '‖(I − P) v‖ = {across}, ‖u × v‖ = {turned} : même longueur, à 90° l’un de l’autre',
    en: '‖(I − P) v‖ = {across}, ‖u × v‖ = {turned}: the same length, at 90° to each other',
  },
  'decomposition.coordinateSpoken': {
    fr: 'coordonnée {component} du vecteur v',
    en: '{component} coordinate of the vector v',
  },
  'decomposition.angleSpoken': {
    fr: 'angle θ de la rotation autour de u',
    en: 'angle θ of the rotation about u',
  },
};
