/**
 * Interface strings of the widgets of lesson 2 (Euler angles, roll–pitch–yaw, gimbal lock), merged into the site's
 * table by web/i18n/strings.js. Lesson prose is in lessons/euler-angles/, not here.
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'l2.sequence': { fr: 'Séquence', en: 'Sequence' },
  'l2.proper': { fr: 'Euler propres (ABA)', en: 'Proper Euler (ABA)' },
  'l2.taitBryan': { fr: 'Tait–Bryan (ABC)', en: 'Tait–Bryan (ABC)' },
  'l2.kind': { fr: 'Lecture', en: 'Reading' },
  'l2.angles': { fr: 'Angles {seq} ({kind})', en: 'Angles {seq} ({kind})' },
  'l2.playback': { fr: 'Animation pas à pas', en: 'Step-by-step animation' },
  'l2.play': { fr: 'Lire', en: 'Play' },
  'l2.pause': { fr: 'Pause', en: 'Pause' },
  'l2.toStart': { fr: 'Début', en: 'Start' },
  'l2.stepBack': { fr: 'Pas précédent', en: 'Step back' },
  'l2.stepForward': { fr: 'Pas suivant', en: 'Next step' },
  'l2.stepsDone': { fr: '{done} pas sur {total} effectués', en: '{done} of {total} steps done' },
  'l2.stepMoving': { fr: 'Pas {n} sur {total} en cours', en: 'Step {n} of {total} under way' },
  'l2.readAngles': { fr: 'Angles relus (angles) :', en: 'Angles read back (angles):' },
  'l2.readAlternative': { fr: 'Autre solution (alternative) :', en: 'Other solution (alternative):' },

  'map.title': {
    fr: 'Une rotation, cinq représentations',
    en: 'One rotation, five representations',
  },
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
  'map.toGimbal': { fr: 'le blocage de cardan', en: 'gimbal lock' },
  'map.toExtraction': { fr: 'relire les angles', en: 'reading the angles back' },

  'explorer.title': { fr: 'Les 12 séquences d’angles d’Euler', en: 'The 12 Euler-angle sequences' },
  'explorer.scene': {
    fr: 'le repère 0 et l’objet tourné par la séquence choisie',
    en: 'frame 0 and the object turned by the chosen sequence',
  },
  'explorer.independent': {
    fr: 'Colonne {column} (surlignée) : elle ne dépend pas de {columnAngle}. Ligne {row} : elle ne dépend pas de {rowAngle}.',
    en: 'Column {column} (highlighted) does not depend on {columnAngle}. Row {row} does not depend on {rowAngle}.',
  },

  'ie.title': {
    fr: 'Le même produit, axes mobiles ou axes fixes',
    en: 'The same product, moving axes or fixed axes',
  },
  'ie.intrinsicTitle': {
    fr: 'Intrinsèque {seq} {angles} : axes mobiles',
    en: 'Intrinsic {seq} {angles}: moving axes',
  },
  'ie.extrinsicTitle': {
    fr: 'Extrinsèque {seq} {angles} : axes fixes',
    en: 'Extrinsic {seq} {angles}: fixed axes',
  },
  'ie.intrinsicScene': {
    fr: 'la séquence intrinsèque, autour des axes de l’objet',
    en: 'the intrinsic sequence, about the object’s axes',
  },
  'ie.extrinsicScene': {
    fr: 'la séquence extrinsèque, autour des axes fixes',
    en: 'the extrinsic sequence, about the fixed axes',
  },
  'ie.stepAbout': {
    fr: 'autour de {axis} de {angle} : {product}',
    en: 'about {axis} by {angle}: {product}',
  },
  'ie.between': {
    fr: 'Écart entre les deux orientations : {angle}',
    en: 'Angle between the two orientations: {angle}',
  },
  'ie.hint': {
    fr: 'Flèche orange : l’axe du pas en cours. Objet gris pâle : l’orientation finale. Glisser : tourner la vue.',
    en: 'Orange arrow: the axis of the current step. Pale grey object: the final orientation. Drag: turn the view.',
  },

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

  'gimbal.title': {
    fr: 'Blocage de cardan : trois anneaux imbriqués',
    en: 'Gimbal lock: three nested rings',
  },
  'gimbal.hint': {
    fr: 'Anneau extérieur : 1er angle ; anneau du milieu : 2e ; anneau intérieur (avec la roue) : 3e. La bille montre la rotation de chaque anneau. Glisser : tourner la vue.',
    en: 'Outer ring: angle 1; middle ring: angle 2; inner ring (with the wheel): angle 3. The knob shows each ring’s turn. Drag: turn the view.',
  },
  'gimbal.scene': {
    fr: 'le cardan à trois anneaux et la roue',
    en: 'the three-ring gimbal and the wheel',
  },
  'gimbal.free': {
    fr: 'Les trois anneaux sont indépendants : trois mouvements différents.',
    en: 'The three rings are independent: three different motions.',
  },
  'gimbal.near': {
    fr: 'Proche du blocage : les anneaux extérieur et intérieur sont presque coplanaires.',
    en: 'Close to the lock: the outer and inner rings are almost coplanar.',
  },
  'gimbal.locked': {
    fr: 'Blocage de cardan : les anneaux {outer} et {inner} (en orange) sont coplanaires. Les 1er et 3e angles font le même mouvement ; aucun curseur ne fait tourner autour de {lost} (flèche grise).',
    en: 'Gimbal lock: the rings {outer} and {inner} (orange) are coplanar. Angles 1 and 3 make the same motion; no slider turns about {lost} (grey arrow).',
  },
  'gimbal.detProper': {
    fr: 'det[{axes}] = {det} (au signe près |sin θ|) : nul au blocage.',
    en: 'det[{axes}] = {det} (up to sign |sin θ|): zero at the lock.',
  },
  'gimbal.detTaitBryan': {
    fr: 'det[{axes}] = {det} (au signe près |cos θ|) : nul au blocage.',
    en: 'det[{axes}] = {det} (up to sign |cos θ|): zero at the lock.',
  },
  'gimbal.independent': {
    fr: 'Hors blocage, les trois angles comptent séparément.',
    en: 'Away from the lock, the three angles count separately.',
  },
  'gimbal.collapsedCheck': {
    fr: '(vérifié par le noyau : écart {error} rad)',
    en: '(checked by the core: difference {error} rad)',
  },
  'gimbal.readback': {
    fr: 'Les angles que le noyau relit dans la matrice (eulerFromMatrix)',
    en: 'The angles the core reads back from the matrix (eulerFromMatrix)',
  },
  'gimbal.nudge': {
    fr: 'Ajouter d’abord une rotation de {angle} autour de x₀',
    en: 'First add a rotation of {angle} about x₀',
  },
  'gimbal.quaternions': {
    fr: 'La singularité est celle des angles, pas de l’orientation : les quaternions n’en ont pas. Voir',
    en: 'The singularity belongs to the angles, not to the orientation: quaternions have none. See',
  },

  'extract.title': { fr: 'Relire les angles dans une matrice', en: 'Reading the angles back from a matrix' },
  'extract.hint': {
    fr: 'Objet bleu : le premier triplet relu ; fil de fer orange : l’autre. Ils coïncident avec le repère 1.',
    en: 'Blue object: the first triple read back; orange wireframe: the other one. Both coincide with frame 1.',
  },
  'extract.scene': {
    fr: 'le repère 1 et les deux objets posés par les angles relus',
    en: 'frame 1 and the two objects posed by the angles read back',
  },
  'extract.random': { fr: 'Rotation au hasard', en: 'Random rotation' },
  'extract.readback': { fr: 'Ce que le noyau relit dans M', en: 'What the core reads back from M' },
  'extract.rangesProper': {
    fr: 'Intervalles : θ ∈ [0°, 180°], φ et ψ ∈ ]−180°, 180°].',
    en: 'Ranges: θ ∈ [0°, 180°], φ and ψ ∈ (−180°, 180°].',
  },
  'extract.rangesTaitBryan': {
    fr: 'Intervalles : θ ∈ [−90°, 90°], φ et ψ ∈ ]−180°, 180°].',
    en: 'Ranges: θ ∈ [−90°, 90°], φ and ψ ∈ (−180°, 180°].',
  },
  'extract.rebuilds': { fr: 'redonne M à {error} rad près', en: 'rebuilds M within {error} rad' },
  'extract.twoSolutions': {
    fr: 'Hors blocage : exactement deux triplets dans les intervalles, le noyau donne les deux.',
    en: 'Away from the lock: exactly two triples in range, and the core gives both.',
  },
  'extract.locked': {
    fr: 'Blocage de cardan (gimbalLock) : une famille infinie de triplets, tous avec {relation} = {value}. Le noyau choisit {free} = 0.',
    en: 'Gimbal lock (gimbalLock): an infinite family of triples, all with {relation} = {value}. The core picks {free} = 0.',
  },
  'extract.freeAngle': {
    fr: 'Parcourir la famille : {angle} libre',
    en: 'Move along the family: free {angle}',
  },
  'extract.familyMember': { fr: 'Triplet de la famille :', en: 'Triple of the family:' },
};
