/**
 * Interface words of the point-in-frame widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'pointInFrame.title': { fr: 'Les coordonnées d’un point', en: 'The coordinates of a point' },
  'pointInFrame.hint': {
    fr: 'Glisser le point : il se déplace à hauteur constante (Maj + glisser : monter, descendre). Ailleurs : tourner la vue.',
    en: 'Drag the point: it moves at constant height (Shift + drag: up and down). Elsewhere: turn the view.',
  },
  'pointInFrame.coordinateSpoken': {
    fr: 'coordonnée v{n} du point, le long de l’axe {axis}',
    en: 'coordinate v{n} of the point, along the {axis} axis',
  },
  'pointInFrame.legend': { fr: 'Coordonnées de v', en: 'Coordinates of v' },
  'pointInFrame.scene': {
    fr: 'le repère x, y, z, le point v et ses projections sur les axes',
    en: 'the frame x, y, z, the point v and its projections on the axes',
  },
};
