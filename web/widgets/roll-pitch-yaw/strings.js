/**
 * Interface words of the roll-pitch-yaw widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'rpy.title': { fr: 'Roulis, tangage, lacet', en: 'Roll, pitch, yaw' },
  'rpy.scene': { fr: 'l’avion et son repère', en: 'the aeroplane and its frame' },
  'rpy.legend': {
    fr: 'Extrinsèque xyz (Ψ, Θ, Φ) = intrinsèque ZYX (Φ, Θ, Ψ)',
    en: 'Extrinsic xyz (Ψ, Θ, Φ) = intrinsic ZYX (Φ, Θ, Ψ)',
  },
  'rpy.roll': { fr: 'Roulis', en: 'Roll' },
  'rpy.pitch': { fr: 'Tangage', en: 'Pitch' },
  'rpy.yaw': { fr: 'Lacet', en: 'Yaw' },
  'rpy.about': { fr: 'autour de {axis}', en: 'about {axis}' },
  'rpy.noseAxis': { fr: 'x₁ nez', en: 'x₁ nose' },
  'rpy.wingAxis': { fr: 'y₁ aile', en: 'y₁ wing' },
  'rpy.upAxis': { fr: 'z₁ haut', en: 'z₁ up' },
  'rpy.nose': {
    fr: 'La première colonne (surlignée) est la direction du nez : le roulis ne la change pas.',
    en: 'The first column (highlighted) is the direction of the nose: rolling does not change it.',
  },
  'rpy.same': {
    fr: 'Intrinsèque ZYX (Φ, Θ, Ψ) donne la même matrice (écart {error} rad).',
    en: 'Intrinsic ZYX (Φ, Θ, Ψ) gives the same matrix (difference {error} rad).',
  },
};
