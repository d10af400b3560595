/**
 * The identity panel's words for the identifier the course matches students on (course.json "studentIdentifier",
 * web/exercises/identity.js): the student types exactly what the LMS knows them by, so the grader can find them on
 * the roster. The student-number words are the exercises table's own (exercises.identity.*).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'identity.label.email': {
    fr: 'Adresse e-mail (celle de votre compte Moodle)',
    en: 'Email address (the one of your LMS account)',
  },
  'identity.label.username': {
    fr: 'Nom d’utilisateur (votre identifiant Moodle)',
    en: 'Username (your LMS login)',
  },
  'identity.intro.email': {
    fr: 'Entrez une fois l’adresse e-mail de votre compte Moodle : vos variantes des exercices en dépendent, et votre enseignant pourra les corriger. D’ici là, vous travaillez en anonyme dans ce navigateur ; rien n’est perdu quand vous la donnez.',
    en: 'Enter the email address of your LMS account once: your variants of the exercises derive from it, and your instructor can grade them. Until then you work anonymously in this browser; nothing is lost when you give it.',
  },
  'identity.intro.username': {
    fr: 'Entrez une fois votre nom d’utilisateur Moodle : vos variantes des exercices en dépendent, et votre enseignant pourra les corriger. D’ici là, vous travaillez en anonyme dans ce navigateur ; rien n’est perdu quand vous le donnez.',
    en: 'Enter your LMS username once: your variants of the exercises derive from it, and your instructor can grade them. Until then you work anonymously in this browser; nothing is lost when you give it.',
  },
  'identity.invalid.email': {
    fr: 'Entrez une adresse e-mail (par exemple prenom.nom@univ.fr).',
    en: 'Enter an email address (for example first.last@univ.edu).',
  },
  'identity.invalid.username': {
    fr: 'Entrez votre nom d’utilisateur (1 à 100 caractères, sans espace).',
    en: 'Enter your username (1 to 100 characters, no spaces).',
  },
};
