/**
 * The rotation converter's own strings (web/converter.html, web/converter/): loaded by its page only
 * (web/i18n/strings.js, loadPageStrings), not carried by every page. The two that every page shows (the footer's
 * link, the home page's) are in web/i18n/strings/converter-link.js.
 */
export const STRINGS = {
  'converter.title': { fr: 'Convertisseur de rotations', en: 'Rotation converter' },
  'converter.intro': {
    fr: 'Collez ou tapez une rotation sous n’importe quelle forme : toutes les autres se mettent à jour. Chaque nombre vient du cœur de calcul du cours (C++ compilé en WebAssembly).',
    en: 'Paste or type a rotation in any form: every other one updates. Every number comes from the course’s rotation core (C++ compiled to WebAssembly).',
  },
  'converter.badLink': {
    fr: 'Ce lien contient des valeurs illisibles ({names}) : les valeurs par défaut sont utilisées à la place.',
    en: 'This link holds unreadable values ({names}): the defaults are used instead.',
  },
  'converter.paste.label': { fr: 'Coller une rotation', en: 'Paste a rotation' },
  'converter.paste.hint': {
    fr: 'Quaternion (4 nombres), matrice 3×3 ou 4×4 (9 ou 16 nombres), tableau numpy, glm::quat(w, x, y, z), THREE.Quaternion(x, y, z, w), Eigen::Quaterniond(w, x, y, z)…',
    en: 'Quaternion (4 numbers), 3×3 or 4×4 matrix (9 or 16 numbers), numpy array, glm::quat(w, x, y, z), THREE.Quaternion(x, y, z, w), Eigen::Quaterniond(w, x, y, z)…',
  },
  'converter.switches': { fr: 'Conventions de lecture', en: 'Reading conventions' },
  'converter.order': { fr: 'Ordre du quaternion', en: 'Quaternion order' },
  'converter.order.wxyz': { fr: '[w, x, y, z] (scalaire en premier)', en: '[w, x, y, z] (scalar first)' },
  'converter.order.xyzw': { fr: '[x, y, z, w] (scalaire en dernier)', en: '[x, y, z, w] (scalar last)' },
  'converter.matrixOrder': { fr: 'Ordre de la matrice', en: 'Matrix order' },
  'converter.matrix.row': { fr: 'ligne par ligne', en: 'row by row' },
  'converter.matrix.column': {
    fr: 'colonne par colonne (Matrix4.elements de three.js, GLM)',
    en: 'column by column (three.js Matrix4.elements, GLM)',
  },
  'converter.unit': { fr: 'Angles', en: 'Angles' },
  'converter.unit.deg': { fr: 'degrés', en: 'degrees' },
  'converter.unit.rad': { fr: 'radians', en: 'radians' },
  'converter.copyLink': { fr: 'Copier le lien de cette rotation', en: 'Copy the link to this rotation' },
  'converter.fields': { fr: 'Toutes les formes', en: 'Every form' },
  'converter.field.quaternionWxyz': { fr: 'Quaternion [w, x, y, z]', en: 'Quaternion [w, x, y, z]' },
  'converter.field.quaternionXyzw': { fr: 'Quaternion [x, y, z, w]', en: 'Quaternion [x, y, z, w]' },
  'converter.field.matrixRow': {
    fr: 'Matrice de rotation (ligne par ligne)',
    en: 'Rotation matrix (row by row)',
  },
  'converter.field.matrixColumn': {
    fr: 'Matrice de rotation (colonne par colonne)',
    en: 'Rotation matrix (column by column)',
  },
  'converter.field.matrixHint': {
    fr: '9 nombres, ou 16 pour une matrice 4×4 dont la translation est mise à part.',
    en: '9 numbers, or 16 for a 4×4 matrix whose translation is set apart.',
  },
  'converter.field.axis': { fr: 'Axe (normalisé)', en: 'Axis (normalised)' },
  'converter.field.angle': { fr: 'Angle ({unit})', en: 'Angle ({unit})' },
  'converter.field.rotationVector': {
    fr: 'Vecteur rotation θu (radians)',
    en: 'Rotation vector θu (radians)',
  },
  'converter.field.gibbs': {
    fr: 'Vecteur de Gibbs tan(θ/2) u',
    en: 'Gibbs vector tan(θ/2) u',
  },
  'converter.field.mrp': {
    fr: 'Paramètres de Rodrigues modifiés tan(θ/4) u',
    en: 'Modified Rodrigues parameters tan(θ/4) u',
  },
  'converter.field.eulerConvention': { fr: 'Convention d’Euler', en: 'Euler convention' },
  'converter.field.euler': { fr: 'Angles d’Euler ({unit})', en: 'Euler angles ({unit})' },
  'converter.kind.intrinsic': { fr: 'intrinsèque', en: 'intrinsic' },
  'converter.kind.extrinsic': { fr: 'extrinsèque', en: 'extrinsic' },
  'converter.view': {
    fr: 'Le repère fixe 0 et le corps avec son repère 1, tourné par la rotation',
    en: 'The fixed frame 0 and the body with its frame 1, turned by the rotation',
  },
  'converter.viewHint': {
    fr: 'Repère 0 en transparence, repère 1 et le corps tournés. Faites glisser pour changer de point de vue.',
    en: 'Frame 0 faded, frame 1 and the body turned. Drag to change the point of view.',
  },
  'converter.allEuler': { fr: 'Les 24 conventions d’Euler', en: 'The 24 Euler conventions' },
  'converter.allEulerHint': {
    fr: 'Intrinsèque ABC (a, b, c) = R_A(a) R_B(b) R_C(c), autour des axes mobiles ; extrinsèque ABC (a, b, c) = R_C(c) R_B(b) R_A(a), autour des axes fixes. Angle du milieu dans [0, 180°] (Euler propre) ou [−90°, 90°] (Tait–Bryan).',
    en: 'Intrinsic ABC (a, b, c) = R_A(a) R_B(b) R_C(c), about the moving axes; extrinsic ABC (a, b, c) = R_C(c) R_B(b) R_A(a), about the fixed axes. Middle angle in [0, 180°] (proper Euler) or [−90°, 90°] (Tait–Bryan).',
  },
  'converter.convention': { fr: 'Convention', en: 'Convention' },
  'converter.angles': { fr: 'Angles ({unit})', en: 'Angles ({unit})' },
  'converter.locked': { fr: 'blocage de cardan', en: 'gimbal lock' },
  'converter.libraries': {
    fr: 'La même rotation dans chaque bibliothèque',
    en: 'The same rotation in each library',
  },
  'converter.librariesHint': {
    fr: 'Conventions vérifiées par les tests contre scipy {scipy} (numpy {numpy}), GLM {glm}, Eigen {eigen} et three.js (celui du site). Unity et ROS ne s’installent pas ici : leurs lignes suivent la documentation, la convention RPY de ROS étant vérifiée à travers scipy.',
    en: 'Conventions checked by tests against scipy {scipy} (numpy {numpy}), GLM {glm}, Eigen {eigen} and three.js (the site’s own). Unity and ROS cannot be installed here: their lines follow the documentation, ROS’s RPY convention being checked through scipy.',
  },
  'converter.lib.scipy': {
    fr: 'from_quat et as_quat : scalaire en dernier par défaut, en premier avec scalar_first=True. from_euler : MAJUSCULES = intrinsèque, minuscules = extrinsèque, angles dans l’ordre des lettres. Ici {seq} {kind}.',
    en: 'from_quat and as_quat: scalar last by default, first with scalar_first=True. from_euler: UPPER case = intrinsic, lower case = extrinsic, angles in the order of the letters. Here {seq} {kind}.',
  },
  'converter.lib.three': {
    fr: 'Quaternion(x, y, z, w) : scalaire en dernier. Euler : ordres intrinsèques seulement, et les trois arguments sont les angles autour de x, y et z quel que soit l’ordre ({seq} {kind} écrit comme l’ordre intrinsèque équivalent). Matrix4.elements est colonne par colonne. Radians.',
    en: 'Quaternion(x, y, z, w): scalar last. Euler: intrinsic orders only, and the three arguments are the angles about x, y and z whatever the order ({seq} {kind} written as the equivalent intrinsic order). Matrix4.elements is column by column. Radians.',
  },
  'converter.lib.threeNoProper': {
    fr: 'three.js n’a pas de séquence d’Euler propre ({seq} {kind}) : son Euler est donné en ZYX intrinsèque. Quaternion(x, y, z, w) : scalaire en dernier. Matrix4.elements est colonne par colonne. Radians.',
    en: 'three.js has no proper Euler sequence ({seq} {kind}): its Euler is given as intrinsic ZYX. Quaternion(x, y, z, w): scalar last. Matrix4.elements is column by column. Radians.',
  },
  'converter.lib.glm': {
    fr: 'Le constructeur glm::dquat(w, x, y, z) prend le scalaire en premier, mais la mémoire (q[0] … q[3]) est x, y, z, w. eulerAngleABC(a, b, c) = R_A(a) R_B(b) R_C(c) : intrinsèque ({seq} {kind} écrit ainsi). angleAxis veut un axe unitaire. Matrices colonne par colonne, m[colonne][ligne]. Radians.',
    en: 'The constructor glm::dquat(w, x, y, z) takes the scalar first, but memory (q[0] … q[3]) is x, y, z, w. eulerAngleABC(a, b, c) = R_A(a) R_B(b) R_C(c): intrinsic ({seq} {kind} written so). angleAxis wants a unit axis. Matrices column by column, m[column][row]. Radians.',
  },
  'converter.lib.eigen': {
    fr: 'Quaterniond(w, x, y, z) prend le scalaire en premier, coeffs() rend x, y, z, w. Un produit d’AngleAxisd est intrinsèque ({seq} {kind} écrit ainsi). eulerAngles(i, j, k) relit en intrinsèque, le premier angle dans [0, π] : un autre triplet que celui du tableau, pour la même matrice. Radians.',
    en: 'Quaterniond(w, x, y, z) takes the scalar first, coeffs() returns x, y, z, w. A product of AngleAxisd is intrinsic ({seq} {kind} written so). eulerAngles(i, j, k) reads back intrinsic, its first angle in [0, π]: another triple than the table’s, for the same matrix. Radians.',
  },
  'converter.lib.ros': {
    fr: 'tf2::Quaternion(x, y, z, w) : scalaire en dernier. setRPY(roulis, tangage, lacet) tourne autour des axes fixes x, puis y, puis z : XYZ extrinsèque, quelle que soit la convention choisie ici. Radians.',
    en: 'tf2::Quaternion(x, y, z, w): scalar last. setRPY(roll, pitch, yaw) turns about the fixed axes x, then y, then z: extrinsic XYZ, whatever convention is chosen here. Radians.',
  },
  'converter.lib.unity': {
    fr: 'Unity est en main gauche, y vers le haut : ses axes (x, y, z) sont ici (x, z, y), et le quaternion [w, x, y, z] y devient Quaternion(−x, −z, −y, w). Quaternion.Euler(x, y, z) tourne autour de z, puis x, puis y (axes fixes), en degrés. Non vérifié contre Unity (pas installable ici), seulement par le calcul.',
    en: 'Unity is left-handed, y up: its axes (x, y, z) are (x, z, y) here, and the quaternion [w, x, y, z] becomes Quaternion(−x, −z, −y, w) there. Quaternion.Euler(x, y, z) turns about z, then x, then y (fixed axes), in degrees. Not checked against Unity (not installable here), by the mathematics only.',
  },
  'converter.copy': { fr: 'Copier', en: 'Copy' },
  'converter.copied': { fr: 'Copié', en: 'Copied' },
  'converter.copyFailed': {
    fr: 'Copie impossible ici : sélectionnez le texte et copiez-le au clavier.',
    en: 'Cannot copy here: select the text and copy it with the keyboard.',
  },
  'converter.paste.empty': { fr: 'Le champ est vide.', en: 'The field is empty.' },
  'converter.paste.tooLong': {
    fr: 'Trop long : {max} caractères au plus.',
    en: 'Too long: {max} characters at most.',
  },
  'converter.paste.unclosedCall': {
    fr: 'La parenthèse de l’appel n’est pas fermée.',
    en: 'The call’s parenthesis is not closed.',
  },
  'converter.paste.noNumber': { fr: 'Aucun nombre trouvé.', en: 'No number found.' },
  'converter.paste.badNumber': {
    fr: 'Le nombre n° {index} (« {text} ») est illisible :',
    en: 'Number {index} (“{text}”) cannot be read:',
  },
  'converter.paste.ragged': {
    fr: 'Les lignes n’ont pas le même nombre de valeurs ({counts}).',
    en: 'The rows do not have the same number of values ({counts}).',
  },
  'converter.input.count': {
    fr: 'Il faut {want} nombres ici, pas {got}.',
    en: 'This needs {want} numbers, not {got}.',
  },
  'converter.input.threeNumbers': {
    fr: '3 nombres peuvent être un vecteur rotation, un axe ou des angles d’Euler : collez-les dans le champ qui leur correspond, plus bas.',
    en: '3 numbers can be a rotation vector, an axis or Euler angles: paste them into the field they belong to, below.',
  },
  'converter.input.pasteCount': {
    fr: '{got} nombres : une rotation s’écrit avec 4 nombres (quaternion), 9 (matrice 3×3) ou 16 (matrice 4×4).',
    en: '{got} numbers: a rotation is written with 4 numbers (quaternion), 9 (3×3 matrix) or 16 (4×4 matrix).',
  },
  'converter.input.zeroAxis': { fr: 'L’axe ne peut pas être nul.', en: 'The axis cannot be zero.' },
  'converter.input.zeroQuaternion': {
    fr: 'Le quaternion nul n’est pas une rotation.',
    en: 'The zero quaternion is not a rotation.',
  },
  'converter.input.notRigid': {
    fr: 'La dernière ligne d’une matrice 4×4 rigide est 0 0 0 1, pas {row}.',
    en: 'The last row of a rigid 4×4 matrix is 0 0 0 1, not {row}.',
  },
  'converter.input.singular': {
    fr: 'Cette matrice est singulière (déterminant nul) : aucune rotation n’en est proche de façon unique.',
    en: 'This matrix is singular (zero determinant): no rotation is uniquely nearest to it.',
  },
  'converter.input.oneAngle': { fr: 'Un seul angle ici.', en: 'One angle only here.' },
  'converter.input.core': {
    fr: 'Le cœur de calcul refuse cette valeur : {message}',
    en: 'The rotation core refuses this value: {message}',
  },
  'converter.note.normalised': {
    fr: 'Norme {norm}, pas 1 : le quaternion a été normalisé.',
    en: 'Norm {norm}, not 1: the quaternion was normalised.',
  },
  'converter.note.notRotation': {
    fr: 'Ce n’est pas une rotation (‖MᵀM − I‖ = {orthogonality}, det M = {determinant}) : la rotation la plus proche est utilisée.',
    en: 'This is not a rotation (‖MᵀM − I‖ = {orthogonality}, det M = {determinant}): the nearest rotation is used.',
  },
  'converter.note.reflection': {
    fr: 'Déterminant négatif ({determinant}) : c’est une réflexion, pas une rotation (‖MᵀM − I‖ = {orthogonality}). La rotation la plus proche est utilisée.',
    en: 'Negative determinant ({determinant}): this is a reflection, not a rotation (‖MᵀM − I‖ = {orthogonality}). The nearest rotation is used.',
  },
  'converter.note.translation': {
    fr: 'Translation mise à part : ({translation}).',
    en: 'Translation set apart: ({translation}).',
  },
  'converter.note.knownOrder': {
    fr: 'Lu comme {source} : {order}.',
    en: 'Read as {source}: {order}.',
  },
  'converter.doubt.text': {
    fr: 'Ordre douteux : lu dans l’autre ordre, ce quaternion est une rotation plus petite. Les deux lectures côte à côte :',
    en: 'Order in doubt: read in the other order, this quaternion is a smaller rotation. Both readings side by side:',
  },
  'converter.doubt.reading': {
    fr: '{angle} {unit} autour de ({axis})',
    en: '{angle} {unit} about ({axis})',
  },
  'converter.doubt.chosen': { fr: 'La lecture affichée.', en: 'The reading shown.' },
  'converter.doubt.use': { fr: 'Utiliser cette lecture', en: 'Use this reading' },
  'converter.edge.halfTurn': {
    fr: 'Demi-tour (θ = 180°) : l’axe a deux signes, ({axis}) et son opposé donnent la même rotation.',
    en: 'Half turn (θ = 180°): the axis has two signs, ({axis}) and its opposite give the same rotation.',
  },
  'converter.edge.gibbsInfinite': {
    fr: 'Le vecteur de Gibbs est infini pour un demi-tour.',
    en: 'The Gibbs vector is infinite for a half turn.',
  },
  'converter.edge.lock.sum': {
    fr: 'Blocage de cardan en {seq} {kind} : seule la somme des angles extrêmes est fixée, il y a une infinité de triplets.',
    en: 'Gimbal lock in {seq} {kind}: only the sum of the outer angles is fixed, there are infinitely many triples.',
  },
  'converter.edge.lock.difference': {
    fr: 'Blocage de cardan en {seq} {kind} : seule la différence des angles extrêmes est fixée, il y a une infinité de triplets.',
    en: 'Gimbal lock in {seq} {kind}: only the difference of the outer angles is fixed, there are infinitely many triples.',
  },
  'converter.edge.otherTriple': {
    fr: 'L’autre triplet de la même rotation dans cette convention : ({angles}) {unit}.',
    en: 'The other triple of the same rotation in this convention: ({angles}) {unit}.',
  },
  'converter.edge.lockFamily': {
    fr: 'Par exemple aussi ({first}) et ({second}) {unit}.',
    en: 'For example also ({first}) and ({second}) {unit}.',
  },
};
