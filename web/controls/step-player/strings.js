/**
 * Interface words of the step-player control, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'stepPlayer.playback': { fr: 'Animation pas à pas', en: 'Step-by-step animation' },
  'stepPlayer.play': { fr: 'Lire', en: 'Play' },
  'stepPlayer.pause': { fr: 'Pause', en: 'Pause' },
  'stepPlayer.toStart': { fr: 'Début', en: 'Start' },
  'stepPlayer.stepBack': { fr: 'Pas précédent', en: 'Step back' },
  'stepPlayer.stepForward': { fr: 'Pas suivant', en: 'Next step' },
  'stepPlayer.stepsDone': { fr: '{done} pas sur {total} effectués', en: '{done} of {total} steps done' },
  'stepPlayer.stepMoving': { fr: 'Pas {n} sur {total} en cours', en: 'Step {n} of {total} under way' },
};
