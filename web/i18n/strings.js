/**
 * Every string of the site's interface, French and English side by side (lesson prose lives in lessons/, not here):
 * the site's own below, and one table per area in web/i18n/strings/<area>.js (widgets, exercises…), merged here so
 * that areas never edit one shared file.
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
  'state.submitNeedsId': {
    fr: 'Indiquez d’abord votre numéro d’étudiant (dans un panneau d’exercices d’une leçon) : la remise est faite à votre nom.',
    en: 'Enter your student id first (in the exercise panel of any lesson): the submission is made in your name.',
  },
  'state.submitted': {
    fr: '{file} enregistré ({count} exercice(s)). Déposez ce fichier dans le devoir de votre cours en ligne.',
    en: '{file} saved ({count} exercise(s)). Upload this file to your course’s online assignment.',
  },
  'state.export': { fr: 'Exporter (fichier)', en: 'Export (file)' },
  'state.import': { fr: 'Importer un fichier', en: 'Import a file' },
  'state.reset': { fr: 'Tout effacer', en: 'Erase everything' },
  'state.resetConfirm': {
    fr: 'Effacer toute la progression enregistrée dans ce navigateur ?',
    en: 'Erase all the progress saved in this browser?',
  },
  'state.imported': { fr: 'Progression importée.', en: 'Progress imported.' },
  'state.importFailed': { fr: 'Import refusé : {reason}', en: 'Import refused: {reason}' },
  'state.notJson': { fr: 'ce fichier n’est pas du JSON.', en: 'this file is not JSON.' },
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

  'angle.invalid': {
    fr: '« {text} » n’est pas un nombre : entrez un angle en degrés, par exemple 30 ou -12,5.',
    en: '“{text}” is not a number: type an angle in degrees, for example 30 or -12.5.',
  },
  'angle.empty': { fr: 'Entrez un angle en degrés.', en: 'Type an angle in degrees.' },
  'angle.range': {
    fr: 'L’angle doit être compris entre {min}° et {max}°.',
    en: 'The angle must be between {min}° and {max}°.',
  },
  'angle.degrees': { fr: 'degrés', en: 'degrees' },
  'angle.reset': { fr: 'Remettre à zéro', en: 'Reset to zero' },

  'scene.label': { fr: 'Scène 3-D : {what}', en: '3-D scene: {what}' },
  'scene.hint': {
    fr: 'Glisser : tourner la vue. Molette : zoom.',
    en: 'Drag: turn the view. Wheel: zoom.',
  },
  'scene.hintDragBody': {
    fr: 'Glisser sur l’objet : tourner le repère 1. Ailleurs : tourner la vue.',
    en: 'Drag on the object: turn frame 1. Elsewhere: turn the view.',
  },

  'frameRotation.title': {
    fr: 'Tourner le repère 1 par rapport au repère 0',
    en: 'Turn frame 1 against frame 0',
  },
  'frameRotation.angles': {
    fr: 'Angles d’Euler {seq} ({kind})',
    en: 'Euler angles {seq} ({kind})',
  },
  'frameRotation.matrix': {
    fr: 'Les colonnes de ⁰R₁ sont les axes {axes} du repère 1 exprimés dans le repère 0.',
    en: 'The columns of ⁰R₁ are frame 1’s axes {axes} expressed in frame 0.',
  },
  'frameRotation.scene': { fr: 'le repère 0 et le repère 1 tourné', en: 'frame 0 and the rotated frame 1' },
  'euler.intrinsic': { fr: 'intrinsèques, axes mobiles', en: 'intrinsic, moving axes' },
  'euler.extrinsic': { fr: 'extrinsèques, axes fixes', en: 'extrinsic, fixed axes' },
  'euler.angle': { fr: 'Angle {n} autour de {axis}', en: 'Angle {n} about {axis}' },

  'elementary.title': { fr: 'Les rotations élémentaires', en: 'The elementary rotations' },
  'elementary.about': { fr: 'Rotation autour de l’axe {axis}', en: 'Rotation about the {axis} axis' },
  'elementary.show': { fr: 'Montrer dans la scène', en: 'Show in the scene' },
  'elementary.scene': {
    fr: 'le repère tourné par la rotation élémentaire choisie',
    en: 'the frame turned by the chosen elementary rotation',
  },

  'matrix.label': { fr: 'Matrice {name}', en: 'Matrix {name}' },
  'matrix.cell': { fr: 'ligne {r}, colonne {c}', en: 'row {r}, column {c}' },
  'matrix.isRotation': {
    fr: 'Rotation : RᵀR = I à {orth} près, det R = {det}',
    en: 'Rotation: RᵀR = I within {orth}, det R = {det}',
  },
};

const AREA_TABLES = import.meta.glob('./strings/*.js', { eager: true, import: 'STRINGS' });

/** @type {Record<string, {fr: string, en: string}>} */
export const STRINGS = { ...SITE_STRINGS };
for (const [file, table] of Object.entries(AREA_TABLES)) {
  for (const [key, value] of Object.entries(table)) {
    if (Object.hasOwn(STRINGS, key)) throw new Error(`UI string ${key} is defined twice (again in ${file})`);
    STRINGS[key] = value;
  }
}
