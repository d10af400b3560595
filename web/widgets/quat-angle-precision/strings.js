/**
 * Interface words of the quat-angle-precision widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'quatAngle.title': {
    fr: 'Lire l’angle sur S³ : 2 acos w ou 2 atan2(|v|, w) ?',
    en: 'Reading the angle on S³: 2 acos w or 2 atan2(|v|, w)?',
  },
  'quatAngle.scene': {
    fr: 'l’axe u et, grossis 1/θ fois, le vecteur θu vrai et les deux lectures de θu',
    en: 'the axis u and, magnified 1/θ times, the true vector θu and the two readings of θu',
  },
  'quatAngle.hint': {
    fr: 'Vue grossie 1/θ fois : le point noir est θu, exact, sur la sphère de rayon 1 ; après votre réponse, les deux lectures (orange : 2 acos w, bleu : 2 atan2). Glisser : tourner la vue.',
    en: 'Magnified 1/θ times: the black point is θu, exact, on the sphere of radius 1; after your answer, the two readings (orange: 2 acos w, blue: 2 atan2). Drag: turn the view.',
  },
  'quatAngle.exponentSpoken': {
    fr: 'exposant de l’angle θ en puissance de dix',
    en: 'exponent of the angle θ as a power of ten',
  },
  'quatAngle.empty': { fr: 'Entrez un nombre.', en: 'Type a number.' },
  'quatAngle.range': {
    fr: 'L’exposant doit être compris entre {min} et {max}.',
    en: 'The exponent must be between {min} and {max}.',
  },
  'quatAngle.unit': { fr: 'exposant', en: 'exponent' },
  'quatAngle.truth': {
    fr: 'θ   = {theta} rad\nw   = {w}\n|v| = {v}',
    en: 'θ   = {theta} rad\nw   = {w}\n|v| = {v}',
  },
  'quatAngle.question': {
    fr: 'Quand θ devient très petit, laquelle des deux lectures de l’angle perd ses chiffres ?',
    en: 'As θ becomes very small, which of the two readings of the angle loses its digits?',
  },
  'quatAngle.pickAcos': { fr: '2 acos w', en: '2 acos w' },
  'quatAngle.pickAtan2': { fr: '2 atan2(|v|, w)', en: '2 atan2(|v|, w)' },
  'quatAngle.pickNeither': { fr: 'aucune des deux', en: 'neither' },
  'quatAngle.recipe': { fr: 'lecture', en: 'reading' },
  'quatAngle.value': { fr: 'angle lu (rad)', en: 'angle read (rad)' },
  'quatAngle.error': { fr: 'erreur relative', en: 'relative error' },
  'quatAngle.digits': { fr: 'chiffres justes', en: 'correct digits' },
  'quatAngle.plot': {
    fr: 'Erreur relative des deux lectures en fonction de θ (échelles logarithmiques) ; le trait pointillé marque θ.',
    en: 'Relative error of the two readings against θ (logarithmic scales); the dashed line marks θ.',
  },
  'quatAngle.why': {
    fr: 'Près de 1, w = cos(θ/2) ≈ 1 − θ²/8 ne bouge qu’au second ordre : les chiffres de θ sont perdus dans l’arrondi de w. |v| = sin(θ/2) ≈ θ/2, lui, garde tous ses chiffres.',
    en: 'Near 1, w = cos(θ/2) ≈ 1 − θ²/8 moves only to second order: the digits of θ are lost in the rounding of w. |v| = sin(θ/2) ≈ θ/2 keeps all its digits.',
  },
};
