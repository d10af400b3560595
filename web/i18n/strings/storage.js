/**
 * The words of the saved-progress notice (web/state/storage-notice.js), French and English: what a page says when
 * the progress saved in this browser is damaged, unreadable, from a newer version, or cannot be written.
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'storage.repaired': {
    fr: 'Votre progression enregistrée était en partie abîmée : {lessons} leçon(s) et {answers} exercice(s) ont été gardés, {dropped} partie(s) illisible(s) mise(s) de côté (une copie de l’original reste dans ce navigateur).',
    en: 'Part of your saved progress was damaged: {lessons} lesson(s) and {answers} exercise(s) were kept, {dropped} unreadable part(s) set aside (a copy of the original stays in this browser).',
  },
  'storage.unreadable': {
    fr: 'Votre progression enregistrée est illisible (abîmée, ou d’un autre site) : rien n’a pu en être gardé, et la page repart de zéro. L’original est gardé de côté dans ce navigateur ; importer un fichier exporté rétablit votre progression.',
    en: 'Your saved progress cannot be read (damaged, or from another site): nothing of it could be kept, and the page starts afresh. The original is kept aside in this browser; importing an exported file restores your progress.',
  },
  'storage.newer': {
    fr: 'Votre progression a été enregistrée par une version plus récente du cours : cette page n’y touche pas et n’enregistre rien. Rechargez la page pour obtenir la version à jour.',
    en: 'Your progress was saved by a newer version of the course: this page leaves it untouched and saves nothing. Reload the page to get the up-to-date version.',
  },
  'storage.unavailable': {
    fr: 'Ce navigateur ne laisse pas le cours enregistrer (navigation privée ou stockage bloqué) : votre progression dure jusqu’à la fermeture de l’onglet. Exportez-la pour la garder.',
    en: 'This browser does not let the course save (private browsing or blocked storage): your progress lasts until the tab is closed. Export it to keep it.',
  },
  'storage.full': {
    fr: 'Le stockage de ce navigateur est plein : vos dernières modifications ne sont pas encore enregistrées (ce qui l’était avant est intact). Exportez votre progression, ou libérez de la place ; le cours réessaie à chaque modification.',
    en: 'This browser’s storage is full: your latest changes are not saved yet (what was saved before is intact). Export your progress, or free some space; the course tries again at every change.',
  },
};
