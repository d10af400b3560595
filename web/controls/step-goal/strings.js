/**
 * Interface words of the step-goal control, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'goal.label': { fr: 'Objectif :', en: 'Goal:' },
  'goal.todo': { fr: 'à faire', en: 'to do' },
  'goal.done': { fr: '✓ fait', en: '✓ done' },
};
