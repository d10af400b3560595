/**
 * Interface words of the quat-drift widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'drift.title': {
    fr: 'La dérive : composer des milliers de petites rotations en float',
    en: 'Drift: composing thousands of small rotations in float',
  },
  'drift.scene': {
    fr: 'l’objet transformé par la matrice composée en float, et en fil de fer la rotation exacte',
    en: 'the body moved by the matrix composed in float, and as a wireframe the exact rotation',
  },
  'drift.hint': {
    fr: 'À l’œil, rien ne bouge : la dérive se lit dans les nombres et sur le graphe.',
    en: 'To the eye nothing moves: the drift shows in the numbers and on the plot.',
  },
  'drift.stepSpoken': { fr: 'angle de la petite rotation', en: 'angle of the small rotation' },
  'drift.steps': { fr: 'Nombre de compositions :', en: 'Number of compositions:' },
  'drift.every': { fr: 'Renormaliser :', en: 'Renormalise:' },
  'drift.never': { fr: 'jamais', en: 'never' },
  'drift.everyN': { fr: 'toutes les {n} compositions', en: 'every {n} compositions' },
  'drift.last': {
    fr: 'Après {steps} compositions : |q| − 1 = {norm} ; ‖RᵀR − I‖ = {defect}.',
    en: 'After {steps} compositions: |q| − 1 = {norm}; ‖RᵀR − I‖ = {defect}.',
  },
  'drift.plot': {
    fr: 'en abscisse le nombre de compositions, en ordonnée (échelle logarithmique) ||q| − 1| et ‖RᵀR − I‖',
    en: 'across, the number of compositions; up (log scale), ||q| − 1| and ‖RᵀR − I‖',
  },
  'drift.seriesQuat': { fr: '||q| − 1|', en: '||q| − 1|' },
  'drift.seriesMatrix': { fr: '‖RᵀR − I‖', en: '‖RᵀR − I‖' },
  'drift.question': {
    fr: 'La diapositive renormalise R par R(RᵀR)^(1/2). Appliquée à la matrice dérivée, cette formule la rend…',
    en: 'The slide renormalises R by R(RᵀR)^(1/2). Applied to the drifted matrix, this formula makes it…',
  },
  'drift.pickBetter': { fr: 'plus proche d’une rotation', en: 'closer to a rotation' },
  'drift.pickSame': { fr: 'ni meilleure ni pire', en: 'neither better nor worse' },
  'drift.pickWorse': { fr: 'plus loin d’une rotation', en: 'further from a rotation' },
  'drift.fix': { fr: 'Renormaliser le résultat', en: 'Renormalising the result' },
  'drift.what': { fr: 'Opération', en: 'Operation' },
  'drift.defect': { fr: 'écart à une rotation', en: 'off a rotation by' },
  'drift.asIs': { fr: 'R composée en float, telle quelle', en: 'R composed in float, as it is' },
  'drift.nearest': {
    fr: 'R(RᵀR)^(−1/2), la rotation la plus proche',
    en: 'R(RᵀR)^(−1/2), the nearest rotation',
  },
  'drift.slide': { fr: 'R(RᵀR)^(1/2), la diapositive (erratum)', en: 'R(RᵀR)^(1/2), the slide (erratum)' },
  'drift.quatAsIs': {
    fr: 'q composé en float, tel quel (||q| − 1|)',
    en: 'q composed in float, as it is (||q| − 1|)',
  },
  'drift.quatDivided': { fr: 'q/|q| : une division', en: 'q/|q|: one division' },
  'drift.why': {
    fr: 'Avec R′ = R(RᵀR)^(−1/2), R′ᵀR′ = (RᵀR)^(−1/2) RᵀR (RᵀR)^(−1/2) = I exactement ; avec la puissance 1/2 de la diapositive, R′ᵀR′ = (RᵀR)² : si RᵀR = I + E, l’écart E double. Pour un quaternion, diviser ses quatre composantes par |q| suffit.',
    en: 'With R′ = R(RᵀR)^(−1/2), R′ᵀR′ = (RᵀR)^(−1/2) RᵀR (RᵀR)^(−1/2) = I exactly; with the slide’s power 1/2, R′ᵀR′ = (RᵀR)²: if RᵀR = I + E, the defect E doubles. For a quaternion, dividing its four components by |q| is enough.',
  },
};
