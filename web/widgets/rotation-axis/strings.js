/**
 * Interface words of the rotation-axis widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'rotationAxis.title': {
    fr: 'Toute rotation est un tour autour d’un axe',
    en: 'Every rotation is one turn about one axis',
  },
  'rotationAxis.scene': {
    fr: 'l’objet tourné, trois points marqués, et après votre réponse l’axe de la rotation et les cercles des points',
    en: 'the turned body, three marked points, and after your answer the rotation’s axis and the points’ circles',
  },
  'rotationAxis.hint': {
    fr: 'Glisser sur l’objet : le tourner. Glisser ailleurs : tourner la vue.',
    en: 'Drag the body: turn it. Drag elsewhere: turn the view.',
  },
  'rotationAxis.question': {
    fr: 'Un seul des trois points marqués ne bouge pas sous cette rotation. Lequel ?',
    en: 'Only one of the three marked points does not move under this rotation. Which one?',
  },
  'rotationAxis.axisAngle': {
    fr: 'Axe u = {axis}, angle θ = {angle}',
    en: 'Axis u = {axis}, angle θ = {angle}',
  },
  'rotationAxis.fixed': {
    fr: 'R u − u : écart {error} (l’axe est fixe)',
    en: 'R u − u: off by {error} (the axis is fixed)',
  },
  'rotationAxis.point': {
    fr: '{name} : distance à l’axe {before} avant, {after} après ; déplacement le long de u : {along}',
    en: '{name}: distance to the axis {before} before, {after} after; motion along u: {along}',
  },
  'rotationAxis.identity': {
    fr: 'C’est l’identité : tous les points restent en place, et n’importe quel axe convient.',
    en: 'This is the identity: every point stays put, and any axis will do.',
  },
};
