/**
 * Interface words of the rotation-globe widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'rotationGlobe.title': {
    fr: 'Le globe des rotations de la diapositive',
    en: 'The slide’s globe of rotations',
  },
  'rotationGlobe.bodyScene': {
    fr: 'l’objet tourné de θ autour de l’axe u',
    en: 'the body turned by θ about the axis u',
  },
  'rotationGlobe.globeScene': {
    fr: 'le globe : pôle Nord l’identité, parallèles des rotations de même angle, méridiens des axes, et le point de la rotation',
    en: 'the globe: North pole the identity, parallels of rotations of equal angle, meridians of axes, and the rotation’s point',
  },
  'rotationGlobe.bodyTitle': { fr: 'L’objet', en: 'The body' },
  'rotationGlobe.globeTitle': { fr: 'Son point sur le globe', en: 'Its point on the globe' },
  'rotationGlobe.hint': {
    fr: 'Glisser : tourner la vue. En orange, l’équateur : les demi-tours. En haut R⁺ (moins de 180°), en bas R⁻.',
    en: 'Drag: turn the view. In orange, the equator: the half turns. Above R⁺ (less than 180°), below R⁻.',
  },
  'rotationGlobe.angleLabel': {
    fr: 'angle de la rotation, de 0° à 360°',
    en: 'angle of the rotation, from 0° to 360°',
  },
  'rotationGlobe.angleSpoken': {
    fr: 'angle thêta de la rotation',
    en: 'angle theta of the rotation',
  },
  'rotationGlobe.azimuth': {
    fr: 'direction de l’axe u dans le plan z = 0',
    en: 'direction of the axis u in the plane z = 0',
  },
  'rotationGlobe.azimuthSpoken': {
    fr: 'direction phi de l’axe',
    en: 'direction phi of the axis',
  },
  'rotationGlobe.question': {
    fr: 'Faites croître θ. Où sera la rotation d’un tour complet, θ = 360° ?',
    en: 'Make θ grow. Where will the rotation by one full turn, θ = 360°, be?',
  },
  'rotationGlobe.north': { fr: 'au pôle Nord', en: 'at the North pole' },
  'rotationGlobe.equator': { fr: 'sur l’équateur', en: 'on the equator' },
  'rotationGlobe.south': { fr: 'au pôle Sud', en: 'at the South pole' },
  'rotationGlobe.quat': {
    fr: 'q = (w ; x ; y ; z) = {q}',
    en: 'q = (w, x, y, z) = {q}',
  },
  'rotationGlobe.point': {
    fr: 'Point du globe (w ; x ; y) = {point}, à {polar} du pôle Nord : θ = 2 × {polar} = {theta}',
    en: 'Point of the globe (w, x, y) = {point}, {polar} from the North pole: θ = 2 × {polar} = {theta}',
  },
  'rotationGlobe.south360': {
    fr: 'Un tour complet est au pôle Sud, q = {q} : c’est l’identité, comme le pôle Nord (angle entre les deux rotations : {gap}).',
    en: 'One full turn is at the South pole, q = {q}: it is the identity, like the North pole (angle between the two rotations: {gap}).',
  },
  'rotationGlobe.twin': {
    fr: 'Le point opposé −q = {q} est la même rotation : θ′ = {other} autour de −u (angle entre les deux rotations : {gap}).',
    en: 'The opposite point −q = {q} is the same rotation: θ′ = {other} about −u (angle between the two rotations: {gap}).',
  },
};
