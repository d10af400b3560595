/**
 * Interface words of the rodrigues-matrix widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'rodriguesMatrix.title': {
    fr: 'La formule de Rodrigues, terme à terme',
    en: 'Rodrigues’ formula, term by term',
  },
  'rodriguesMatrix.scene': {
    fr: 'le vecteur v, puis v + sin θ U v, puis l’image R v, bout à bout, autour de l’axe u',
    en: 'the vector v, then v + sin θ U v, then the image R v, head to tail, about the axis u',
  },
  'rodriguesMatrix.vector': { fr: 'Le vecteur v', en: 'The vector v' },
  'rodriguesMatrix.question': {
    fr: 'Pour θ = 180°, lequel des deux termes s’annule ?',
    en: 'At θ = 180°, which of the two terms vanishes?',
  },
  'rodriguesMatrix.none': { fr: 'aucun', en: 'neither' },
  'rodriguesMatrix.show180': {
    fr: 'Voir θ = 180°',
    en: 'Show θ = 180°',
  },
  'rodriguesMatrix.onVector': { fr: 'Ce que chaque terme fait à v', en: 'What each term does to v' },
  'rodriguesMatrix.identities': {
    fr: 'Vérifications : ‖Uᵀ + U‖ = {antisymmetric}, ‖U² − (uuᵀ − I)‖ = {square}, ‖U v − u × v‖ = {cross}',
    en: 'Checks: ‖Uᵀ + U‖ = {antisymmetric}, ‖U² − (uuᵀ − I)‖ = {square}, ‖U v − u × v‖ = {cross}',
  },
  'rodriguesMatrix.compare': {
    fr: 'Écart entre la somme et la matrice du cœur : {error}',
    en: 'Gap between the sum and the core’s matrix: {error}',
  },
  'rodriguesMatrix.coordinateSpoken': {
    fr: 'coordonnée {component} du vecteur v',
    en: '{component} coordinate of the vector v',
  },
  'rodriguesMatrix.angleSpoken': {
    fr: 'angle θ de la rotation autour de u',
    en: 'angle θ of the rotation about u',
  },
};
