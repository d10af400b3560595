/**
 * Interface words of the gimbal-rig widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'gimbal.title': {
    fr: 'Blocage de cardan : trois anneaux imbriqués',
    en: 'Gimbal lock: three nested rings',
  },
  'gimbal.hint': {
    fr: 'Anneau extérieur : 1er angle ; anneau du milieu : 2e ; anneau intérieur (avec la roue) : 3e. La bille montre la rotation de chaque anneau. Glisser : tourner la vue.',
    en: 'Outer ring: angle 1; middle ring: angle 2; inner ring (with the wheel): angle 3. The knob shows each ring’s turn. Drag: turn the view.',
  },
  'gimbal.scene': { fr: 'le cardan à trois anneaux et la roue', en: 'the three-ring gimbal and the wheel' },
  'gimbal.free': {
    fr: 'Les trois anneaux sont indépendants : trois mouvements différents.',
    en: 'The three rings are independent: three different motions.',
  },
  'gimbal.near': {
    fr: 'Proche du blocage : les anneaux extérieur et intérieur sont presque coplanaires.',
    en: 'Close to the lock: the outer and inner rings are almost coplanar.',
  },
  'gimbal.locked': {
    fr: 'Blocage de cardan : les anneaux {outer} et {inner} (en orange) sont coplanaires. Les 1er et 3e angles tournent autour de la même droite, dans le même sens ou en sens contraires : seule leur somme ou leur différence compte ; aucun curseur ne fait tourner autour de {lost} (flèche grise).',
    en: 'Gimbal lock: the rings {outer} and {inner} (orange) are coplanar. Angles 1 and 3 turn about the same line, in the same sense or in opposite senses: only their sum or their difference counts; no slider turns about {lost} (grey arrow).',
  },
  'gimbal.detProper': {
    fr: 'det[{axes}] = {det} (au signe près |sin θ|) : nul au blocage.',
    en: 'det[{axes}] = {det} (up to sign |sin θ|): zero at the lock.',
  },
  'gimbal.detTaitBryan': {
    fr: 'det[{axes}] = {det} (au signe près |cos θ|) : nul au blocage.',
    en: 'det[{axes}] = {det} (up to sign |cos θ|): zero at the lock.',
  },
  'gimbal.independent': {
    fr: 'Hors blocage, les trois angles comptent séparément.',
    en: 'Away from the lock, the three angles count separately.',
  },
  'gimbal.collapsedCheck': {
    fr: '(vérifié par le noyau : écart {error} rad)',
    en: '(checked by the core: difference {error} rad)',
  },
  'gimbal.readback': {
    fr: 'Les angles que le noyau relit dans la matrice (eulerFromMatrix)',
    en: 'The angles the core reads back from the matrix (eulerFromMatrix)',
  },
  'gimbal.nudge': {
    fr: 'Appliquer ensuite une rotation de {angle} autour de l’axe fixe x₀ (après R : Rx·R)',
    en: 'Then apply a rotation of {angle} about the fixed axis x₀ (after R: Rx·R)',
  },
};
