/**
 * Interface words of the quaternion-table widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'quaternionTable.title': {
    fr: 'Des complexes aux quaternions : e^(iθ), puis la table de 1, i, j, k',
    en: 'From complex numbers to quaternions: e^(iθ), then the table of 1, i, j, k',
  },
  'quaternionTable.scene': {
    fr: 'l’objet tourné par l’unité ou le produit choisi',
    en: 'the body turned by the unit or the product chosen',
  },
  'quaternionTable.hint': {
    fr: 'L’objet montre la rotation du quaternion choisi. Glisser : tourner la vue.',
    en: 'The body shows the rotation of the quaternion chosen. Drag: turn the view.',
  },
  'quaternionTable.plane': {
    fr: 'le plan complexe : z en noir, e^(iθ) z en bleu, et l’arc de l’angle θ',
    en: 'the complex plane: z in black, e^(iθ) z in blue, and the arc of the angle θ',
  },
  'quaternionTable.planeHeading': { fr: 'Une rotation du plan', en: 'A rotation of the plane' },
  'quaternionTable.complex': {
    fr: 'e^(iθ) = cos θ + i sin θ = {e}\nz = {z}\ne^(iθ) z = {image} ; |z| = {before}, |e^(iθ) z| = {after}',
    en: 'e^(iθ) = cos θ + i sin θ = {e}\nz = {z}\ne^(iθ) z = {image}; |z| = {before}, |e^(iθ) z| = {after}',
  },
  'quaternionTable.tableHeading': {
    fr: 'La table de Hamilton : ligne a, colonne b, la case est a b',
    en: 'Hamilton’s table: row a, column b, the cell is a b',
  },
  'quaternionTable.cellSpoken': { fr: 'produit {a} fois {b}', en: 'product {a} times {b}' },
  'quaternionTable.progress': {
    fr: '{right} cases justes sur 16',
    en: '{right} cells right out of 16',
  },
  'quaternionTable.show': { fr: 'Voir la rotation de :', en: 'See the rotation of:' },
  'quaternionTable.rotation': {
    fr: '{name} = {q} : rotation de {angle} autour de {axis}',
    en: '{name} = {q}: rotation by {angle} about {axis}',
  },
  'quaternionTable.identity': {
    fr: '{name} = {q} : l’identité, aucune rotation',
    en: '{name} = {q}: the identity, no rotation',
  },
  'quaternionTable.question': { fr: 'i j = k. Que vaut j i ?', en: 'i j = k. What is j i?' },
  'quaternionTable.jiResult': {
    fr: 'j i = {ji} et i j = {ij} : deux quaternions opposés, mais la même rotation, un demi-tour autour de z.',
    en: 'j i = {ji} and i j = {ij}: two opposite quaternions, but the same rotation, a half turn about z.',
  },
};
