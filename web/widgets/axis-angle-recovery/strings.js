/**
 * Interface words of the axis-angle-recovery widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'recovery.title': {
    fr: 'De la matrice à l’axe et à l’angle',
    en: 'From the matrix back to axis and angle',
  },
  'recovery.scene': {
    fr: 'l’objet et le repère transformés par M, l’axe lu par atan2, et après votre réponse celui lu par arccos',
    en: 'the body and frame moved by M, the axis read by atan2, and after your answer the one read by arc cosine',
  },
  'recovery.presets': {
    fr: 'Une rotation R(θ, u) construite par le cœur :',
    en: 'A rotation R(θ, u) built by the core:',
  },
  'recovery.preset.tiny': { fr: 'θ = 10⁻⁷ rad', en: 'θ = 10⁻⁷ rad' },
  'recovery.preset.small': { fr: 'θ = 10⁻⁴ rad', en: 'θ = 10⁻⁴ rad' },
  'recovery.preset.generic': { fr: 'θ = 60°', en: 'θ = 60°' },
  'recovery.preset.nearHalf': { fr: 'θ = π − 10⁻⁷', en: 'θ = π − 10⁻⁷' },
  'recovery.preset.half': { fr: 'θ = π', en: 'θ = π' },
  'recovery.typed': {
    fr: 'Ou tapez une matrice (l’angle vrai est alors inconnu ; le résidu dit si le résultat redonne la matrice) :',
    en: 'Or type a matrix (the true angle is then unknown; the residual says whether the result gives the matrix back):',
  },
  'recovery.notRotation': {
    fr: 'Cette matrice n’est pas une rotation (écart à l’orthogonalité {orth}, déterminant {det}) : elle n’a ni axe ni angle, et le cœur refuse de les lire. Le tableau garde la dernière rotation lue.',
    en: 'This matrix is not a rotation (off orthogonal by {orth}, determinant {det}): it has no axis and no angle, and the core refuses to read them. The table keeps the last rotation read.',
  },
  'recovery.parts': {
    fr: 'tr M = {trace} ; (tr M − 1)/2 = {cos} ; ‖a‖ = ‖vee(M − Mᵀ)/2‖ = {sin}',
    en: 'tr M = {trace}; (tr M − 1)/2 = {cos}; ‖a‖ = ‖vee(M − Mᵀ)/2‖ = {sin}',
  },
  'recovery.question': {
    fr: 'Près de θ = 0, laquelle des deux recettes se trompera le plus sur l’angle ?',
    en: 'Near θ = 0, which of the two recipes will be further off in the angle?',
  },
  'recovery.choice.trace': { fr: 'arccos de la trace', en: 'arc cosine of the trace' },
  'recovery.choice.atan2': { fr: 'atan2 des deux parties', en: 'atan2 of both parts' },
  'recovery.choice.same': { fr: 'autant l’une que l’autre', en: 'both the same' },
  'recovery.recipe': { fr: 'Recette', en: 'Recipe' },
  'recovery.angle': { fr: 'θ (rad)', en: 'θ (rad)' },
  'recovery.axis': { fr: 'axe', en: 'axis' },
  'recovery.error': { fr: 'erreur relative', en: 'relative error' },
  'recovery.residual': { fr: 'résidu', en: 'residual' },
  'recovery.trace': { fr: 'arccos', en: 'arccos' },
  'recovery.atan2': { fr: 'atan2', en: 'atan2' },
  'recovery.undefined': { fr: 'non défini (sin θ = 0)', en: 'undefined (sin θ = 0)' },
  'recovery.unknown': { fr: 'inconnue', en: 'unknown' },
};
