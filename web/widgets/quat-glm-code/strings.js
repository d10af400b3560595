/**
 * Interface words of the quat-glm-code widget, French and English (merged into the site's table by
 * web/i18n/strings.js). The code itself is C++ and JavaScript; only its comments are words.
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'glmCode.title': {
    fr: 'Les quaternions en code : GLM et three.js',
    en: 'Quaternions in code: GLM and three.js',
  },
  'glmCode.scene': {
    fr: 'l’objet tourné par la rotation du code, et son axe',
    en: 'the body turned by the code’s rotation, and its axis',
  },
  'glmCode.hint': {
    fr: 'Changez l’angle ou l’axe : chaque nombre du code suit.',
    en: 'Change the angle or the axis: every number in the code follows.',
  },
  'glmCode.angleSpoken': { fr: 'angle de la rotation', en: 'angle of the rotation' },
  'glmCode.question': {
    fr: 'La diapositive appelle glm::angleAxis avec l’axe tel quel, sans le normer. Quelle est alors la norme du quaternion obtenu ?',
    en: 'The slide calls glm::angleAxis with the axis as it is, without normalizing it. What is then the norm of the quaternion it gets?',
  },
  'glmCode.pickOne': { fr: '1, comme tout quaternion de rotation', en: '1, like any rotation quaternion' },
  'glmCode.pickAxis': { fr: '|a|, la norme de l’axe tapé', en: '|a|, the norm of the axis typed' },
  'glmCode.pickBetween': { fr: 'entre 1 et |a|', en: 'between 1 and |a|' },
  'glmCode.slideHeading': { fr: 'Le code de la diapositive', en: 'The slide’s code' },
  'glmCode.fixedHeading': { fr: 'Corrigé', en: 'Corrected' },
  'glmCode.threeHeading': { fr: 'La même rotation avec three.js', en: 'The same rotation with three.js' },
  'glmCode.norm': {
    fr: '|q| = {norm} (|a| = {axisNorm}) : ce q tourne et multiplie les longueurs par |q|² = {scale}.',
    en: '|q| = {norm} (|a| = {axisNorm}): this q rotates and scales lengths by |q|² = {scale}.',
  },
  'glmCode.c.slideTypos': {
    fr: 'deux coquilles : quad pour quat, glmMultMatrixf pour glMultMatrixf',
    en: 'two typos: quad for quat, glmMultMatrixf for glMultMatrixf',
  },
  'glmCode.c.slideAxis': { fr: 'axe non normé : |q| = {norm}', en: 'axis not normalized: |q| = {norm}' },
  'glmCode.c.radians': {
    fr: 'angleAxis prend des radians (glm::radians convertit des degrés)',
    en: 'angleAxis takes radians (glm::radians converts degrees)',
  },
  'glmCode.c.unit': {
    fr: 'un axe unitaire, comme angleAxis l’exige',
    en: 'a unit axis, as angleAxis requires',
  },
  'glmCode.c.constructor': {
    fr: 'le constructeur prend w d’abord : glm::quat(w, x, y, z)',
    en: 'the constructor takes w first: glm::quat(w, x, y, z)',
  },
  'glmCode.c.order': { fr: 'q1 d’abord, puis q0', en: 'q1 first, then q0' },
  'glmCode.c.memory': {
    fr: 'mais en mémoire (GLM 0.9.9, sans GLM_FORCE_QUAT_DATA_WXYZ) : x, y, z, w',
    en: 'but in memory (GLM 0.9.9, without GLM_FORCE_QUAT_DATA_WXYZ): x, y, z, w',
  },
  'glmCode.c.columns': {
    fr: 'value_ptr donne les 16 nombres colonne par colonne, comme OpenGL les lit',
    en: 'value_ptr gives the 16 numbers column by column, as OpenGL reads them',
  },
  'glmCode.c.glRotate': {
    fr: 'l’ancien glRotatef, lui, prend des degrés et norme l’axe lui-même',
    en: 'the old glRotatef, for its part, takes degrees and normalizes the axis itself',
  },
  'glmCode.c.threeOrder': {
    fr: 'three.js : new Quaternion(x, y, z, w), w en dernier',
    en: 'three.js: new Quaternion(x, y, z, w), w last',
  },
  'glmCode.c.threeRadians': {
    fr: 'setFromAxisAngle : radians et axe unitaire, comme GLM',
    en: 'setFromAxisAngle: radians and a unit axis, as in GLM',
  },
};
