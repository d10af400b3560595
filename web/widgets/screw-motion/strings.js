/**
 * Interface words of the screw-motion widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'screwMotion.title': {
    fr: 'Le quaternion dual d’un déplacement, et son vissage',
    en: 'The dual quaternion of a motion, and its screw',
  },
  'screwMotion.scene': {
    fr: 'le corps au repos (fantôme gris), après tout le déplacement (fantôme violet) et à la fraction τ du vissage (plein), le point p, son image p′ et son chemin le long du vissage',
    en: 'the body at rest (grey ghost), after the whole motion (purple ghost) and at the fraction τ of the screw (solid), the point p, its image p′ and its path along the screw',
  },
  'screwMotion.hint': {
    fr: 'Faites varier τ de 0 à 1 : le corps suit le vissage. La courbe orange est le chemin du point p.',
    en: 'Vary τ from 0 to 1: the body follows the screw. The orange curve is the path of the point p.',
  },
  'screwMotion.motion': {
    fr: 'Le déplacement : tourner de θR autour de u, puis translater de t',
    en: 'The motion: turn by θR about u, then translate by t',
  },
  'screwMotion.point': { fr: 'Le point p', en: 'The point p' },
  'screwMotion.angleSpoken': { fr: 'angle de la rotation', en: 'angle of the rotation' },
  'screwMotion.translationSpoken': {
    fr: 'coordonnée {axis} de la translation',
    en: '{axis} coordinate of the translation',
  },
  'screwMotion.pointSpoken': { fr: 'coordonnée {axis} du point p', en: '{axis} coordinate of the point p' },
  'screwMotion.tauSpoken': {
    fr: 'fraction τ du vissage, de 0 à 1',
    en: 'fraction τ of the screw, from 0 to 1',
  },
  'screwMotion.norm': {
    fr: '‖σ‖ = |r| + ε (r · d)/|r| = {real} + ε {dual} : |r| = 1 et r · d = 0, σ est unitaire.',
    en: '‖σ‖ = |r| + ε (r · d)/|r| = {real} + ε {dual}: |r| = 1 and r · d = 0, σ is a unit dual quaternion.',
  },
  'screwMotion.image': {
    fr: 'p = {p} va en r p r* + t = {image}.',
    en: 'p = {p} goes to r p r* + t = {image}.',
  },
  'screwMotion.question': {
    fr: 'Tout déplacement est un vissage : une rotation autour d’une droite, puis un glissement le long de cette droite. De combien ce corps glisse-t-il le long de l’axe de vissage ?',
    en: 'Every motion is a screw: a rotation about a line, then a slide along that line. How far does this body slide along the screw axis?',
  },
  'screwMotion.screw': {
    fr: 'Vissage : rotation de θ = {angle} autour de l’axe, glissement de s = {slide} le long de lui.',
    en: 'Screw: rotation by θ = {angle} about the axis, slide by s = {slide} along it.',
  },
  'screwMotion.axis': {
    fr: 'L’axe (en noir) a pour direction {direction} et passe par le point {point}, le plus proche de l’origine.',
    en: 'The axis (in black) has direction {direction} and runs through the point {point}, the nearest the origin.',
  },
  'screwMotion.dualForm': {
    fr: 'Le pas du vissage, s/θ, vaut {pitch} par radian ; σ = cos(θ̂/2) + û sin(θ̂/2), avec θ̂ = θ + ε s.',
    en: 'The pitch of the screw, s/θ, is {pitch} per radian; σ = cos(θ̂/2) + û sin(θ̂/2), with θ̂ = θ + ε s.',
  },
  'screwMotion.translationOnly': {
    fr: 'Une translation seule : pas d’axe de vissage, le corps glisse de {slide} sans tourner.',
    en: 'A translation alone: no screw axis, the body slides by {slide} without turning.',
  },
};
