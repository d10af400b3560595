/**
 * Interface strings of the exercise panels (web/exercises/), merged into the site's table by web/i18n/strings.js.
 * The words of misconceptions and invalid input are lesson data (lessons/misconceptions.json), not here.
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'exercises.title': { fr: 'Exercice {n}', en: 'Exercise {n}' },
  'exercises.points': { fr: '{points} pt', en: '{points} pt' },
  'exercises.pointsNotCounted': {
    fr: '{points} pt, hors de la note du cours',
    en: '{points} pt, not counted in the course grade',
  },
  'exercises.practiceBadge': {
    fr: 'Entraînement : variante {n}, non notée',
    en: 'Practice: variant {n}, not graded',
  },
  'exercises.broken': {
    fr: 'Cet exercice ne peut pas être affiché : {reason}',
    en: 'This exercise cannot be shown: {reason}',
  },
  'exercises.check': { fr: 'Vérifier', en: 'Check' },
  'exercises.attempts': { fr: 'Essais : {used} sur {max}', en: 'Attempts: {used} of {max}' },
  'exercises.attemptsLeft': {
    fr: 'Il vous reste {n} essai(s). Les indices peuvent aider.',
    en: 'You have {n} attempt(s) left. The hints may help.',
  },
  'exercises.noAttemptsLeft': {
    fr: 'Plus d’essai noté : la solution détaillée est ci-dessous.',
    en: 'No graded attempts left: the worked solution is below.',
  },
  'exercises.noAttemptsLeftNoSolution': {
    fr: 'Plus d’essai noté. Entraînez-vous sur une autre variante.',
    en: 'No graded attempts left. Practise on another variant.',
  },
  'exercises.correct': {
    fr: 'Juste ! {earned} pt sur {points}.',
    en: 'Right! {earned} of {points} pt.',
  },
  'exercises.partial': {
    fr: 'En partie juste : {earned} pt sur {points}.',
    en: 'Partly right: {earned} of {points} pt.',
  },
  'exercises.wrong': {
    fr: 'Ce n’est pas juste ({earned} pt sur {points}).',
    en: 'Not right ({earned} of {points} pt).',
  },
  'exercises.invalid': {
    fr: 'Cette réponse n’est pas comptée comme un essai :',
    en: 'This answer is not counted as an attempt:',
  },
  'exercises.invalidField': { fr: 'Case « {box} » : ', en: 'Box “{box}”: ' },
  'exercises.hintLabel': { fr: 'Indice {n}.', en: 'Hint {n}.' },
  'exercises.showHint': { fr: 'Indice ({n}/{total})', en: 'Hint ({n}/{total})' },
  'exercises.showSolution': {
    fr: 'Voir la solution (met fin aux essais notés)',
    en: 'Show the solution (ends the graded attempts)',
  },
  'exercises.showSolutionPractice': { fr: 'Voir la solution', en: 'Show the solution' },
  'exercises.solutionAfterAttempt': {
    fr: 'La solution est disponible après un premier essai.',
    en: 'The solution is available after a first attempt.',
  },
  'exercises.solution': { fr: 'Solution détaillée', en: 'Worked solution' },
  'exercises.expected': { fr: 'Réponse attendue :', en: 'Expected answer:' },
  'exercises.practiceNew': { fr: 'S’entraîner sur une autre variante', en: 'Practise on another variant' },
  'exercises.practiceBack': { fr: 'Revenir à mon exercice noté', en: 'Back to my graded exercise' },

  'exercises.cell': { fr: 'ligne {r}, colonne {c}', en: 'row {r}, column {c}' },
  'exercises.matrixInput': {
    fr: 'Matrice 3 × 3, ligne par ligne',
    en: '3 × 3 matrix, row by row',
  },
  'exercises.component': { fr: 'composante {name}', en: 'component {name}' },
  'exercises.angleBox': { fr: 'angle {name}', en: 'angle {name}' },
  'exercises.whichAxis': { fr: 'Autour de quel axe ?', en: 'About which axis?' },
  'exercises.chooseOne': { fr: 'Choisissez une réponse', en: 'Choose one answer' },
  'exercises.sequence': { fr: 'Séquence', en: 'Sequence' },
  'exercises.chooseSequence': { fr: '— choisir —', en: '— choose —' },
  'exercises.orderItem': {
    fr: '{rotation}, facteur {n} sur {total} ; Alt+← ou Alt+→ pour le déplacer',
    en: '{rotation}, factor {n} of {total}; Alt+← or Alt+→ moves it',
  },
  'exercises.axisOption': { fr: 'l’axe {axis}', en: 'the {axis} axis' },
  'exercises.orderRotation': {
    fr: 'rotation autour de {axis} d’angle {angle}',
    en: 'rotation about {axis} by {angle}',
  },
  'exercises.moveUp': { fr: 'Déplacer vers la gauche', en: 'Move left' },
  'exercises.moveDown': { fr: 'Déplacer vers la droite', en: 'Move right' },
  'exercises.unknownType': {
    fr: 'Type de réponse inconnu : {type}',
    en: 'Unknown answer type: {type}',
  },
  'exercises.intrinsic': { fr: 'intrinsèque', en: 'intrinsic' },
  'exercises.extrinsic': { fr: 'extrinsèque', en: 'extrinsic' },

  'exercises.identity.intro': {
    fr: 'Entrez une fois votre numéro d’étudiant : vos variantes des exercices en dépendent, et votre enseignant pourra les corriger. D’ici là, vous travaillez en anonyme dans ce navigateur ; rien n’est perdu quand vous le donnez.',
    en: 'Enter your student id once: your variants of the exercises derive from it, and your instructor can grade them. Until then you work anonymously in this browser; nothing is lost when you give it.',
  },
  'exercises.earlierCarried': {
    fr: 'Les réponses données avant votre numéro d’étudiant portaient sur cette même variante : elles comptent pour vous.',
    en: 'The answers you gave before entering your student id were to this same variant: they count for you.',
  },
  'exercises.earlierPractice': {
    fr: 'Avant de donner votre numéro d’étudiant, vous avez répondu à une autre variante de cet exercice ({n} essai(s)) : ces réponses sont gardées comme entraînement, non notées. Voici votre variante.',
    en: 'Before entering your student id you answered another variant of this exercise ({n} attempt(s)): those answers are kept as practice, not graded. This is your variant.',
  },
  'exercises.identity.changeNote': {
    fr: 'Un autre numéro donne d’autres variantes : les réponses déjà données restent liées à l’ancien.',
    en: 'Another id gives other variants: answers already given stay with the old one.',
  },
  'exercises.identity.id': { fr: 'Numéro d’étudiant', en: 'Student id' },
  'exercises.identity.name': { fr: 'Nom (facultatif)', en: 'Name (optional)' },
  'exercises.identity.save': { fr: 'Enregistrer', en: 'Save' },
  'exercises.identity.cancel': { fr: 'Annuler', en: 'Cancel' },
  'exercises.identity.change': { fr: 'Changer', en: 'Change' },
  'exercises.identity.as': { fr: 'Exercices de', en: 'Exercises of' },
  'exercises.identity.invalid': {
    fr: 'Entrez un numéro d’étudiant (1 à 64 caractères).',
    en: 'Enter a student id (1 to 64 characters).',
  },
};
