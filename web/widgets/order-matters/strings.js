/**
 * Interface words of the order-matters widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'order.title': { fr: 'L’ordre compte', en: 'Order matters' },
  'order.angleSpoken': {
    fr: 'angle θ des deux rotations, autour de x et de y',
    en: 'angle θ of both rotations, about x and about y',
  },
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
};
