/**
 * Interface words of the hypersphere-projection widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'hypersphereProjection.title': {
    fr: 'L’hypersphère S³ projetée depuis −1',
    en: 'The hypersphere S³ projected from −1',
  },
  'hypersphereProjection.bodyScene': {
    fr: 'l’objet tourné',
    en: 'the turned body',
  },
  'hypersphereProjection.sphereScene': {
    fr: 'la projection stéréographique de S³ : des rotations tirées au hasard, la tranche de l’angle de l’objet, les points q et −q',
    en: 'the stereographic projection of S³: rotations drawn at random, the slice of the body’s angle, the points q and −q',
  },
  'hypersphereProjection.bodyTitle': { fr: 'L’objet', en: 'The body' },
  'hypersphereProjection.sphereTitle': { fr: 'S³ projetée depuis −1', en: 'S³ projected from −1' },
  'hypersphereProjection.hint': {
    fr: 'Glisser sur l’objet : le tourner. Glisser ailleurs : tourner la vue. Sphère orange : les demi-tours ; en bleu les points où w > 0, en violet ceux où w < 0 ; en vert, la tranche de l’angle de l’objet.',
    en: 'Drag the body: turn it. Drag elsewhere: turn the view. Orange sphere: the half turns; in blue the points where w > 0, in purple those where w < 0; in green, the slice of the body’s angle.',
  },
  'hypersphereProjection.question': {
    fr: 'q est le point de l’objet. Où est −q dans la projection ?',
    en: 'q is the body’s point. Where is −q in the projection?',
  },
  'hypersphereProjection.inside': { fr: 'dans la sphère unité', en: 'inside the unit sphere' },
  'hypersphereProjection.onSphere': { fr: 'sur la sphère unité', en: 'on the unit sphere' },
  'hypersphereProjection.outside': { fr: 'hors de la sphère unité', en: 'outside the unit sphere' },
  'hypersphereProjection.quat': {
    fr: 'q = (w ; x ; y ; z) = {q}, w² + x² + y² + z² = {norm2}',
    en: 'q = (w, x, y, z) = {q}, w² + x² + y² + z² = {norm2}',
  },
  'hypersphereProjection.angle': {
    fr: 'θ = 2 atan2(|v|, w) = {theta}',
    en: 'θ = 2 atan2(|v|, w) = {theta}',
  },
  'hypersphereProjection.point': {
    fr: 'q projeté : p = {p}, |p| = {length}',
    en: 'q projected: p = {p}, |p| = {length}',
  },
  'hypersphereProjection.slice': {
    fr: 'Tranche w = {w} : les rotations de {theta}, projetées sur la sphère de rayon {radius} ; {count} des {total} points tirés en sont à moins de 0,03 en w.',
    en: 'Slice w = {w}: the rotations by {theta}, projected onto the sphere of radius {radius}; {count} of the {total} points drawn are within 0.03 of it in w.',
  },
  'hypersphereProjection.twin': {
    fr: '−q projeté : {p}, |p| = {length} ; |p(q)| × |p(−q)| = {product}. Autour de q et de −q, les mêmes rotations voisines de l’objet.',
    en: '−q projected: {p}, |p| = {length}; |p(q)| × |p(−q)| = {product}. Around q and −q, the same rotations near the body.',
  },
  'hypersphereProjection.atInfinity': {
    fr: '−q = −1 : le pôle de la projection, envoyé à l’infini (l’objet est dans sa position de départ).',
    en: '−q = −1: the pole of the projection, sent to infinity (the body is where it started).',
  },
  'hypersphereProjection.qAtInfinity': {
    fr: 'q = −1 : le pôle de la projection, envoyé à l’infini ; −q = 1 est au centre.',
    en: 'q = −1: the pole of the projection, sent to infinity; −q = 1 is at the centre.',
  },
  'hypersphereProjection.atCentre': {
    fr: '−q = 1 : l’identité, au centre de la projection.',
    en: '−q = 1: the identity, at the centre of the projection.',
  },
};
