/**
 * Interface strings of the first lesson's widgets (frames-cosine), merged into the site's table by
 * web/i18n/strings.js. Lesson prose is in lessons/frames-cosine/, not here.
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'coordinate.empty': { fr: 'Entrez un nombre.', en: 'Type a number.' },
  'coordinate.invalid': {
    fr: '« {text} » n’est pas un nombre : entrez par exemple 1,5 ou -0.25.',
    en: '“{text}” is not a number: type for example 1.5 or -0.25.',
  },
  'coordinate.range': {
    fr: 'La coordonnée doit être comprise entre {min} et {max}.',
    en: 'The coordinate must be between {min} and {max}.',
  },
  'coordinate.unit': { fr: 'coordonnée', en: 'coordinate' },

  'handedness.title': { fr: 'Repère direct ou indirect', en: 'Right-handed or left-handed' },
  'handedness.flipLegend': { fr: 'Inverser un axe', en: 'Flip an axis' },
  'handedness.flip': { fr: 'inverser {axis}', en: 'flip {axis}' },
  'handedness.scene': {
    fr: 'le repère x, y, z et le produit vectoriel x × y (flèche jaune)',
    en: 'the frame x, y, z and the cross product x × y (yellow arrow)',
  },
  'handedness.right': {
    fr: 'Repère direct (main droite) : det = {det}',
    en: 'Right-handed frame: det = {det}',
  },
  'handedness.left': {
    fr: 'Repère indirect (main gauche) : det = {det}',
    en: 'Left-handed frame: det = {det}',
  },
  'handedness.noFlip': {
    fr: 'Aucun axe inversé : le repère du cours.',
    en: 'No axis flipped: the course’s frame.',
  },
  'handedness.oneFlip': {
    fr: 'Un axe inversé : l’image du repère dans un miroir, aucune rotation n’y mène.',
    en: 'One axis flipped: the frame’s mirror image, which no rotation reaches.',
  },
  'handedness.twoFlips': {
    fr: 'Deux axes inversés : un demi-tour autour de {axis}, une vraie rotation.',
    en: 'Two axes flipped: a half-turn about {axis}, a genuine rotation.',
  },
  'handedness.threeFlips': {
    fr: 'Trois axes inversés : un demi-tour suivi d’un miroir, encore indirect.',
    en: 'Three axes flipped: a half-turn and a mirror, left-handed again.',
  },

  'pointInFrame.title': { fr: 'Les coordonnées d’un point', en: 'The coordinates of a point' },
  'pointInFrame.hint': {
    fr: 'Glisser le point : il se déplace à hauteur constante (Maj + glisser : monter, descendre). Ailleurs : tourner la vue.',
    en: 'Drag the point: it moves at constant height (Shift + drag: up and down). Elsewhere: turn the view.',
  },
  'pointInFrame.legend': { fr: 'Coordonnées de v', en: 'Coordinates of v' },
  'pointInFrame.scene': {
    fr: 'le repère x, y, z, le point v et ses projections sur les axes',
    en: 'the frame x, y, z, the point v and its projections on the axes',
  },

  'cosine.title': { fr: 'La forme en cosinus de ⁰R₁', en: 'The cosine form of ⁰R₁' },
  'cosine.how': {
    fr: 'Survolez, touchez ou sélectionnez au clavier (Tab, puis les flèches) un coefficient : ligne r = axe r du repère 0, colonne c = axe c du repère 1.',
    en: 'Hover, tap or focus with the keyboard (Tab, then the arrow keys) an entry: row r = axis r of frame 0, column c = axis c of frame 1.',
  },
  'cosine.entry': {
    fr: 'Ligne {r}, colonne {c} : {a} · {b} = cos {angle}° = {value}',
    en: 'Row {r}, column {c}: {a} · {b} = cos {angle}° = {value}',
  },
  'cosine.rows': {
    fr: 'La ligne {r} donne les coordonnées de {a} dans le repère 1 ; la colonne {c} celles de {b} dans le repère 0.',
    en: 'Row {r} gives the coordinates of {a} in frame 1; column {c} those of {b} in frame 0.',
  },
  'cosine.scene': {
    fr: 'le repère 0, le repère 1, et l’angle entre les deux axes du coefficient choisi',
    en: 'frame 0, frame 1, and the angle between the two axes of the chosen entry',
  },

  'twoFrames.title': { fr: 'Un point, deux repères', en: 'One point, two frames' },
  'twoFrames.preset': {
    fr: 'Repère de l’étape 2 : i₁ = j₀, j₁ = k₀, k₁ = i₀',
    en: 'Frame of step 2: i₁ = j₀, j₁ = k₀, k₁ = i₀',
  },
  'twoFrames.in1': { fr: 'p¹ : coordonnées dans le repère 1', en: 'p¹: coordinates in frame 1' },
  'twoFrames.in0': { fr: 'p⁰ : coordonnées dans le repère 0', en: 'p⁰: coordinates in frame 0' },
  'twoFrames.projections': { fr: 'Projections dessinées', en: 'Projections drawn' },
  'twoFrames.showBoth': { fr: 'sur les deux repères', en: 'on both frames' },
  'twoFrames.show1': { fr: 'sur le repère 1', en: 'on frame 1' },
  'twoFrames.show0': { fr: 'sur le repère 0', en: 'on frame 0' },
  'twoFrames.scene': {
    fr: 'le repère 0, le repère 1 et le point P projeté sur leurs axes',
    en: 'frame 0, frame 1 and the point P projected on their axes',
  },

  'inverse.title': { fr: 'L’inverse est la transposée', en: 'The inverse is the transpose' },
  'inverse.swap': { fr: 'Échanger les rôles des repères', en: 'Swap the roles of the frames' },
  'inverse.swapBack': { fr: 'Revenir au repère 0', en: 'Back to frame 0' },
  'inverse.seenFrom0': {
    fr: 'Vu du repère 0 : le repère 1 est tourné par ⁰R₁.',
    en: 'Seen from frame 0: frame 1 is turned by ⁰R₁.',
  },
  'inverse.seenFrom1': {
    fr: 'Vu du repère 1 : le repère 0 est tourné par ¹R₀ = ⁰R₁ᵀ.',
    en: 'Seen from frame 1: frame 0 is turned by ¹R₀ = ⁰R₁ᵀ.',
  },
  'inverse.columns01': {
    fr: 'Colonnes : les axes {axes} du repère 1 écrits dans le repère 0.',
    en: 'Columns: frame 1’s axes {axes} written in frame 0.',
  },
  'inverse.columns10': {
    fr: 'Colonnes : les axes {axes} du repère 0 écrits dans le repère 1 ; ce sont les lignes de ⁰R₁.',
    en: 'Columns: frame 0’s axes {axes} written in frame 1; they are the rows of ⁰R₁.',
  },
  'inverse.defect': {
    fr: '‖⁰R₁ᵀ ⁰R₁ − I‖ = {orth}, det = {det} : la transposée est l’inverse.',
    en: '‖⁰R₁ᵀ ⁰R₁ − I‖ = {orth}, det = {det}: the transpose is the inverse.',
  },
  'inverse.scene': {
    fr: 'le repère 0 et le repère 1, vus de l’un ou de l’autre',
    en: 'frame 0 and frame 1, seen from one or the other',
  },

  'order.title': { fr: 'L’ordre compte', en: 'Order matters' },
  'order.first': { fr: 'Facteur de gauche', en: 'Left factor' },
  'order.second': { fr: 'Facteur de droite', en: 'Right factor' },
  'order.stage': { fr: 'Montrer', en: 'Show' },
  'order.stage0': { fr: 'avant', en: 'before' },
  'order.stage1': { fr: 'après la première rotation', en: 'after the first rotation' },
  'order.stage2': { fr: 'après les deux', en: 'after both' },
  'order.image': {
    fr: 'D’abord {first}, puis {then} : i₀ ↦ {image}',
    en: 'First {first}, then {then}: i₀ ↦ {image}',
  },
  'order.same': {
    fr: 'Les deux produits sont égaux : ces deux rotations commutent.',
    en: 'The two products are equal: these two rotations commute.',
  },
  'order.apart': {
    fr: 'Les deux résultats diffèrent d’une rotation de {angle}°.',
    en: 'The two results differ by a rotation of {angle}°.',
  },
  'order.scene': {
    fr: 'le même objet tourné par les deux produits, côte à côte',
    en: 'the same object turned by the two products, side by side',
  },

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
    fr: 'M est remplacée par M(MᵀM)^(−1/2), la rotation la plus proche.',
    en: 'M was replaced by M(MᵀM)^(−1/2), the nearest rotation.',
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

  'matrixInput.empty': {
    fr: 'Ligne {r}, colonne {c} : case vide.',
    en: 'Row {r}, column {c}: empty.',
  },
  'matrixInput.invalid': {
    fr: 'Ligne {r}, colonne {c} : « {text} » n’est pas un nombre.',
    en: 'Row {r}, column {c}: “{text}” is not a number.',
  },
};
