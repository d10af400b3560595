/**
 * Interface words of the rotation-vectors widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'rotationVectors.title': {
    fr: 'Vecteur rotation, vecteur de Gibbs, paramètres de Rodrigues modifiés',
    en: 'Rotation vector, Gibbs vector, modified Rodrigues parameters',
  },
  'rotationVectors.scene': {
    fr: 'l’objet tourné et les trois vecteurs le long de son axe',
    en: 'the turned body and the three vectors along its axis',
  },
  'rotationVectors.question': {
    fr: 'Pour quel angle le vecteur de Gibbs tan(θ/2) u devient-il infini ?',
    en: 'At which angle does the Gibbs vector tan(θ/2) u become infinite?',
  },
  'rotationVectors.never': { fr: 'jamais', en: 'never' },
  'rotationVectors.rotation': { fr: 'θu (vecteur rotation) = {value}', en: 'θu (rotation vector) = {value}' },
  'rotationVectors.gibbs': { fr: 'tan(θ/2) u (Gibbs) = {value}', en: 'tan(θ/2) u (Gibbs) = {value}' },
  'rotationVectors.mrp': {
    fr: 'tan(θ/4) u (Rodrigues modifiés) = {value}',
    en: 'tan(θ/4) u (modified Rodrigues) = {value}',
  },
  'rotationVectors.infinite': { fr: 'infini', en: 'infinite' },
  'rotationVectors.jump': {
    fr: 'Au-delà de 180°, le cœur décrit la même rotation par l’angle 360° − θ autour de −u : θu et tan(θ/4) u sautent, tan(θ/2) u ne change pas.',
    en: 'Beyond 180° the core describes the same rotation by the angle 360° − θ about −u: θu and tan(θ/4) u jump, tan(θ/2) u does not change.',
  },
  'rotationVectors.chart': {
    fr: 'La composante le long de u de chaque vecteur, pour θ de 0 à 360°',
    en: 'Each vector’s component along u, for θ from 0 to 360°',
  },
  'rotationVectors.angleSpoken': {
    fr: 'angle θ de la rotation autour de u',
    en: 'angle θ of the rotation about u',
  },
};
