/**
 * Interface words of the matrix-average widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'matrixAverage.title': {
    fr: 'La moyenne de deux rotations n’est pas une rotation',
    en: 'The average of two rotations is not a rotation',
  },
  'matrixAverage.scene': {
    fr: 'à gauche, le repère et l’objet transformés par la moyenne des matrices ; à droite, par le mélange des quaternions duaux ; en transparence, les repères des deux os',
    en: 'on the left, the frame and the body mapped by the average of the matrices; on the right, by the blend of the dual quaternions; faint, the frames of the two bones',
  },
  'matrixAverage.hint': {
    fr: 'À gauche : moyenne des matrices (LBS). À droite : mélange des quaternions duaux (DLB). Glisser : tourner la vue.',
    en: 'Left: average of the matrices (LBS). Right: blend of the dual quaternions (DLB). Drag: turn the view.',
  },
  'matrixAverage.angleSpoken': {
    fr: 'torsion θ du second os, en degrés',
    en: 'twist θ of the second bone, in degrees',
  },
  'matrixAverage.wLabel': { fr: 'Poids w de l’os 1', en: 'Weight w of bone 1' },
  'matrixAverage.wSpoken': {
    fr: 'poids w du premier os, en centièmes',
    en: 'weight w of the first bone, in hundredths',
  },
  'matrixAverage.lbs': {
    fr: 'Moyenne : det M = {det}, ‖MᵀM − I‖ = {error} ; longueurs des axes {lengths}.',
    en: 'Average: det M = {det}, ‖MᵀM − I‖ = {error}; lengths of the axes {lengths}.',
  },
  'matrixAverage.dlb': {
    fr: 'DLB : det = {det}, ‖RᵀR − I‖ = {error} ; une rotation d’angle {angle}.',
    en: 'DLB: det = {det}, ‖RᵀR − I‖ = {error}; a rotation by {angle}.',
  },
  'matrixAverage.question': {
    fr: 'Torsion d’un demi-tour (θ = 180°) et w = ½ : que vaut le déterminant de la moyenne des matrices ?',
    en: 'A half-turn twist (θ = 180°) and w = ½: what is the determinant of the average of the matrices?',
  },
  'matrixAverage.one': { fr: '1 : c’est encore une rotation', en: '1: it is still a rotation' },
  'matrixAverage.half': { fr: '½', en: '½' },
  'matrixAverage.zero': { fr: '0', en: '0' },
  'matrixAverage.minusOne': { fr: '−1', en: '−1' },
};
