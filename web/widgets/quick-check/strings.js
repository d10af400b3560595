/**
 * Interface words of the quick-check widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'quick.title': { fr: 'Question éclair', en: 'Quick check' },
  'quick.scene': {
    fr: 'le repère 0 et le vecteur suivi ; après votre réponse, le repère déplacé et l’image du vecteur',
    en: 'frame 0 and the vector followed; once you answer, the moved frame and the vector’s image',
  },
  'quick.sceneMatrix': {
    fr: 'le repère 0 ; après votre réponse, ce que la matrice fait de ses axes',
    en: 'frame 0; once you answer, what the matrix does to its axes',
  },
  'quick.hint': {
    fr: 'Répondez d’abord : la scène montre ensuite le repère déplacé.',
    en: 'Answer first: the scene then shows the moved frame.',
  },
  'quick.image': { fr: 'Où va {v} sous {R} ?', en: 'Where does {v} go under {R}?' },
  'quick.imageResult': {
    fr: '{R} {v} = {image}, c’est-à-dire {name}.',
    en: '{R} {v} = {image}, that is {name}.',
  },
  'quick.isRotation': { fr: 'Cette matrice M est-elle une rotation ?', en: 'Is this matrix M a rotation?' },
  'quick.yes': { fr: 'Oui', en: 'Yes' },
  'quick.no': { fr: 'Non', en: 'No' },
  'quick.rotationResult': {
    fr: 'det M = {det}, ‖MᵀM − I‖ = {defect} : M est une rotation.',
    en: 'det M = {det}, ‖MᵀM − I‖ = {defect}: M is a rotation.',
  },
  'quick.notRotationResult': {
    fr: 'det M = {det}, ‖MᵀM − I‖ = {defect} : M n’est pas une rotation.',
    en: 'det M = {det}, ‖MᵀM − I‖ = {defect}: M is not a rotation.',
  },
  'quick.offAxis': {
    fr: 'Question mal posée : {R} n’envoie pas {v} sur un axe du repère 0 (image {image}).',
    en: 'Ill-posed question: {R} does not send {v} onto an axis of frame 0 (image {image}).',
  },
};
