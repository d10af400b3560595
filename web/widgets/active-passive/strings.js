/**
 * Interface words of the active-passive widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'ap.title': { fr: 'Lecture active, lecture passive', en: 'Active and passive readings' },
  'ap.active': { fr: 'Active : le vecteur tourne', en: 'Active: the vector turns' },
  'ap.passive': { fr: 'Passive : le repère tourne', en: 'Passive: the frame turns' },
  'ap.activeScene': {
    fr: 'le repère 0 fixe, le vecteur v et son image R v',
    en: 'frame 0 fixed, the vector v and its image R v',
  },
  'ap.passiveScene': {
    fr: 'le vecteur v fixe, le repère 0 et le repère 1 tourné par R',
    en: 'the vector v fixed, frame 0 and frame 1 turned by R',
  },
  'ap.activeReadout': {
    fr: 'v′ = R v = {v}, lu dans le repère 0',
    en: 'v′ = R v = {v}, read in frame 0',
  },
  'ap.passiveReadout': {
    fr: 'v¹ = Rᵀ v = {v} : le même vecteur, lu dans le repère 1',
    en: 'v¹ = Rᵀ v = {v}: the same vector, read in frame 1',
  },
  'ap.inverse': {
    fr: 'Rᵀ = {inverse} : les coordonnées tournent en sens inverse (écart {gap}°).',
    en: 'Rᵀ = {inverse}: the coordinates turn the other way ({gap}° apart).',
  },
  'ap.axis': { fr: 'Autour de', en: 'About' },
  'ap.vector': { fr: 'v : coordonnées dans le repère 0', en: 'v: coordinates in frame 0' },
  'ap.question': {
    fr: 'Même matrice R = {R}. À gauche, R fait tourner v = {v} : R v = {active}. À droite, c’est le repère qui tourne de {angle} autour de {axis}, et v ne bouge pas. Avant de voir : quelles sont les coordonnées de v dans le repère tourné ?',
    en: 'Same matrix R = {R}. On the left, R turns v = {v}: R v = {active}. On the right, the frame turns by {angle} about {axis} and v stays put. Before you look: what are v’s coordinates in the turned frame?',
  },
  'ap.skip': { fr: 'Montrer sans prédire', en: 'Show without predicting' },
  'ap.hidden': {
    fr: 'Le repère 1 apparaît après votre prédiction.',
    en: 'Frame 1 appears after your prediction.',
  },
  'ap.right': {
    fr: 'Juste : v¹ = Rᵀ v = {answer}. Le repère a tourné de {angle}, les coordonnées du vecteur fixe de l’angle opposé.',
    en: 'Right: v¹ = Rᵀ v = {answer}. The frame turned by {angle}, the fixed vector’s coordinates by the opposite angle.',
  },
  'ap.wrongActive': {
    fr: 'Non : {guess}, c’est R v, la lecture active (le vecteur tourne). Quand le repère tourne, les coordonnées suivent l’inverse : v¹ = Rᵀ v = {answer}.',
    en: 'No: {guess} is R v, the active reading (the vector turns). When the frame turns, the coordinates follow the inverse: v¹ = Rᵀ v = {answer}.',
  },
  'ap.wrong': {
    fr: 'Non : v¹ = Rᵀ v = {answer}.',
    en: 'No: v¹ = Rᵀ v = {answer}.',
  },
  'ap.skipped': { fr: 'Réponse : v¹ = Rᵀ v = {answer}.', en: 'Answer: v¹ = Rᵀ v = {answer}.' },
  'ap.angleSpoken': { fr: 'angle θ de la rotation R', en: 'angle θ of the rotation R' },
  'ap.coordinateSpoken': { fr: 'coordonnée {n} du vecteur v', en: 'coordinate {n} of the vector v' },
};
