/**
 * Interface words of the euler-detour widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'eulerDetour.title': {
    fr: 'Interpoler les angles, ou interpoler la rotation',
    en: 'Interpolating the angles, or interpolating the rotation',
  },
  'eulerDetour.scene': {
    fr: 'deux objets entre les deux mêmes orientations : à gauche par les angles d’Euler interpolés, à droite par la SLERP, avec la trace du bout de leur nez',
    en: 'two bodies between the same two orientations: on the left by interpolated Euler angles, on the right by SLERP, with the trace of the tip of their nose',
  },
  'eulerDetour.hint': {
    fr: 'À gauche, les angles interpolés (trace orange) ; à droite, la SLERP (trace bleue). Glisser : tourner la vue.',
    en: 'Left, the interpolated angles (orange trace); right, SLERP (blue trace). Drag: turn the view.',
  },
  'eulerDetour.start': { fr: 'Orientation de départ', en: 'Start orientation' },
  'eulerDetour.end': { fr: 'Orientation d’arrivée', en: 'End orientation' },
  'eulerDetour.presets': { fr: 'Exemples :', en: 'Examples:' },
  'eulerDetour.preset.far': { fr: 'loin du blocage', en: 'far from the lock' },
  'eulerDetour.preset.middle': { fr: 'tangage de 60°', en: 'pitch of 60°' },
  'eulerDetour.preset.lock': { fr: 'près du blocage', en: 'near the lock' },
  'eulerDetour.tLabel': { fr: 'Avancement t', en: 'Progress t' },
  'eulerDetour.tSpoken': { fr: 'avancement t, en centièmes', en: 'progress t, in hundredths' },
  'eulerDetour.now': {
    fr: 'À t = {t}, angles interpolés : {angles}.',
    en: 'At t = {t}, interpolated angles: {angles}.',
  },
  'eulerDetour.question': {
    fr: 'De l’orientation de départ à celle d’arrivée, lequel des deux objets tourne le moins en chemin ?',
    en: 'From the start orientation to the end one, which of the two bodies turns less on the way?',
  },
  'eulerDetour.euler': { fr: 'celui des angles interpolés', en: 'the one of the interpolated angles' },
  'eulerDetour.slerp': { fr: 'celui de la SLERP', en: 'the SLERP one' },
  'eulerDetour.same': { fr: 'ils tournent autant', en: 'they turn as much' },
  'eulerDetour.distance': {
    fr: 'Les deux orientations sont à {distance} l’une de l’autre (angle de R₀ᵀR₁).',
    en: 'The two orientations are {distance} apart (angle of R₀ᵀR₁).',
  },
  'eulerDetour.eulerLength': {
    fr: 'Angles interpolés : {total} de rotation en tout, dont {sofar} jusqu’à t.',
    en: 'Interpolated angles: {total} of rotation in all, {sofar} of it up to t.',
  },
  'eulerDetour.slerpLength': {
    fr: 'SLERP : {total} en tout, dont {sofar} jusqu’à t, à vitesse constante.',
    en: 'SLERP: {total} in all, {sofar} of it up to t, at a constant speed.',
  },
  'eulerDetour.gap': {
    fr: 'À t = {t}, les deux objets sont à {gap} l’un de l’autre.',
    en: 'At t = {t}, the two bodies are {gap} apart.',
  },
  'eulerDetour.ratio': {
    fr: 'Le chemin des angles est {ratio} fois plus long.',
    en: 'The path of the angles is {ratio} times as long.',
  },
};
