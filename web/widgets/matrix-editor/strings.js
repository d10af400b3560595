/**
 * Interface words of the matrix-editor widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'editor.title': { fr: 'Est-ce une rotation ?', en: 'Is it a rotation?' },
  'editor.grid': {
    fr: 'Tapez la matrice M (virgule ou point décimal) :',
    en: 'Type the matrix M (decimal point or comma):',
  },
  'editor.presets': { fr: 'Exemples', en: 'Examples' },
  'editor.presetIdentity': { fr: 'identité', en: 'identity' },
  'editor.presetRotation': { fr: 'rotation', en: 'rotation' },
  'editor.presetReflection': { fr: 'miroir', en: 'reflection' },
  'editor.presetShear': { fr: 'cisaillement', en: 'shear' },
  'editor.presetScaling': { fr: 'homothétie 2I', en: 'scaling 2I' },
  'editor.nearest': { fr: 'Rotation la plus proche', en: 'Nearest rotation' },
  'editor.nearestDone': {
    fr: 'M est remplacée par M(MᵀM)^(−1/2), la rotation la plus proche. La diapositive écrit M(MᵀM)^(1/2) : c’est faux, cette matrice n’est pas orthogonale (exposant −1/2, pas 1/2).',
    en: 'M was replaced by M(MᵀM)^(−1/2), the nearest rotation. The slide writes M(MᵀM)^(1/2): that is wrong, that matrix is not orthogonal (exponent −1/2, not 1/2).',
  },
  'editor.nearestSingular': {
    fr: 'M est singulière (det = 0) : elle n’a pas de rotation la plus proche unique.',
    en: 'M is singular (det = 0): it has no unique nearest rotation.',
  },
  'editor.isRotation': { fr: 'M est une rotation.', en: 'M is a rotation.' },
  'editor.isReflection': {
    fr: 'M n’est pas une rotation : c’est un miroir (orthogonale, det = −1).',
    en: 'M is not a rotation: it is a mirror (orthogonal, det = −1).',
  },
  'editor.isSingular': {
    fr: 'M n’est pas une rotation : elle écrase l’espace (det = 0).',
    en: 'M is not a rotation: it flattens space (det = 0).',
  },
  'editor.isOther': {
    fr: 'M n’est pas une rotation : elle ne conserve pas les longueurs et les angles.',
    en: 'M is not a rotation: it does not keep lengths and angles.',
  },
  'editor.orthogonality': {
    fr: 'Défaut d’orthogonalité ‖MᵀM − I‖ = {value}',
    en: 'Orthogonality defect ‖MᵀM − I‖ = {value}',
  },
  'editor.determinant': { fr: 'det M = {value}', en: 'det M = {value}' },
  'editor.axisAngle': {
    fr: 'Angle {angle}° autour de l’axe {axis}.',
    en: 'Angle {angle}° about the axis {axis}.',
  },
  'editor.whyReflection': {
    fr: 'Longueurs et angles conservés, mais le repère devient indirect, comme à l’étape 1.',
    en: 'Lengths and angles are kept, but the frame becomes left-handed, as in step 1.',
  },
  'editor.whySingular': {
    fr: 'Les images des axes sont dans un même plan (ou une même droite).',
    en: 'The images of the axes lie in one plane (or on one line).',
  },
  'editor.whyOther': {
    fr: 'Une rotation vérifie MᵀM = I et det M = +1 ; regardez le cube se déformer.',
    en: 'A rotation has MᵀM = I and det M = +1; watch the cube change shape.',
  },
  'editor.scene': {
    fr: 'le repère 0 et le repère, le cube et l’objet transformés par M',
    en: 'frame 0, and the frame, cube and object mapped by M',
  },
};
