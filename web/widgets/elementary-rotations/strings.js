/**
 * Interface words of the elementary-rotations widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'elementary.title': { fr: 'Les rotations élémentaires', en: 'The elementary rotations' },
  'elementary.about': { fr: 'Rotation autour de l’axe {axis}', en: 'Rotation about the {axis} axis' },
  'elementary.angleSpoken': { fr: 'angle θ{axis} autour de {axis}', en: 'angle θ{axis} about {axis}' },
  'elementary.show': { fr: 'Montrer dans la scène', en: 'Show in the scene' },
  'elementary.scene': {
    fr: 'le repère tourné par la rotation élémentaire choisie',
    en: 'the frame turned by the chosen elementary rotation',
  },
};
