/**
 * Interface words of the quat-composition widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'quatCompose.title': {
    fr: 'Composer deux rotations : q₂q₁ et R₂R₁',
    en: 'Composing two rotations: q₂q₁ and R₂R₁',
  },
  'quatCompose.scene': {
    fr: 'l’objet tourné par q₁ (fantôme violet), puis par q₂ (plein), et après votre réponse l’ordre inverse (fantôme orange)',
    en: 'the body turned by q₁ (purple ghost), then by q₂ (solid), and after your answer the other order (orange ghost)',
  },
  'quatCompose.hint': {
    fr: 'Fantôme violet : après q₁ seul. Objet plein : après q₁ puis q₂.',
    en: 'Purple ghost: after q₁ alone. Solid body: after q₁ then q₂.',
  },
  'quatCompose.first': { fr: 'D’abord q₁ :', en: 'First q₁:' },
  'quatCompose.second': { fr: 'Puis q₂ :', en: 'Then q₂:' },
  'quatCompose.angleSpoken': {
    fr: 'angle θ{index} de la rotation {index}',
    en: 'angle θ{index} of rotation {index}',
  },
  'quatCompose.question': {
    fr: 'L’objet tourne de q₁, puis de q₂ (p′′ = R₂(R₁p)). Quel produit de quaternions donne cette rotation ?',
    en: 'The body turns by q₁, then by q₂ (p′′ = R₂(R₁p)). Which product of quaternions gives that rotation?',
  },
  'quatCompose.pickQ2Q1': { fr: 'q₂ q₁', en: 'q₂ q₁' },
  'quatCompose.pickQ1Q2': { fr: 'q₁ q₂', en: 'q₁ q₂' },
  'quatCompose.pickBoth': { fr: 'l’un ou l’autre, c’est pareil', en: 'either, it is the same' },
  'quatCompose.product': { fr: 'Produit', en: 'Product' },
  'quatCompose.value': { fr: 'Quaternion', en: 'Quaternion' },
  'quatCompose.gap': { fr: 'écart de sa matrice à R₂R₁', en: 'its matrix off R₂R₁ by' },
  'quatCompose.commute': {
    fr: 'Ici q₁q₂ = q₂q₁ : les deux axes sont parallèles (ou un angle est nul), et le produit vectoriel v₁ × v₂ qui fait la différence est nul.',
    en: 'Here q₁q₂ = q₂q₁: the two axes are parallel (or an angle is zero), and the cross product v₁ × v₂ that makes the difference is zero.',
  },
  'quatCompose.differ': {
    fr: 'q₂q₁ − q₁q₂ = [0, 2 v₂ × v₁] : les deux ordres diffèrent par le seul produit vectoriel, et donnent des rotations distantes de {angle}.',
    en: 'q₂q₁ − q₁q₂ = [0, 2 v₂ × v₁]: the two orders differ by the cross product alone, and give rotations {angle} apart.',
  },
};
