/**
 * Interface words of the turn-towards widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'turnTowards.title': {
    fr: 'Tourner vers une cible, quelle que soit la cadence',
    en: 'Turning towards a target, whatever the frame rate',
  },
  'turnTowards.scene': {
    fr: 'deux têtes tournées vers la même cible, image après image : à gauche avec le facteur naïf k·dt, à droite avec le facteur amorti 1 − e^(−k·dt) ; en fil de fer, la cible',
    en: 'two heads turned towards the same target, frame after frame: on the left with the naive factor k·dt, on the right with the damped factor 1 − e^(−k·dt); in wireframe, the target',
  },
  'turnTowards.hint': {
    fr: 'À chaque image : q ← slerp(q, cible, facteur). À gauche k·dt, à droite 1 − e^(−k·dt). Glisser : tourner la vue.',
    en: 'Each frame: q ← slerp(q, target, factor). Left k·dt, right 1 − e^(−k·dt). Drag: turn the view.',
  },
  'turnTowards.fps': { fr: 'Cadence', en: 'Frame rate' },
  'turnTowards.fpsValue': { fr: '{fps} images/s', en: '{fps} fps' },
  'turnTowards.rateLabel': { fr: 'Vitesse k', en: 'Rate k' },
  'turnTowards.rateSpoken': { fr: 'vitesse k, par seconde', en: 'rate k, per second' },
  'turnTowards.rateValue': { fr: '{k} /s', en: '{k} /s' },
  'turnTowards.timeLabel': { fr: 'Temps écoulé', en: 'Time elapsed' },
  'turnTowards.timeSpoken': { fr: 'temps écoulé, en secondes', en: 'time elapsed, in seconds' },
  'turnTowards.timeValue': { fr: '{time} s ({frames} images)', en: '{time} s ({frames} frames)' },
  'turnTowards.play': { fr: 'Jouer 2 s', en: 'Play 2 s' },
  'turnTowards.pause': { fr: 'Pause', en: 'Pause' },
  'turnTowards.factors': {
    fr: 'Par image (dt = 1/{fps} s) : facteur naïf k·dt = {naive} ; facteur amorti 1 − e^(−k·dt) = {damped}.',
    en: 'Per frame (dt = 1/{fps} s): naive factor k·dt = {naive}; damped factor 1 − e^(−k·dt) = {damped}.',
  },
  'turnTowards.start': {
    fr: 'Au départ, la tête est à {angle} de la cible.',
    en: 'At the start the head is {angle} from the target.',
  },
  'turnTowards.question': {
    fr: 'Le même code, q ← slerp(q, cible, k·dt) à chaque image, tourne une fois à 30 images/s, une fois à 144 images/s. Au bout de {time} s, où en est la tête ?',
    en: 'The same code, q ← slerp(q, target, k·dt) each frame, runs once at 30 fps and once at 144 fps. After {time} s, where is the head?',
  },
  'turnTowards.same': { fr: 'au même endroit dans les deux cas', en: 'in the same place both times' },
  'turnTowards.ahead30': { fr: 'plus près de la cible à 30 images/s', en: 'nearer the target at 30 fps' },
  'turnTowards.ahead144': { fr: 'plus près de la cible à 144 images/s', en: 'nearer the target at 144 fps' },
  'turnTowards.tableCaption': {
    fr: 'Angle qui reste jusqu’à la cible au bout de {time} s',
    en: 'Angle left to the target after {time} s',
  },
  'turnTowards.rate': { fr: 'cadence', en: 'frame rate' },
  'turnTowards.naive': { fr: 'naïf', en: 'naive' },
  'turnTowards.damped': { fr: 'amorti', en: 'damped' },
  'turnTowards.limit': {
    fr: 'L’amortissement laisse θ₀·e^(−kt) = {angle} quelle que soit la cadence : (1 − f)ⁿ = e^(−k·n·dt) = e^(−kt). Le facteur naïf donne (1 − k·dt)ⁿ, qui dépend de dt.',
    en: 'Damping leaves θ₀·e^(−kt) = {angle} whatever the frame rate: (1 − f)ⁿ = e^(−k·n·dt) = e^(−kt). The naive factor gives (1 − k·dt)ⁿ, which depends on dt.',
  },
  'turnTowards.gap': {
    fr: 'Naïf : {gap} d’écart entre 30 et 144 images/s. Amorti : {dampedGap}.',
    en: 'Naive: {gap} apart between 30 and 144 fps. Damped: {dampedGap}.',
  },
  'turnTowards.three': {
    fr: 'Quaternion.slerp de three.js, appelé comme dans la boucle d’un moteur de jeu, et le cœur (core.turnTowards) : écart {error} sur les composantes.',
    en: 'three.js’s Quaternion.slerp, called as in a game engine’s loop, and the core (core.turnTowards): off by {error} in the components.',
  },
  'turnTowards.threeNlerp': {
    fr: 'Près de la cible (q·cible ≥ 0,9995, moins de 3,6°), Quaternion.slerp de three.js ne fait plus SLERP mais NLERP : c’est de là que vient l’écart, minuscule mais bien réel.',
    en: 'Near the target (q·target ≥ 0.9995, within 3.6°), three.js’s Quaternion.slerp no longer does SLERP but NLERP: that is where the gap comes from, tiny but real.',
  },
  'turnTowards.plot': {
    fr: 'l’angle qui reste jusqu’à la cible en fonction du temps, de 0 à 2 s, naïf et amorti, à 30 et à 144 images par seconde',
    en: 'the angle left to the target against time, from 0 to 2 s, naive and damped, at 30 and at 144 frames per second',
  },
  'turnTowards.plotCaption': {
    fr: 'Angle restant (degrés) en fonction du temps (s). Les deux courbes amorties se superposent.',
    en: 'Angle left (degrees) against time (s). The two damped curves lie on each other.',
  },
  'turnTowards.gapPlot': {
    fr: 'l’écart de chaque courbe à θ₀·e^(−kt) en fonction du temps : nul pour l’amortissement à toute cadence, négatif pour le facteur naïf, d’autant plus que la cadence est basse',
    en: 'how far each curve is from θ₀·e^(−kt) against time: zero for damping at any frame rate, negative for the naive factor, the more so the lower the frame rate',
  },
  'turnTowards.gapCaption': {
    fr: 'Angle restant moins θ₀·e^(−kt) (degrés) : les courbes amorties restent sur 0, les naïves s’en écartent, chacune à sa façon.',
    en: 'Angle left minus θ₀·e^(−kt) (degrees): the damped curves stay on 0, the naive ones leave it, each its own way.',
  },
  'turnTowards.axisGap': { fr: 'écart (°)', en: 'gap (°)' },
  'turnTowards.axisTime': { fr: 't (s)', en: 't (s)' },
  'turnTowards.axisAngle': { fr: 'angle (°)', en: 'angle (°)' },
  'turnTowards.legendNaive': { fr: 'naïf, {fps} images/s', en: 'naive, {fps} fps' },
  'turnTowards.legendDamped': { fr: 'amorti, {fps} images/s', en: 'damped, {fps} fps' },
};
