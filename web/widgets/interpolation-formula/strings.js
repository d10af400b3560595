/**
 * Interface words of the interpolation-formula widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'slerpFormula.title': {
    fr: 'La formule en sinus quand q₁ approche de q₀',
    en: 'The sine formula as q₁ comes close to q₀',
  },
  'slerpFormula.scene': {
    fr: 'l’objet tourné par la SLERP du cœur à t, et q₁ en transparence',
    en: 'the body turned by the core’s SLERP at t, and q₁ see-through',
  },
  'slerpFormula.hint': {
    fr: 'L’objet plein est en SLERP(q₀, q₁, t), le fantôme en q₁ : ils se confondent quand θ est petit. Glisser : tourner la vue.',
    en: 'The solid body is at SLERP(q₀, q₁, t), the ghost at q₁: they merge when θ is small. Drag: turn the view.',
  },
  'slerpFormula.exponentLabel': { fr: 'Exposant e de θ = 10ᵉ rad', en: 'Exponent e of θ = 10ᵉ rad' },
  'slerpFormula.exponentSpoken': {
    fr: 'exposant e de l’angle θ = 10 puissance e radians, de q₀ à q₁',
    en: 'exponent e of the angle θ = 10 to the e radians, from q₀ to q₁',
  },
  'slerpFormula.setting': {
    fr: 'θ = {theta} rad, donc Ω = θ/2 = {omega} ; t = {t}.',
    en: 'θ = {theta} rad, so Ω = θ/2 = {omega}; t = {t}.',
  },
  'slerpFormula.question': {
    fr: 'En faisant décroître θ, à partir de quel ordre de grandeur la formule en sinus telle quelle ne donne-t-elle plus de résultat ?',
    en: 'As θ shrinks, from which order of magnitude on does the sine formula as it stands give no result at all?',
  },
  'slerpFormula.e4': { fr: 'vers 10⁻⁴ rad', en: 'around 10⁻⁴ rad' },
  'slerpFormula.e8': { fr: 'vers 10⁻⁸ rad', en: 'around 10⁻⁸ rad' },
  'slerpFormula.e12': { fr: 'vers 10⁻¹² rad', en: 'around 10⁻¹² rad' },
  'slerpFormula.never': { fr: 'jamais', en: 'never' },
  'slerpFormula.omegaAcos': {
    fr: 'Ω lu par arccos(q₀·q₁) : {value}, erreur relative {error}.',
    en: 'Ω read by arccos(q₀·q₁): {value}, relative error {error}.',
  },
  'slerpFormula.omegaAtan2': {
    fr: 'Ω lu par atan2 (cœur) : {value}, erreur relative {error}.',
    en: 'Ω read by atan2 (core): {value}, relative error {error}.',
  },
  'slerpFormula.naive': {
    fr: 'Formule en sinus telle quelle : erreur {error}, soit {relative} de la distance |q₁ − q₀|.',
    en: 'Sine formula as it stands: error {error}, that is {relative} of the distance |q₁ − q₀|.',
  },
  'slerpFormula.naiveFails': {
    fr: 'Formule en sinus telle quelle : pas de résultat, q₀·q₁ arrondi vaut 1 et la formule vaut 0/0.',
    en: 'Sine formula as it stands: no result, q₀·q₁ rounds to 1 and the formula is 0/0.',
  },
  'slerpFormula.power': {
    fr: 'Forme puissance q₀(q₀⁻¹q₁)ᵗ : erreur {error}, soit {relative} de |q₁ − q₀|.',
    en: 'Power form q₀(q₀⁻¹q₁)ᵗ: error {error}, that is {relative} of |q₁ − q₀|.',
  },
  'slerpFormula.core': {
    fr: 'SLERP du cœur : erreur {error}, soit {relative} de |q₁ − q₀|.',
    en: 'The core’s SLERP: error {error}, that is {relative} of |q₁ − q₀|.',
  },
  'slerpFormula.plot': {
    fr: 'l’erreur relative sur Ω lu par arccos(q₀·q₁) et par atan2, en fonction de θ, en échelles logarithmiques',
    en: 'the relative error of Ω read by arccos(q₀·q₁) and by atan2, against θ, on logarithmic scales',
  },
  'slerpFormula.errorAxis': { fr: 'log₁₀ erreur relative sur Ω', en: 'log₁₀ relative error of Ω' },
  'slerpFormula.thetaAxis': { fr: 'log₁₀ θ', en: 'log₁₀ θ' },
  'slerpFormula.legendAcos': {
    fr: 'Ω par arccos(q₀·q₁), comme la formule en sinus',
    en: 'Ω by arccos(q₀·q₁), as the sine formula reads it',
  },
  'slerpFormula.legendAtan2': { fr: 'Ω par atan2, comme le cœur', en: 'Ω by atan2, as the core reads it' },
};
