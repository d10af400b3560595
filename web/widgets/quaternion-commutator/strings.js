/**
 * Interface words of the quaternion-commutator widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'quaternionCommutator.title': {
    fr: 'Deux rotations, deux ordres : q₁q₂ et q₂q₁',
    en: 'Two rotations, two orders: q₁q₂ and q₂q₁',
  },
  'quaternionCommutator.scene': {
    fr: 'deux objets : à gauche tourné par q₁q₂, à droite par q₂q₁',
    en: 'two bodies: on the left turned by q₁q₂, on the right by q₂q₁',
  },
  'quaternionCommutator.hint': {
    fr: 'À gauche q₁q₂ (q₂ d’abord), à droite q₂q₁ (q₁ d’abord). Glisser : tourner la vue.',
    en: 'Left q₁q₂ (q₂ first), right q₂q₁ (q₁ first). Drag: turn the view.',
  },
  'quaternionCommutator.first': { fr: 'Première rotation q₁', en: 'First rotation q₁' },
  'quaternionCommutator.second': { fr: 'Seconde rotation q₂', en: 'Second rotation q₂' },
  'quaternionCommutator.presets': { fr: 'Exemples :', en: 'Examples:' },
  'quaternionCommutator.preset.quarter': {
    fr: 'quarts de tour autour de x et y',
    en: 'quarter turns about x and y',
  },
  'quaternionCommutator.preset.same-axis': { fr: 'un même axe', en: 'one axis' },
  'quaternionCommutator.preset.half': { fr: 'demi-tours : i et j', en: 'half turns: i and j' },
  'quaternionCommutator.quats': { fr: 'q₁ = {q1}\nq₂ = {q2}', en: 'q₁ = {q1}\nq₂ = {q2}' },
  'quaternionCommutator.question': {
    fr: 'Dans les deux ordres, l’objet finit-il dans la même orientation ?',
    en: 'In both orders, does the body end in the same orientation?',
  },
  'quaternionCommutator.yes': { fr: 'oui, la même', en: 'yes, the same' },
  'quaternionCommutator.no': { fr: 'non, deux orientations', en: 'no, two orientations' },
  'quaternionCommutator.products': {
    fr: 'q₁q₂ = {q12}\nq₂q₁ = {q21}',
    en: 'q₁q₂ = {q12}\nq₂q₁ = {q21}',
  },
  'quaternionCommutator.scalar': {
    fr: 'Partie scalaire w₁w₂ − v₁·v₂ = {scalar}, la même dans les deux ordres',
    en: 'Scalar part w₁w₂ − v₁·v₂ = {scalar}, the same in both orders',
  },
  'quaternionCommutator.symmetric': {
    fr: 'Partie symétrique w₁v₂ + w₂v₁ = {symmetric}, la même dans les deux ordres',
    en: 'Symmetric part w₁v₂ + w₂v₁ = {symmetric}, the same in both orders',
  },
  'quaternionCommutator.cross': {
    fr: 'Produit vectoriel v₁ × v₂ = {cross} : il change de signe avec l’ordre',
    en: 'Cross product v₁ × v₂ = {cross}: it changes sign with the order',
  },
  'quaternionCommutator.angle': {
    fr: 'Angle entre les deux orientations : {angle}',
    en: 'Angle between the two orientations: {angle}',
  },
  'quaternionCommutator.opposite': {
    fr: 'q₁q₂ = −q₂q₁ : deux quaternions opposés, une seule rotation.',
    en: 'q₁q₂ = −q₂q₁: two opposite quaternions, one rotation.',
  },
  'quaternionCommutator.commute': {
    fr: 'v₁ × v₂ = 0 : les axes sont parallèles, les deux ordres donnent le même quaternion.',
    en: 'v₁ × v₂ = 0: the axes are parallel, both orders give the same quaternion.',
  },
};
