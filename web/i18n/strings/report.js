/** The class report page's strings (web/report.html). */
export const STRINGS = {
  'report.title': { fr: 'Rapport de classe', en: 'Class report' },
  'report.intro': {
    fr: 'Ouvrez le fichier details.json écrit par le correcteur (npm run grade). Il reste sur votre machine : rien n’est envoyé.',
    en: 'Open the details.json file written by the grader (npm run grade). It stays on your machine: nothing is sent anywhere.',
  },
  'report.gradeLink': {
    fr: 'Pas encore de details.json ? Notez la classe dans le navigateur.',
    en: 'No details.json yet? Grade the class in the browser.',
  },
  'report.open': { fr: 'Ouvrir details.json', en: 'Open details.json' },
  'report.notJson': { fr: 'Ce fichier n’est pas du JSON lisible.', en: 'This file is not readable JSON.' },
  'report.error.not-grades': {
    fr: 'Ce fichier n’est pas un details.json du correcteur.',
    en: 'This file is not a details.json from the grader.',
  },
  'report.error.submission': {
    fr: 'Ce fichier est la remise d’un étudiant : notez d’abord les remises avec le correcteur (npm run grade), puis ouvrez ici le details.json qu’il écrit.',
    en: 'This file is a student’s submission: grade the submissions with the grader first (npm run grade), then open the details.json it writes here.',
  },
  'report.error.version': {
    fr: 'Ce details.json vient d’une autre version du correcteur.',
    en: 'This details.json comes from another version of the grader.',
  },
  'report.error.incomplete': {
    fr: 'Ce details.json est incomplet ou abîmé.',
    en: 'This details.json is incomplete or damaged.',
  },
  'report.summary': {
    fr: '{students} étudiant(s) notés sur {max} points ; moyenne {mean}, médiane {median}. {missing} sans remise, {rejected} fichier(s) rejeté(s).',
    en: '{students} student(s) graded out of {max} points; mean {mean}, median {median}. {missing} without a submission, {rejected} file(s) rejected.',
  },
  'report.distribution': { fr: 'Répartition des notes', en: 'Score distribution' },
  'report.scoreRange': { fr: 'Note', en: 'Score' },
  'report.count': { fr: 'Étudiants', en: 'Students' },
  'report.success': { fr: 'Réussite par exercice', en: 'Success rate per exercise' },
  'report.exercise': { fr: 'Exercice', en: 'Exercise' },
  'report.rate': { fr: 'Réussite', en: 'Success' },
  'report.correctOf': { fr: '{correct} sur {students}', en: '{correct} of {students}' },
  'report.misconceptions': {
    fr: 'Erreurs typiques les plus fréquentes',
    en: 'Most frequent misconceptions',
  },
  'report.noMisconception': { fr: 'Aucune erreur typique relevée.', en: 'No misconception found.' },
  'report.times': { fr: '{count} fois', en: '{count} times' },
  'report.unknownCode': { fr: 'Code {code} (sans explication)', en: 'Code {code} (no explanation)' },
  'report.records': { fr: 'Relevés à examiner', en: 'Records to look at' },
  'report.rejected': { fr: 'Fichiers non notés', en: 'Files not graded' },
  'report.recordsIntro': {
    fr: 'Ce que disent les fichiers des étudiants eux-mêmes. Les essais faits après l’affichage de la solution ne sont pas comptés.',
    en: 'What the students’ own files say. Attempts made after the solution was shown are not counted.',
  },
  'report.recordResets': {
    fr: 'progression effacée ou remplacée {count} fois',
    en: 'progress erased or replaced {count} time(s)',
  },
  'report.recordMissing': {
    fr: '{count} essai(s) noté(s) fait(s) dans le navigateur absent(s) du fichier',
    en: '{count} graded attempt(s) made in the browser missing from the file',
  },
  'report.recordAfterSolution': {
    fr: '{exercise} : {count} essai(s) après la solution, non compté(s)',
    en: '{exercise}: {count} attempt(s) after the solution, not counted',
  },
};
