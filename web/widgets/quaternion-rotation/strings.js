/**
 * Interface words of the quaternion-rotation widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'quaternionRotation.title': {
    fr: 'Tourner un point par p′ = q p q*',
    en: 'Turning a point by p′ = q p q*',
  },
  'quaternionRotation.scene': {
    fr: 'le point p, son image p′, le chemin de p à p′ et l’axe u',
    en: 'the point p, its image p′, the path from p to p′ and the axis u',
  },
  'quaternionRotation.hint': {
    fr: 'Orange : l’axe u ; noir : p ; gris : la partie vectorielle de q p ; bleu : p′ et son chemin. Glisser : tourner la vue.',
    en: 'Orange: the axis u; black: p; grey: the vector part of q p; blue: p′ and its path. Drag: turn the view.',
  },
  'quaternionRotation.point': { fr: 'Le point p', en: 'The point p' },
  'quaternionRotation.center': { fr: 'Le centre c', en: 'The centre c' },
  'quaternionRotation.pSpoken': {
    fr: 'coordonnée {component} du point p',
    en: 'coordinate {component} of the point p',
  },
  'quaternionRotation.cSpoken': {
    fr: 'coordonnée {component} du centre c',
    en: 'coordinate {component} of the centre c',
  },
  'quaternionRotation.aboutCenter': {
    fr: 'Tourner autour de l’axe qui passe par c : c + q (p − c) q*',
    en: 'Turn about the axis through c: c + q (p − c) q*',
  },
  'quaternionRotation.q': {
    fr: 'q = [cos {half}°, sin {half}° u] = {q}, u = {u}',
    en: 'q = [cos {half}°, sin {half}° u] = {q}, u = {u}',
  },
  'quaternionRotation.qp': {
    fr: '{which} = {qp} : partie scalaire {scalar}, ce n’est pas un point',
    en: '{which} = {qp}: scalar part {scalar}, this is no point',
  },
  'quaternionRotation.image': {
    fr: 'q p q* = {qpq} : un quaternion pur, p′ = {image}',
    en: 'q p q* = {qpq}: a pure quaternion, p′ = {image}',
  },
  'quaternionRotation.imageCenter': {
    fr: 'q (p − c) q* = {qpq}, p′ = c + q (p − c) q* = {image}',
    en: 'q (p − c) q* = {qpq}, p′ = c + q (p − c) q* = {image}',
  },
  'quaternionRotation.lengths': {
    fr: 'Longueur avant : {before} ; après : {after}',
    en: 'Length before: {before}; after: {after}',
  },
  'quaternionRotation.question': {
    fr: 'Remplaçons q par −q. Où va p ?',
    en: 'Replace q by −q. Where does p go?',
  },
  'quaternionRotation.same': { fr: 'au même point p′', en: 'to the same point p′' },
  'quaternionRotation.opposite': { fr: 'au point opposé −p′', en: 'to the opposite point −p′' },
  'quaternionRotation.reverse': { fr: 'tourné de −θ', en: 'turned by −θ' },
  'quaternionRotation.useMinusQ': { fr: 'Tourner par −q', en: 'Turn by −q' },
  'quaternionRotation.negatedImage': {
    fr: '−q = {q} envoie p en {image}, à {gap} de p′',
    en: '−q = {q} sends p to {image}, {gap} from p′',
  },
};
