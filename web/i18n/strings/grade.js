/** The grading page's strings (web/grade.html, web/grade/grade-page.js). */
export const STRINGS = {
  'grade.title': { fr: 'Noter une classe', en: 'Grade a class' },
  'grade.intro': {
    fr: 'Déposez ici le zip « Télécharger tous les travaux remis » du devoir et la feuille d’évaluation (ou l’export des participants). Tout est noté dans ce navigateur, par le même moteur que les exercices : rien n’est envoyé, et la page marche hors ligne.',
    en: 'Drop here the assignment’s “Download all submissions” zip and its grading worksheet (or the participants export). Everything is graded in this browser, by the same engine as the exercises: nothing is sent anywhere, and the page works offline.',
  },
  'grade.submissions': { fr: 'Remises (.zip ou .json)', en: 'Submissions (.zip or .json)' },
  'grade.roster': { fr: 'Liste de la classe (CSV, facultative)', en: 'Class roster (CSV, optional)' },
  'grade.scaleTo': { fr: 'Noter sur (points, facultatif)', en: 'Scale to (points, optional)' },
  'grade.allowMismatch': {
    fr: 'Noter aussi un fichier déposé par un autre étudiant que celui qu’il nomme (signalé)',
    en: 'Also grade a file uploaded by another student than the one it names (flagged)',
  },
  'grade.chosen': { fr: 'Choisi(s) :', en: 'Chosen:' },
  'grade.go': { fr: 'Noter', en: 'Grade' },
  'grade.drop': {
    fr: 'Ou déposez les fichiers sur ce cadre : les .csv vont à la liste, les autres aux remises.',
    en: 'Or drop the files on this box: .csv files go to the roster, the others to the submissions.',
  },
  'grade.noFiles': { fr: 'Choisissez d’abord les remises.', en: 'Choose the submissions first.' },
  'grade.badScale': {
    fr: '« Noter sur » attend un nombre de points positif.',
    en: '“Scale to” takes a positive number of points.',
  },
  'grade.progress': {
    fr: 'Notation : {done} fichier(s) sur {total}',
    en: 'Grading: {done} of {total} file(s)',
  },
  'grade.reading': { fr: 'Lecture des fichiers…', en: 'Reading the files…' },
  'grade.rosterRefused': { fr: 'Liste de la classe refusée : {reason}', en: 'Roster refused: {reason}' },
  'grade.failed': { fr: 'La notation a échoué : {reason}', en: 'Grading failed: {reason}' },
  'grade.done': { fr: 'Terminé. Téléchargez les fichiers :', en: 'Done. Download the files:' },
  'grade.report': {
    fr: 'Ouvrez details.json dans le rapport de classe pour la répartition des notes et les erreurs typiques.',
    en: 'Open details.json in the class report for the score distribution and the frequent misconceptions.',
  },
  'grade.reportLink': { fr: 'Rapport de classe', en: 'Class report' },
};
