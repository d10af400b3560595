/**
 * Interface words of the rigid-motion widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'rigidMotion.title': {
    fr: 'Deux déplacements rigides, dans les deux ordres',
    en: 'Two rigid motions, in both orders',
  },
  'rigidMotion.hint': {
    fr: 'Fantôme gris : le corps au repos. Fantôme violet : après le premier déplacement seul. Corps plein : après les deux.',
    en: 'Grey ghost: the body at rest. Purple ghost: after the first motion alone. Solid body: after both.',
  },
  'rigidMotion.motionA': {
    fr: 'Déplacement A : tourner de θA autour de uA, puis translater de tA',
    en: 'Motion A: turn by θA about uA, then translate by tA',
  },
  'rigidMotion.motionB': {
    fr: 'Déplacement B : tourner de θB autour de uB, puis translater de tB',
    en: 'Motion B: turn by θB about uB, then translate by tB',
  },
  'rigidMotion.angleSpoken': { fr: 'angle de la rotation de {name}', en: 'angle of the rotation of {name}' },
  'rigidMotion.translationSpoken': {
    fr: 'coordonnée {axis} de la translation de {name}',
    en: '{axis} coordinate of the translation of {name}',
  },
  'rigidMotion.centerSpoken': { fr: 'coordonnée {axis} du point c', en: '{axis} coordinate of the point c' },
  'rigidMotion.sceneBA': { fr: 'B puis A', en: 'B then A' },
  'rigidMotion.sceneAB': { fr: 'A puis B', en: 'A then B' },
  'rigidMotion.scene.ba': {
    fr: 'le corps déplacé par B (fantôme violet), puis par A (plein)',
    en: 'the body moved by B (purple ghost), then by A (solid)',
  },
  'rigidMotion.scene.ab': {
    fr: 'le corps déplacé par A (fantôme violet), puis par B (plein, après votre réponse)',
    en: 'the body moved by A (purple ghost), then by B (solid, after your answer)',
  },
  'rigidMotion.scene.about': {
    fr: 'le corps tourné par la rotation de A autour de l’axe passant par c',
    en: 'the body turned by A’s rotation about the axis through c',
  },
  'rigidMotion.question': {
    fr: 'Le corps subit A, puis B. Où finit son origine ?',
    en: 'The body undergoes A, then B. Where does its origin end?',
  },
  'rigidMotion.origin': {
    fr: 'L’origine du corps finit en {place}.',
    en: 'The body’s origin ends at {place}.',
  },
  'rigidMotion.hidden': {
    fr: 'Répondez d’abord à la question pour voir ce déplacement.',
    en: 'Answer the question first to see this motion.',
  },
  'rigidMotion.about': { fr: 'Tourner autour d’un point c', en: 'Turning about a point c' },
  'rigidMotion.aboutHint': {
    fr: 'La rotation de A, autour de l’axe parallèle à uA passant par c : déplacez c (dans la scène ou par ses coordonnées).',
    en: 'A’s rotation, about the axis parallel to uA through c: move c (in the scene or by its coordinates).',
  },
  'rigidMotion.center': { fr: 'Le point c', en: 'The point c' },
  'rigidMotion.aboutReadout': {
    fr: 'p ↦ c + R (p − c) = R p + t, avec t = c − R c = {t} : c ne bouge pas.',
    en: 'p ↦ c + R (p − c) = R p + t, with t = c − R c = {t}: c stays put.',
  },
};
