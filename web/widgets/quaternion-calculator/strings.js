/**
 * Interface words of the quaternion-calculator widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'quaternionCalculator.title': {
    fr: 'Conjugué, norme, inverse : à la main, puis vérifié',
    en: 'Conjugate, norm, inverse: by hand, then checked',
  },
  'quaternionCalculator.scene': {
    fr: 'l’objet tourné par q/‖q‖, la rotation que représente q une fois normalisé',
    en: 'the body turned by q/‖q‖, the rotation q stands for once normalised',
  },
  'quaternionCalculator.hint': {
    fr: 'L’objet est tourné par q/‖q‖. Glisser : tourner la vue.',
    en: 'The body is turned by q/‖q‖. Drag: turn the view.',
  },
  'quaternionCalculator.quat': {
    fr: 'Le quaternion q = [w, (x, y, z)]',
    en: 'The quaternion q = [w, (x, y, z)]',
  },
  'quaternionCalculator.operation': { fr: 'Ce que vous calculez', en: 'What you compute' },
  'quaternionCalculator.op.conjugate': { fr: 'le conjugué q*', en: 'the conjugate q*' },
  'quaternionCalculator.op.norm': { fr: 'la norme ‖q‖', en: 'the norm ‖q‖' },
  'quaternionCalculator.op.inverse': { fr: 'l’inverse q⁻¹', en: 'the inverse q⁻¹' },
  'quaternionCalculator.op.normalize': {
    fr: 'le quaternion normalisé q/‖q‖',
    en: 'the normalised quaternion q/‖q‖',
  },
  'quaternionCalculator.answer': {
    fr: 'Votre résultat, calculé à la main',
    en: 'Your result, computed by hand',
  },
  'quaternionCalculator.check': { fr: 'Vérifier', en: 'Check' },
  'quaternionCalculator.refused': { fr: 'Case {name} : {why}', en: 'Box {name}: {why}' },
  'quaternionCalculator.zero': {
    fr: 'q = 0 n’a ni inverse ni direction : choisissez un quaternion non nul.',
    en: 'q = 0 has no inverse and no direction: choose a non-zero quaternion.',
  },
  'quaternionCalculator.right': { fr: 'Juste, à 0,005 près.', en: 'Right, within 0.005.' },
  'quaternionCalculator.wrong': {
    fr: 'Pas encore : l’écart le plus grand est {gap}.',
    en: 'Not yet: the largest gap is {gap}.',
  },
  'quaternionCalculator.conjugateForInverse': {
    fr: 'Vous avez donné le conjugué : l’inverse est q*/‖q‖², ici q*/{norm2}.',
    en: 'You gave the conjugate: the inverse is q*/‖q‖², here q*/{norm2}.',
  },
  'quaternionCalculator.coreValue': { fr: 'Le cœur : {value}', en: 'The core: {value}' },
  'quaternionCalculator.question': {
    fr: 'Pour ce q, l’inverse q⁻¹ est-il égal au conjugué q* ?',
    en: 'For this q, is the inverse q⁻¹ equal to the conjugate q*?',
  },
  'quaternionCalculator.yes': { fr: 'oui', en: 'yes' },
  'quaternionCalculator.no': { fr: 'non', en: 'no' },
  'quaternionCalculator.compare': {
    fr: 'q* = {conjugate}\nq⁻¹ = {inverse}\n‖q‖² = {norm2} : q⁻¹ = q* exactement quand ‖q‖ = 1.',
    en: 'q* = {conjugate}\nq⁻¹ = {inverse}\n‖q‖² = {norm2}: q⁻¹ = q* exactly when ‖q‖ = 1.',
  },
};
