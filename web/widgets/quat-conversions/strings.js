/**
 * Interface words of the quat-conversions widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'quatConv.title': {
    fr: 'Du quaternion à la matrice, et retour',
    en: 'From quaternion to matrix, and back',
  },
  'quatConv.scene': {
    fr: 'l’objet tourné par R et l’axe u de la rotation',
    en: 'the body turned by R and the axis u of the rotation',
  },
  'quatConv.hint': {
    fr: 'Approchez θ de 180° (boutons ci-dessous) : la trace de R tend vers −1.',
    en: 'Bring θ close to 180° (buttons below): the trace of R goes to −1.',
  },
  'quatConv.angleSpoken': { fr: 'angle θ de la rotation', en: 'angle θ of the rotation' },
  'quatConv.presets': { fr: 'Vers le demi-tour :', en: 'Towards the half turn:' },
  'quatConv.quat': {
    fr: 'q = [cos(θ/2), sin(θ/2) u] = {q} ; tr R = {trace}',
    en: 'q = [cos(θ/2), sin(θ/2) u] = {q}; tr R = {trace}',
  },
  'quatConv.question': {
    fr: 'Quand θ approche 180° (tr R → −1), laquelle des deux formules justes pour retrouver q perd ses chiffres ?',
    en: 'As θ nears 180° (tr R → −1), which of the two right formulas for getting q back loses its digits?',
  },
  'quatConv.pickTrace': { fr: 'la formule de la trace', en: 'the trace formula' },
  'quatConv.pickBranch': { fr: 'la branche de Shepperd', en: 'Shepperd’s branch' },
  'quatConv.pickNeither': { fr: 'aucune des deux', en: 'neither' },
  'quatConv.toQuat': { fr: 'De R à q', en: 'From R to q' },
  'quatConv.formula': { fr: 'Formule', en: 'Formula' },
  'quatConv.result': { fr: 'q obtenu', en: 'q obtained' },
  'quatConv.error': { fr: 'écart à ±q', en: 'distance to ±q' },
  'quatConv.slide': {
    fr: 'diapositive : w = √(1 + m₁₁² + m₂₂² + m₃₃²)/2 (erratum)',
    en: 'slide: w = √(1 + m₁₁² + m₂₂² + m₃₃²)/2 (erratum)',
  },
  'quatConv.trace': {
    fr: 'trace : w = √(1 + tr R)/2, puis x = (m₃₂ − m₂₃)/(4w)…',
    en: 'trace: w = √(1 + tr R)/2, then x = (m₃₂ − m₂₃)/(4w)…',
  },
  'quatConv.branch': {
    fr: 'Shepperd : on calcule d’abord {letter}, le plus grand, puis on divise par 4{letter}',
    en: 'Shepperd: {letter}, the largest, first, then divide by 4{letter}',
  },
  'quatConv.refused': {
    fr: 'refusé par le cœur : 1 + tr R vaut 0 en double, w = 0 et la division par 4w est impossible',
    en: 'refused by the core: 1 + tr R is 0 in double, w = 0 and the division by 4w is impossible',
  },
  'quatConv.notFinite': { fr: 'division par 0', en: 'division by 0' },
  'quatConv.back': { fr: 'De q à (θ, u), avec u = v/|v|', en: 'From q to (θ, u), with u = v/|v|' },
  'quatConv.angle': { fr: 'θ lu', en: 'θ read' },
  'quatConv.residual': { fr: 'écart de R(θ, u) à R', en: 'R(θ, u) off R by' },
  'quatConv.acos': { fr: 'diapositive : acos(w² − |v|²)', en: 'slide: acos(w² − |v|²)' },
  'quatConv.atan2': { fr: '2 atan2(|v|, w)', en: '2 atan2(|v|, w)' },
  'quatConv.noAxis': {
    fr: 'v = 0 : tout axe convient, θ = 0 (mod 360°)',
    en: 'v = 0: any axis will do, θ = 0 (mod 360°)',
  },
  'quatConv.why': {
    fr: 'La formule de la trace divise par 4w, et w = √(1 + tr R)/2 tend vers 0 au demi-tour : une soustraction presque nulle sous la racine, puis une division par un nombre qui n’a plus de chiffres justes. Shepperd commence par la plus grande des quatre quantités 1 + tr R, 1 + 2m₁₁ − tr R, 1 + 2m₂₂ − tr R, 1 + 2m₃₃ − tr R (elles valent 4w², 4x², 4y², 4z²) : celle-ci vaut au moins 1, la division est sûre. La formule de la diapositive est fausse à tout angle. Au retour, w² − |v|² = cos θ ne voit pas le signe de w : pour w < 0, acos rend 360° − θ avec l’axe u, soit une autre rotation.',
    en: 'The trace formula divides by 4w, and w = √(1 + tr R)/2 goes to 0 at the half turn: a near-zero subtraction under the root, then a division by a number with no correct digits left. Shepperd starts with the largest of the four quantities 1 + tr R, 1 + 2m₁₁ − tr R, 1 + 2m₂₂ − tr R, 1 + 2m₃₃ − tr R (they are 4w², 4x², 4y², 4z²): that one is at least 1, and the division is safe. The slide’s formula is wrong at every angle. On the way back, w² − |v|² = cos θ does not see the sign of w: for w < 0, acos gives 360° − θ with the axis u, which is another rotation.',
  },
};
