/**
 * Interface words of the axis-angle-composition widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'composition.title': { fr: 'Composer deux rotations', en: 'Composing two rotations' },
  'composition.scene': {
    fr: 'les axes u₁ et u₂, l’objet tourné par R₂R₁, et après votre réponse l’axe de R₂R₁',
    en: 'the axes u₁ and u₂, the body turned by R₂R₁, and after your answer the axis of R₂R₁',
  },
  'composition.first': { fr: 'D’abord R₁ = R(θ₁, u₁)', en: 'First R₁ = R(θ₁, u₁)' },
  'composition.second': { fr: 'Puis R₂ = R(θ₂, u₂)', en: 'Then R₂ = R(θ₂, u₂)' },
  'composition.presets': { fr: 'Exemples :', en: 'Examples:' },
  'composition.preset.quarters': { fr: 'Rx(90°) puis Ry(90°)', en: 'Rx(90°) then Ry(90°)' },
  'composition.preset.halves': { fr: 'deux demi-tours à 60°', en: 'two half turns 60° apart' },
  'composition.preset.sameAxis': { fr: 'même axe', en: 'same axis' },
  'composition.question': {
    fr: 'Où est l’axe de la composée R₂R₁ ?',
    en: 'Where is the axis of the composition R₂R₁?',
  },
  'composition.choice.u1': { fr: 'le long de u₁', en: 'along u₁' },
  'composition.choice.u2': { fr: 'le long de u₂', en: 'along u₂' },
  'composition.choice.plane': {
    fr: 'ailleurs, dans le plan de u₁ et u₂',
    en: 'elsewhere, in the plane of u₁ and u₂',
  },
  'composition.choice.out': { fr: 'hors du plan de u₁ et u₂', en: 'out of the plane of u₁ and u₂' },
  'composition.result': {
    fr: 'R₂R₁ : angle {angle}, axe u = {axis}',
    en: 'R₂R₁: angle {angle}, axis u = {axis}',
  },
  'composition.where': {
    fr: 'Composante de u hors du plan de u₁ et u₂ : {out}',
    en: 'Component of u out of the plane of u₁ and u₂: {out}',
  },
  'composition.other': {
    fr: 'L’autre ordre, R₁R₂ : angle {angle}, axe {axis}',
    en: 'The other order, R₁R₂: angle {angle}, axis {axis}',
  },
  'composition.gibbs': {
    fr: 'Vecteurs de Gibbs : (g₂ + g₁ + g₂ × g₁)/(1 − g₂ · g₁) = {formula} ; celui de R₂R₁ : {core}',
    en: 'Gibbs vectors: (g₂ + g₁ + g₂ × g₁)/(1 − g₂ · g₁) = {formula}; that of R₂R₁: {core}',
  },
  'composition.gibbsInfinite': {
    fr: 'Vecteurs de Gibbs : l’un des trois est infini (demi-tour), la formule ne s’applique pas.',
    en: 'Gibbs vectors: one of the three is infinite (a half turn), the formula does not apply.',
  },
  'composition.angleSpoken': { fr: 'angle θ{n} de la rotation R{n}', en: 'angle θ{n} of the rotation R{n}' },
};
