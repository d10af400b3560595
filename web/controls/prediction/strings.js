/**
 * Interface words of the prediction control, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'prediction.ask': {
    fr: 'Choisissez votre réponse : le résultat s’affiche ensuite.',
    en: 'Pick your answer: the result shows next.',
  },
  'prediction.committed': {
    fr: 'Réponse notée. Comparez avec le résultat.',
    en: 'Answer noted. Compare with the result.',
  },
  'prediction.right': {
    fr: 'Bien vu : le résultat vous donne raison.',
    en: 'Well seen: the result agrees with you.',
  },
  'prediction.wrong': {
    fr: 'Pas tout à fait : regardez le résultat pour voir pourquoi.',
    en: 'Not quite: look at the result to see why.',
  },
  'prediction.again': { fr: 'Nouvelle prédiction', en: 'Predict again' },
};
