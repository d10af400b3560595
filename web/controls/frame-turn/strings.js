/**
 * Interface words of the frame-turn control, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'turn.about': { fr: 'Tourner le repère 1 autour de', en: 'Turn frame 1 about' },
  'turn.kept': {
    fr: 'R′ : l’orientation gardée avant cette rotation (changer d’axe la garde et enchaîne une nouvelle rotation).',
    en: 'R′: the orientation kept before this turn (choosing another axis keeps it and chains a new turn).',
  },
  'turn.chain': {
    fr: 'Changer d’axe garde l’orientation atteinte et enchaîne une nouvelle rotation.',
    en: 'Choosing another axis keeps the orientation reached and chains a new turn.',
  },
  'turn.reset': { fr: 'Revenir au repère 0', en: 'Back to frame 0' },
  'turn.angleSpoken': { fr: 'angle θ dont tourne le repère 1', en: 'angle θ by which frame 1 turns' },
};
