/**
 * Interface words of the chain-of-frames widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'chain.title': { fr: 'Une chaîne de trois repères', en: 'A chain of three frames' },
  'chain.scene': {
    fr: 'le repère 0, le repère 1 tourné dans le repère 0, le repère 2 tourné dans le repère 1 et le point P',
    en: 'frame 0, frame 1 turned in frame 0, frame 2 turned in frame 1, and the point P',
  },
  'chain.hint': {
    fr: 'Glisser sur l’objet : tourner le repère 2 (une fois montré). Ailleurs : tourner la vue.',
    en: 'Drag on the object: turn frame 2 (once shown). Elsewhere: turn the view.',
  },
  'chain.question': {
    fr: 'Le repère 1 est le repère 0 tourné de {angle1} autour de {axis1} ; le repère 2 est le repère 1 tourné de {angle2} autour de {axis2}. Avant de voir le repère 2 : où pointe {axis}, lu dans le repère 0 ?',
    en: 'Frame 1 is frame 0 turned by {angle1} about {axis1}; frame 2 is frame 1 turned by {angle2} about {axis2}. Before you see frame 2: where does {axis} point, read in frame 0?',
  },
  'chain.skip': { fr: 'Montrer sans prédire', en: 'Show without predicting' },
  'chain.right': {
    fr: 'Juste : {axis} = ⁰R₁ ¹R₂ (0, 0, 1) = {answer}.',
    en: 'Right: {axis} = ⁰R₁ ¹R₂ (0, 0, 1) = {answer}.',
  },
  'chain.reversed': {
    fr: 'Non : {guess}, c’est ce que donne ¹R₂ ⁰R₁, le produit dans le mauvais ordre. {axis} = ⁰R₁ ¹R₂ (0, 0, 1) = {answer}.',
    en: 'No: {guess} is what ¹R₂ ⁰R₁ gives, the product in the wrong order. {axis} = ⁰R₁ ¹R₂ (0, 0, 1) = {answer}.',
  },
  'chain.wrong': {
    fr: 'Non : {axis} = ⁰R₁ ¹R₂ (0, 0, 1) = {answer}.',
    en: 'No: {axis} = ⁰R₁ ¹R₂ (0, 0, 1) = {answer}.',
  },
  'chain.skipped': {
    fr: 'Réponse : {axis} = ⁰R₁ ¹R₂ (0, 0, 1) = {answer}.',
    en: 'Answer: {axis} = ⁰R₁ ¹R₂ (0, 0, 1) = {answer}.',
  },
  'chain.turns': { fr: 'Les deux rotations', en: 'The two turns' },
  'chain.axis1': { fr: 'Repère 1 : autour de', en: 'Frame 1: about' },
  'chain.axis2': { fr: 'Repère 2 : autour de', en: 'Frame 2: about' },
  'chain.hidden': {
    fr: '⁰R₂ apparaît après votre prédiction.',
    en: '⁰R₂ appears after your prediction.',
  },
  'chain.check': {
    fr: 'Les axes du repère 2 écrits dans le repère 0 (⁰R₁ appliquée aux colonnes de ¹R₂) redonnent ⁰R₂ : écart {gap}°. Le produit dans l’autre ordre, ¹R₂ ⁰R₁, en diffère de {reversed}°.',
    en: 'Frame 2’s axes written in frame 0 (⁰R₁ applied to the columns of ¹R₂) give ⁰R₂ back: {gap}° apart. The product the other way round, ¹R₂ ⁰R₁, is {reversed}° away from it.',
  },
  'chain.commute': {
    fr: 'Les axes du repère 2 écrits dans le repère 0 (⁰R₁ appliquée aux colonnes de ¹R₂) redonnent ⁰R₂ : écart {gap}°. Ici les deux rotations commutent : ¹R₂ ⁰R₁ donne la même matrice.',
    en: 'Frame 2’s axes written in frame 0 (⁰R₁ applied to the columns of ¹R₂) give ⁰R₂ back: {gap}° apart. Here the two turns commute: ¹R₂ ⁰R₁ gives the same matrix.',
  },
  'chain.point': { fr: 'p² : coordonnées dans le repère 2', en: 'p²: coordinates in frame 2' },
  'chain.angleSpoken': {
    fr: 'angle θ{frame} dont tourne le repère {frame}',
    en: 'angle θ{frame} by which frame {frame} turns',
  },
  'chain.coordinateSpoken': {
    fr: 'coordonnée {n} du point p dans le repère 2',
    en: 'coordinate {n} of the point p in frame 2',
  },
};
