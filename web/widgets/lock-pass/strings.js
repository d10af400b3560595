/**
 * Interface words of the lock-pass widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'lockPass.title': {
    fr: 'Traverser le blocage : les angles au cours du temps',
    en: 'Passing the lock: the angles over time',
  },
  'lockPass.hint': {
    fr: 'Le corps tourne à vitesse constante autour d’un axe fixe (flèche orange). Glisser : tourner la vue.',
    en: 'The body turns at a constant speed about a fixed axis (orange arrow). Drag: turn the view.',
  },
  'lockPass.scene': {
    fr: 'le corps qui tourne autour d’un axe fixe',
    en: 'the body turning about a fixed axis',
  },
  'lockPass.sequence': { fr: 'Séquence (intrinsèque)', en: 'Sequence (intrinsic)' },
  'lockPass.closest': {
    fr: 'plus petite distance de θ au blocage',
    en: 'smallest distance of θ to the lock',
  },
  'lockPass.time': { fr: 'Temps', en: 'Time' },
  'lockPass.timeSpoken': { fr: 'temps en secondes', en: 'time in seconds' },
  'lockPass.play': { fr: 'Lecture', en: 'Play' },
  'lockPass.pause': { fr: 'Pause', en: 'Pause' },
  'lockPass.question': {
    fr: 'Le corps tourne régulièrement et passe près du blocage. Que font φ et ψ à ce moment ?',
    en: 'The body turns steadily and passes close to the lock. What do φ and ψ do then?',
  },
  'lockPass.smooth': {
    fr: 'Ils varient régulièrement, comme le corps',
    en: 'They change steadily, like the body',
  },
  'lockPass.fast': {
    fr: 'Ils tournent d’un coup de près d’un demi-tour',
    en: 'They swing through nearly half a turn at once',
  },
  'lockPass.stop': { fr: 'Ils s’arrêtent un instant', en: 'They stop for a moment' },
  'lockPass.anglesPlot': {
    fr: 'Les trois angles (degrés) en fonction du temps',
    en: 'The three angles (degrees) against time',
  },
  'lockPass.ratesPlot': {
    fr: 'Leurs vitesses (degrés par seconde) en fonction du temps',
    en: 'Their rates (degrees per second) against time',
  },
  'lockPass.now': {
    fr: 't = {time} s : φ = {phi}, θ = {theta}, ψ = {psi} ; θ est à {distance} du blocage.',
    en: 't = {time} s: φ = {phi}, θ = {theta}, ψ = {psi}; θ is {distance} from the lock.',
  },
  'lockPass.peak': {
    fr: 'Vitesse maximale de φ ou ψ : {peak}/s, pour un corps qui tourne à {speed}/s ({ratio} fois plus). Prévu par ω / sin d : {predicted}/s.',
    en: 'Peak rate of φ or ψ: {peak}/s, for a body turning at {speed}/s ({ratio} times as fast). Predicted by ω / sin d: {predicted}/s.',
  },
  'lockPass.through': {
    fr: 'Le chemin passe par le blocage : φ et ψ sautent d’un demi-tour entre deux instants (vitesse {peak}/s, limitée seulement par le pas de temps).',
    en: 'The path goes through the lock: φ and ψ jump by half a turn between two instants (rate {peak}/s, bounded only by the time step).',
  },
  'lockPass.right': {
    fr: 'Le corps, lui, tourne toujours à la même vitesse : la singularité est celle des angles.',
    en: 'The body itself always turns at the same speed: the singularity belongs to the angles.',
  },
};
