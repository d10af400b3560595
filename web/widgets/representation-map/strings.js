/**
 * Interface words of the representation-map widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'map.title': { fr: 'Une rotation, cinq représentations', en: 'One rotation, five representations' },
  'map.hint': {
    fr: 'Réglez la rotation avec les trois angles : chaque carte est recalculée par le noyau. La flèche orange est l’axe u.',
    en: 'Set the rotation with the three angles: the core recomputes every card. The orange arrow is the axis u.',
  },
  'map.scene': {
    fr: 'l’objet tourné et l’axe de la rotation',
    en: 'the turned object and the rotation axis',
  },
  'map.count': {
    fr: '{numbers} nombres − {constraints} contraintes = {dof} degrés de liberté',
    en: '{numbers} numbers − {constraints} constraints = {dof} degrees of freedom',
  },
  'map.matrix': {
    fr: 'Matrice de rotation (RᵀR = I, det R = 1)',
    en: 'Rotation matrix (RᵀR = I, det R = 1)',
  },
  'map.matrixLimit': {
    fr: 'Aucune singularité, mais redondante : 6 équations lient ses 9 nombres, et les arrondis l’en écartent peu à peu.',
    en: 'No singularity, but redundant: 6 equations tie its 9 numbers, and rounding slowly pulls it away from them.',
  },
  'map.euler': { fr: 'Trois angles d’Euler', en: 'Three Euler angles' },
  'map.eulerValue': { fr: '{seq} ({kind}) : {angles}', en: '{seq} ({kind}): {angles}' },
  'map.eulerLimit': {
    fr: 'Singulier au blocage de cardan ; deux triplets pour une même rotation ailleurs.',
    en: 'Singular at gimbal lock; two triples for one rotation elsewhere.',
  },
  'map.vector': { fr: 'Vecteur rotation θu', en: 'Rotation vector θu' },
  'map.vectorLimit': {
    fr: 'À θ = 180°, θu et −θu sont la même rotation. Le vecteur de Gibbs tan(θ/2)u est infini à 180°, les paramètres de Rodrigues modifiés tan(θ/4)u à 360°.',
    en: 'At θ = 180°, θu and −θu are the same rotation. The Gibbs vector tan(θ/2)u is infinite at 180°, the modified Rodrigues parameters tan(θ/4)u at 360°.',
  },
  'map.axisAngle': { fr: 'Axe et angle (u, θ), ‖u‖ = 1', en: 'Axis and angle (u, θ), ‖u‖ = 1' },
  'map.axisAngleLimit': {
    fr: 'À θ = 0 l’axe n’est pas défini ; (u, θ) et (−u, −θ) sont la même rotation.',
    en: 'At θ = 0 the axis is undefined; (u, θ) and (−u, −θ) are the same rotation.',
  },
  'map.quaternion': { fr: 'Quaternion unitaire, ‖q‖ = 1', en: 'Unit quaternion, ‖q‖ = 1' },
  'map.quaternionLimit': {
    fr: 'Aucune singularité ; seul reste le signe : q et −q sont la même rotation.',
    en: 'No singularity; only the sign is left: q and −q are the same rotation.',
  },
  'map.countOne': {
    fr: '{numbers} nombres − 1 contrainte = {dof} degrés de liberté',
    en: '{numbers} numbers − 1 constraint = {dof} degrees of freedom',
  },
  'map.countNone': {
    fr: '{numbers} nombres, aucune contrainte : {dof} degrés de liberté',
    en: '{numbers} numbers, no constraint: {dof} degrees of freedom',
  },
  'map.quatNorm': { fr: '‖q‖ = {norm}', en: '‖q‖ = {norm}' },
  'map.more': { fr: 'Pour aller plus loin :', en: 'More:' },
};
