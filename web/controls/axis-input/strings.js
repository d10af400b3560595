/**
 * Interface words of the axis-input control, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'axisInput.legend': { fr: 'Axe u (ramené à la longueur 1)', en: 'Axis u (scaled to length 1)' },
  'axisInput.zero': {
    fr: 'Le vecteur nul n’a pas de direction : ce n’est pas un axe. L’axe précédent est conservé.',
    en: 'The zero vector has no direction: it is not an axis. The previous axis is kept.',
  },
  'axisInput.coordinateSpoken': {
    fr: 'coordonnée {component} de l’axe u{index}',
    en: '{component} coordinate of the axis u{index}',
  },
};
