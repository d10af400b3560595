/**
 * The words of the progress panel's export and import (web/app/state-panel.js, web/state/import-refusal.js), French
 * and English, merged into the site's table by web/i18n/strings.js. Every message a student can meet there.
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'state.submittedAnonymous': {
    fr: '{file} enregistré ({count} exercice(s)), sans numéro d’étudiant : ce fichier est anonyme et ne peut pas être noté. Entrez votre numéro dans un panneau d’exercices (vos réponses sont gardées), puis exportez à nouveau.',
    en: '{file} saved ({count} exercise(s)), without a student id: this file is anonymous and cannot be graded. Enter your id in an exercise panel (your answers are kept), then export again.',
  },
  'state.exportFailed': {
    fr: 'L’export a échoué : {reason}. Rien n’a été perdu ; réessayez après avoir rechargé la page.',
    en: 'The export failed: {reason}. Nothing was lost; try again after reloading the page.',
  },
  'state.import.notJson': {
    fr: 'Import refusé : ce fichier n’est pas du JSON. Choisissez un fichier exporté avec « Exporter (fichier) ».',
    en: 'Import refused: this file is not JSON. Choose a file saved with “Export (file)”.',
  },
  'state.import.submission': {
    fr: 'Import refusé : c’est un fichier de remise (à déposer pour l’enseignant), pas une sauvegarde de progression. Importez le fichier de « Exporter (fichier) ».',
    en: 'Import refused: this is a submission file (to hand in to the instructor), not a saved progress. Import the file from “Export (file)”.',
  },
  'state.import.grades': {
    fr: 'Import refusé : c’est un fichier de notes du correcteur, pas une sauvegarde de progression.',
    en: 'Import refused: this is a grades file from the grader, not a saved progress.',
  },
  'state.import.otherFile': {
    fr: 'Import refusé : ce fichier n’est pas une progression de ce cours. Rien n’a été changé.',
    en: 'Import refused: this file is not a progress of this course. Nothing was changed.',
  },
  'state.import.newer': {
    fr: 'Import refusé : ce fichier vient d’une version plus récente du cours. Ouvrez-le avec la version à jour du site.',
    en: 'Import refused: this file comes from a newer version of the course. Open it with the up-to-date site.',
  },
  'state.import.broken': {
    fr: 'Import refusé : le fichier est abîmé ou a été modifié ({count} erreur(s) ; la première : {first}). Rien n’a été changé.',
    en: 'Import refused: the file is damaged or was edited ({count} error(s); the first: {first}). Nothing was changed.',
  },
};
