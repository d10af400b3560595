/**
 * Interface words of the sclerp-paths widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'sclerpPaths.title': {
    fr: 'ScLERP ou SLERP + LERP : deux chemins entre deux poses',
    en: 'ScLERP or SLERP + LERP: two paths between two poses',
  },
  'sclerpPaths.scene': {
    fr: 'un objet mené d’une pose à l’autre par ScLERP (en bleu, une hélice autour de l’axe de vissage dessiné en gris) et par SLERP + LERP (en orange), avec ses fantômes aux mêmes instants t',
    en: 'a body taken from one pose to the other by ScLERP (blue, a helix about the screw axis drawn in grey) and by SLERP + LERP (orange), with its ghosts at the same times t',
  },
  'sclerpPaths.hint': {
    fr: 'Bleu : ScLERP ; orange : SLERP + LERP ; gris : l’axe de vissage. Glisser : tourner la vue.',
    en: 'Blue: ScLERP; orange: SLERP + LERP; grey: the screw axis. Drag: turn the view.',
  },
  'sclerpPaths.tLabel': { fr: 'Instant t', en: 'Time t' },
  'sclerpPaths.tSpoken': { fr: 'instant t, en centièmes', en: 'time t, in hundredths' },
  'sclerpPaths.angleSpoken': {
    fr: 'angle de la rotation de la seconde pose, en degrés',
    en: 'angle of the rotation of the second pose, in degrees',
  },
  'sclerpPaths.presets': { fr: 'Seconde pose :', en: 'Second pose:' },
  'sclerpPaths.screw': { fr: 'décalée de côté', en: 'moved sideways' },
  'sclerpPaths.slide': { fr: 'glissée le long de l’axe', en: 'slid along the axis' },
  'sclerpPaths.axis': {
    fr: 'Vissage de la première pose à la seconde : rotation de {angle} autour de l’axe de direction {direction} passant par {point}, glissement {slide} le long de l’axe.',
    en: 'Screw from the first pose to the second: a rotation by {angle} about the axis of direction {direction} through {point}, a slide of {slide} along it.',
  },
  'sclerpPaths.noAxis': {
    fr: 'Les deux poses ont la même orientation : le vissage est une translation pure, sans axe.',
    en: 'The two poses have the same orientation: the screw is a pure translation, with no axis.',
  },
  'sclerpPaths.now': {
    fr: 'À t = {t} : ScLERP porte le point en {sclerp}, SLERP + LERP en {separate} ; écart {gap}.',
    en: 'At t = {t}: ScLERP takes the point to {sclerp}, SLERP + LERP to {separate}; gap {gap}.',
  },
  'sclerpPaths.same': {
    fr: 'Même rotation à chaque t : l’écart est le même pour tous les points du corps (à l’origine du corps : {gap}).',
    en: 'The same rotation at every t: the gap is the same for every point of the body (at the body’s origin: {gap}).',
  },
  'sclerpPaths.widest': {
    fr: 'Écart le plus grand : {gap} à t = {t} ; entre les extrémités, le plus petit vaut {least}.',
    en: 'Widest gap: {gap} at t = {t}; between the ends, the smallest is {least}.',
  },
  'sclerpPaths.question': {
    fr: 'À un même instant t strictement entre 0 et 1, les deux trajectoires du point se rejoignent-elles ?',
    en: 'At one same time t strictly between 0 and 1, do the two trajectories of the point meet?',
  },
  'sclerpPaths.never': { fr: 'jamais : seulement aux extrémités', en: 'never: only at the ends' },
  'sclerpPaths.middle': { fr: 'une fois, à t = ½', en: 'once, at t = ½' },
  'sclerpPaths.always': { fr: 'partout : c’est la même courbe', en: 'everywhere: it is the same curve' },
};
