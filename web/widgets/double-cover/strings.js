/**
 * Interface words of the double-cover widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'doubleCover.title': {
    fr: 'Un tour ne suffit pas : le double revêtement',
    en: 'One turn is not enough: the double cover',
  },
  'doubleCover.scene': {
    fr: 'l’objet tourné autour de x, relié à un mur fixe par un ruban fait de plaquettes',
    en: 'the body turned about x, tied to a fixed wall by a belt made of plates',
  },
  'doubleCover.hint': {
    fr: 'Chaque plaquette du ruban est orientée par sa propre rotation : orange dessus, bleu dessous. Glisser : tourner la vue.',
    en: 'Each plate of the belt is oriented by its own rotation: orange on top, blue below. Drag: turn the view.',
  },
  'doubleCover.angle': { fr: 'tour de l’objet autour de x', en: 'turn of the body about x' },
  'doubleCover.untangleLabel': { fr: 'Détorsion', en: 'Untwisting' },
  'doubleCover.untangle': { fr: 'Détordre le ruban', en: 'Untwist the belt' },
  'doubleCover.untangleSpoken': {
    fr: 'détorsion du ruban, en pour cent',
    en: 'untwisting of the belt, in percent',
  },
  'doubleCover.play': { fr: 'Tourner jusqu’à 720°', en: 'Turn to 720°' },
  'doubleCover.pause': { fr: 'Pause', en: 'Pause' },
  'doubleCover.body': {
    fr: 'L’objet est tourné de {angle} par rapport au départ.',
    en: 'The body is turned by {angle} from where it started.',
  },
  'doubleCover.untangles': {
    fr: 'Ici q = 1 : le ruban se détord entièrement et l’objet ne bouge pas (écart au plus {max}). Le chemin du ruban sur S³ est une boucle fermée, qui se rétracte en un point.',
    en: 'Here q = 1: the belt untwists completely and the body does not move (off by at most {max}). The belt’s path on S³ is a closed loop, which shrinks to a point.',
  },
  'doubleCover.stuck': {
    fr: 'L’objet est revenu, mais q = −1 : cette détorsion le fait tourner jusqu’à {max}. Le chemin du ruban sur S³ va de 1 à −1 ; aucun mouvement du ruban seul ne le referme.',
    en: 'The body is back, but q = −1: this untwisting turns it by up to {max}. The belt’s path on S³ runs from 1 to −1; no motion of the belt alone closes it.',
  },
  'doubleCover.turned': {
    fr: 'L’objet n’est pas revenu : le ruban ne peut pas être à plat tant que l’objet reste tourné ; cette détorsion le fait tourner jusqu’à {max}.',
    en: 'The body is not back: the belt cannot lie flat while the body stays turned; this untwisting turns it by up to {max}.',
  },
  'doubleCover.question': {
    fr: 'Après un tour complet (360°), l’objet est revenu à sa place. Et son quaternion q sur S³ ?',
    en: 'After a full turn (360°) the body is back in place. And its quaternion q on S³?',
  },
  'doubleCover.atOne': { fr: 'revenu en 1', en: 'back at 1' },
  'doubleCover.atMinusOne': { fr: 'en −1, à l’opposé', en: 'at −1, opposite' },
  'doubleCover.atEquator': { fr: 'sur l’équateur w = 0', en: 'on the equator w = 0' },
  'doubleCover.circle': {
    fr: 'le grand cercle de S³ qui passe par 1 et par (0, 1, 0, 0), avec q, −q et le chemin parcouru par q',
    en: 'the great circle of S³ through 1 and (0, 1, 0, 0), with q, −q and the path q travelled',
  },
  'doubleCover.circleCaption': {
    fr: 'Le grand cercle de S³ des rotations autour de x : q = (cos θ/2, sin θ/2, 0, 0) y tourne deux fois moins vite que l’objet.',
    en: 'The great circle of S³ of the rotations about x: q = (cos θ/2, sin θ/2, 0, 0) goes round it half as fast as the body.',
  },
  'doubleCover.quat': { fr: 'q = {q}', en: 'q = {q}' },
  'doubleCover.minus': { fr: '−q = {q}', en: '−q = {q}' },
  'doubleCover.same': {
    fr: 'Matrices de q et de −q : écart {error}, la même rotation.',
    en: 'Matrices of q and −q: off by {error}, the same rotation.',
  },
  'doubleCover.home': {
    fr: 'Distance de q à 1 dans R⁴ : |q − 1| = {distance} (2 à 360°, 0 à 720°).',
    en: 'Distance from q to 1 in R⁴: |q − 1| = {distance} (2 at 360°, 0 at 720°).',
  },
};
