/**
 * Interface words of the random-rotations widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'randomRotations.title': {
    fr: 'Tirer des rotations au hasard, correctement',
    en: 'Drawing random rotations, done right',
  },
  'randomRotations.sceneBall': {
    fr: 'deux nuages de rotations tirées au hasard, A à gauche et B à droite, chacune placée en θu/π dans la boule de rayon 1',
    en: 'two clouds of random rotations, A on the left and B on the right, each placed at θu/π in the ball of radius 1',
  },
  'randomRotations.sceneS3': {
    fr: 'deux nuages de rotations tirées au hasard, A à gauche et B à droite, sur la moitié w ≥ 0 de S³ projetée par stéréographie (les demi-tours sur la sphère unité)',
    en: 'two clouds of random rotations, A on the left and B on the right, on the half w ≥ 0 of S³ projected stereographically (the half turns on the unit sphere)',
  },
  'randomRotations.hint': {
    fr: 'Glisser : tourner la vue. Chaque point est une rotation.',
    en: 'Drag: turn the view. Each point is a rotation.',
  },
  'randomRotations.view': { fr: 'Vue', en: 'View' },
  'randomRotations.ball': { fr: 'la boule θu/π', en: 'the ball θu/π' },
  'randomRotations.s3': { fr: 'S³ (w ≥ 0), stéréographie', en: 'S³ (w ≥ 0), stereographic' },
  'randomRotations.redraw': { fr: 'Nouveau tirage', en: 'New draw' },
  'randomRotations.draw': {
    fr: 'Tirage n° {seed} : {count} rotations par nuage.',
    en: 'Draw no. {seed}: {count} rotations per cloud.',
  },
  'randomRotations.question': {
    fr: 'L’un des deux nuages est uniforme sur les rotations, l’autre non. Lequel est uniforme ?',
    en: 'One of the two clouds is uniform over the rotations, the other is not. Which one is uniform?',
  },
  'randomRotations.pickBoth': { fr: 'les deux se valent', en: 'both are as good' },
  'randomRotations.euler': {
    fr: '{cloud} : trois angles d’Euler {seq} tirés uniformément (φ et ψ dans [−180°, 180°[, θ dans son intervalle)',
    en: '{cloud}: three Euler angles {seq} drawn uniformly (φ and ψ in [−180°, 180°), θ in its range)',
  },
  'randomRotations.uniform': {
    fr: '{cloud} : uniforme (méthode de Shoemake : un point uniforme de S³)',
    en: '{cloud}: uniform (Shoemake’s method: a uniform point of S³)',
  },
  'randomRotations.histogram': {
    fr: 'Nuage {cloud} : histogramme de l’angle θ de chaque rotation (barres) et densité vraie (1 − cos θ)/π (courbe)',
    en: 'Cloud {cloud}: histogram of the angle θ of each rotation (bars) and the true density (1 − cos θ)/π (curve)',
  },
  'randomRotations.chi': {
    fr: 'χ² = {chi} sur {bins} classes (un tirage uniforme donne environ {dof}, rarement plus de {limit}).',
    en: 'χ² = {chi} over {bins} bins (a uniform draw gives about {dof}, rarely more than {limit}).',
  },
  'randomRotations.small': {
    fr: 'Angles sous 60° : {observed} % du nuage, {expected} % attendus.',
    en: 'Angles below 60°: {observed}% of the cloud, {expected}% expected.',
  },
};
