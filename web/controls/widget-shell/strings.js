/**
 * Interface words of the widget-shell control, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'scene.label': { fr: 'Scène 3-D : {what}', en: '3-D scene: {what}' },
  'scene.hint': { fr: 'Glisser : tourner la vue. Molette : zoom.', en: 'Drag: turn the view. Wheel: zoom.' },
  'scene.hintDragBody': {
    fr: 'Glisser sur l’objet : tourner le repère 1. Ailleurs : tourner la vue.',
    en: 'Drag on the object: turn frame 1. Elsewhere: turn the view.',
  },
};
