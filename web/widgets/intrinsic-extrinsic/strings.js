/**
 * Interface words of the intrinsic-extrinsic widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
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
  'ie.stepAbout': { fr: 'autour de {axis} de {angle} : {product}', en: 'about {axis} by {angle}: {product}' },
  'ie.between': {
    fr: 'Écart entre les deux orientations : {angle}',
    en: 'Angle between the two orientations: {angle}',
  },
  'ie.hint': {
    fr: 'Flèche orange : l’axe du pas en cours. Objet gris pâle : l’orientation finale. Glisser : tourner la vue.',
    en: 'Orange arrow: the axis of the current step. Pale grey object: the final orientation. Drag: turn the view.',
  },
};
