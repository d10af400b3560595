/**
 * Every string of the site's interface, French and English side by side (lesson prose lives in lessons/, not here):
 * the site's own below, and the tables each part brings (see PART_TABLES), merged here so that adding a widget or a
 * control never edits a shared file.
 * A test (tests/site/i18n.test.js) checks that every key has both languages, the same {placeholders}, and that every
 * key the code uses exists.
 * @type {Record<string, {fr: string, en: string}>}
 */
const SITE_STRINGS = {
  'site.skip': { fr: 'Aller au contenu', en: 'Skip to content' },
  'site.home': { fr: 'Accueil', en: 'Home' },
  'site.language': { fr: 'Langue', en: 'Language' },
  'site.footer': {
    fr: 'Cours interactif d’après le cours « Mouvements 3-D » de C. Gentil et M. Neveu.',
    en: 'Interactive course after the lecture “Mouvements 3-D” by C. Gentil and M. Neveu.',
  },
  'site.classReport': { fr: 'Enseignants : rapport de classe', en: 'Instructors: class report' },
  'home.map': { fr: 'Plan du cours', en: 'Course map' },
  'home.start': { fr: 'Commencer', en: 'Start' },
  'home.resumeAt': { fr: 'Reprendre à « {step} »', en: 'Resume at “{step}”' },
  'home.continue': {
    fr: 'Continuer là où vous en étiez : {title}',
    en: 'Continue where you left off: {title}',
  },
  'home.coming': { fr: 'Bientôt', en: 'Coming soon' },
  'home.progress': {
    fr: '{done} étape(s) comprise(s) sur {total}',
    en: '{done} of {total} steps understood',
  },
  'home.lessonNumber': { fr: 'Leçon {n}', en: 'Lesson {n}' },
  'state.title': { fr: 'Votre progression', en: 'Your progress' },
  'state.explain': {
    fr: 'Elle est enregistrée dans ce navigateur. Exportez-la dans un fichier pour la garder ou la transférer.',
    en: 'It is saved in this browser. Export it to a file to keep it or move it to another browser.',
  },
  'state.submit': { fr: 'Exporter ma remise (à déposer)', en: 'Export my submission (to hand in)' },
  'state.submitted': {
    fr: '{file} enregistré ({count} exercice(s)). Déposez ce fichier dans le devoir de votre cours en ligne.',
    en: '{file} saved ({count} exercise(s)). Upload this file to your course’s online assignment.',
  },
  'state.export': { fr: 'Exporter (fichier)', en: 'Export (file)' },
  'state.import': { fr: 'Importer un fichier', en: 'Import a file' },
  'state.reset': { fr: 'Tout effacer', en: 'Erase everything' },
  'state.resetConfirm': {
    fr: 'Effacer toute la progression enregistrée dans ce navigateur ? Le nombre de vos essais notés reste connu : une remise exportée ensuite dira qu’un effacement a eu lieu.',
    en: 'Erase all the progress saved in this browser? The count of your graded attempts stays known: a submission exported afterwards will say the progress was erased.',
  },
  'state.imported': { fr: 'Progression importée.', en: 'Progress imported.' },
  'state.erased': { fr: 'Progression effacée.', en: 'Progress erased.' },
  'lesson.toc': { fr: 'Sommaire', en: 'Contents' },
  'lesson.source': { fr: 'Diapositives du cours : {source}', en: 'Lecture slides: {source}' },
  'lesson.prev': { fr: 'Leçon précédente', en: 'Previous lesson' },
  'lesson.next': { fr: 'Leçon suivante', en: 'Next lesson' },
  'lesson.nextComing': { fr: 'Ensuite (bientôt) : {title}', en: 'Next (coming soon): {title}' },
  'lesson.notFound': { fr: 'Cette leçon n’existe pas (encore).', en: 'This lesson does not exist (yet).' },
  'lesson.backHome': { fr: 'Retour au plan du cours', en: 'Back to the course map' },
  'lesson.code': { fr: 'Le code (C++ avec GLM)', en: 'The code (C++ with GLM)' },
  'lesson.understood': { fr: 'J’ai compris cette étape', en: 'I understood this step' },
  'lesson.loading': { fr: 'Chargement…', en: 'Loading…' },
  'lesson.erratum': { fr: 'Erratum', en: 'Erratum' },
  'lesson.widgetMissing': { fr: 'Widget inconnu : {name}', en: 'Unknown widget: {name}' },
  'lesson.coreFailed': {
    fr: 'Le noyau de calcul n’a pas pu être chargé : {reason}',
    en: 'The computing core could not be loaded: {reason}',
  },
  'lesson.step': { fr: 'Étape {n}', en: 'Step {n}' },
};

// Every part brings its own words: a widget or a control in its folder's strings.js, an area of the site (exercises,
// report…) in web/i18n/strings/<area>.js.
const PART_TABLES = import.meta.glob(
  [
    './strings/*.js',
    '../controls/*/strings.js',
    '!./strings/report.js',
    '!./strings/grade.js',
    '!./strings/grader.js',
  ],
  { eager: true, import: 'STRINGS' },
);
// A widget's words come with its code (web/widgets/registry.js loads both): a lesson page carries the words of the
// widgets it mounts, not those of the whole course (issue 11).
const WIDGET_TABLES = import.meta.glob('../widgets/*/strings.js', { import: 'STRINGS' });
// A page's own words come with that page, not with every page (issue 11): the converter's, the class report's and
// the grading page's (the grader's reasons, web/grader/messages.js, 4 KB gzipped, with the last two).
const PAGE_TABLES = import.meta.glob(
  ['../converter/strings.js', './strings/report.js', './strings/grade.js', './strings/grader.js'],
  { import: 'STRINGS' },
);
const PAGE_FILES = {
  converter: ['../converter/strings.js'],
  report: ['./strings/report.js', './strings/grader.js'],
  grade: ['./strings/grade.js', './strings/grader.js'],
};

/** @type {Record<string, {fr: string, en: string}>} */
export const STRINGS = { ...SITE_STRINGS };
function merge(file, table) {
  for (const [key, value] of Object.entries(table)) {
    if (Object.hasOwn(STRINGS, key)) throw new Error(`UI string ${key} is defined twice (again in ${file})`);
    STRINGS[key] = value;
  }
}
for (const [file, table] of Object.entries(PART_TABLES)) merge(file, table);

const widgetLoads = new Map();
/**
 * Adds a widget's strings to the table, once.
 * @param {string} name the widget's folder
 * @returns {Promise<void>}
 */
export function loadWidgetStrings(name) {
  const file = `../widgets/${name}/strings.js`;
  if (!WIDGET_TABLES[file]) return Promise.resolve();
  if (!widgetLoads.has(name))
    widgetLoads.set(
      name,
      WIDGET_TABLES[file]().then((table) => merge(file, table)),
    );
  return widgetLoads.get(name);
}

const fileLoads = new Map();
/**
 * Adds a page's own strings to the table, once.
 * @param {string} name the page: `converter`, `report` or `grade`
 * @returns {Promise<void>}
 */
export function loadPageStrings(name) {
  const files = Object.hasOwn(PAGE_FILES, name) ? PAGE_FILES[name] : null;
  if (!files) return Promise.reject(new Error(`no strings for the page ${name}`));
  return Promise.all(
    files.map((file) => {
      if (!fileLoads.has(file))
        fileLoads.set(
          file,
          PAGE_TABLES[file]().then((table) => merge(file, table)),
        );
      return fileLoads.get(file);
    }),
  ).then(() => {});
}

/** Adds every widget's and every page's strings (the strings test reads the whole table). @returns {Promise<void>} */
export async function loadAllWidgetStrings() {
  await Promise.all([
    ...Object.keys(WIDGET_TABLES).map((file) =>
      loadWidgetStrings(file.slice('../widgets/'.length, -'/strings.js'.length)),
    ),
    ...Object.keys(PAGE_FILES).map(loadPageStrings),
  ]);
}
