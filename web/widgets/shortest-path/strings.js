/**
 * Interface words of the shortest-path widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'shortestPath.title': {
    fr: 'q₁ ou −q₁ : le court chemin et le long',
    en: 'q₁ or −q₁: the short way and the long way',
  },
  'shortestPath.scene': {
    fr: 'deux objets menés de q₀ à q₁ au même instant t : à gauche par mix, sans test du signe, à droite par slerp, qui teste le signe ; en fil de fer, l’orientation visée',
    en: 'two bodies driven from q₀ to q₁ at the same instant t: on the left by mix, with no sign check, on the right by slerp, which checks the sign; in wireframe, the target orientation',
  },
  'shortestPath.hint': {
    fr: 'À gauche mix(q₀, q₁, t), à droite slerp(q₀, q₁, t). Glisser : tourner la vue.',
    en: 'Left mix(q₀, q₁, t), right slerp(q₀, q₁, t). Drag: turn the view.',
  },
  'shortestPath.start': { fr: 'Départ q₀', en: 'Start q₀' },
  'shortestPath.end': { fr: 'Arrivée q₁', en: 'End q₁' },
  'shortestPath.flip': { fr: 'Changer le signe de q₁', en: 'Flip the sign of q₁' },
  'shortestPath.q0': { fr: 'q₀ = {q}', en: 'q₀ = {q}' },
  'shortestPath.q1': { fr: 'q₁ = {q}', en: 'q₁ = {q}' },
  'shortestPath.same': {
    fr: 'q₁ et −q₁ ont la même matrice (écart {error}) : c’est la même rotation.',
    en: 'q₁ and −q₁ have the same matrix (off by {error}): it is the same rotation.',
  },
  'shortestPath.dotNegative': {
    fr: 'q₀·q₁ = {dot} < 0 : q₁ est dans l’hémisphère opposé à q₀.',
    en: 'q₀·q₁ = {dot} < 0: q₁ lies in the hemisphere opposite q₀.',
  },
  'shortestPath.dotPositive': {
    fr: 'q₀·q₁ = {dot} ≥ 0 : q₁ est dans l’hémisphère de q₀.',
    en: 'q₀·q₁ = {dot} ≥ 0: q₁ lies in the hemisphere of q₀.',
  },
  'shortestPath.tLabel': { fr: 'Instant t', en: 'Instant t' },
  'shortestPath.tSpoken': {
    fr: 'instant t de l’interpolation, en centièmes',
    en: 'instant t of the interpolation, in hundredths',
  },
  'shortestPath.play': { fr: 'Jouer de 0 à 1', en: 'Play from 0 to 1' },
  'shortestPath.pause': { fr: 'Pause', en: 'Pause' },
  'shortestPath.question': {
    fr: 'mix(q₀, q₁, t) de GLM interpole q₁ tel qu’il est donné, sans en tester le signe. Avec ce q₁, dans quel sens l’objet de gauche va-t-il tourner ?',
    en: 'GLM’s mix(q₀, q₁, t) interpolates q₁ as given, without checking its sign. With this q₁, which way will the body on the left turn?',
  },
  'shortestPath.short': {
    fr: 'par le court chemin, d’un angle θ ≤ 180°',
    en: 'the short way, by an angle θ ≤ 180°',
  },
  'shortestPath.long': { fr: 'par le long chemin, de 360° − θ', en: 'the long way, by 360° − θ' },
  'shortestPath.mix': {
    fr: 'mix (sans test) : l’objet a tourné de {now} ; il tournera de {total} en tout.',
    en: 'mix (no check): the body has turned by {now}; it will turn by {total} in all.',
  },
  'shortestPath.slerp': {
    fr: 'slerp (avec test) : l’objet a tourné de {now} ; il tournera de {total} en tout.',
    en: 'slerp (with the check): the body has turned by {now}; it will turn by {total} in all.',
  },
  'shortestPath.sum': {
    fr: 'Les deux angles font {sum} : θ et 360° − θ, les deux sens de la même rotation.',
    en: 'The two angles add up to {sum}: θ and 360° − θ, the two ways round to the same rotation.',
  },
  'shortestPath.agree': {
    fr: 'Ici q₀·q₁ ≥ 0 : mix et slerp suivent le même arc, le court. Changez le signe de q₁ pour les séparer.',
    en: 'Here q₀·q₁ ≥ 0: mix and slerp follow the same arc, the short one. Flip the sign of q₁ to part them.',
  },
  'shortestPath.rule': {
    fr: 'La règle : si q₀·q₁ < 0, remplacer q₁ par −q₁ (la même rotation) avant d’interpoler. slerp de GLM le fait ; mix ne le fait pas et suit q₁ tel qu’il est donné.',
    en: 'The rule: if q₀·q₁ < 0, replace q₁ by −q₁ (the same rotation) before interpolating. GLM’s slerp does it; mix does not, and follows q₁ as given.',
  },
  'shortestPath.equal': {
    fr: 'q₁ = ±q₀ : les deux orientations sont les mêmes, il n’y a rien à interpoler.',
    en: 'q₁ = ±q₀: the two orientations are the same; there is nothing to interpolate.',
  },
  'shortestPath.circle': {
    fr: 'le grand cercle de S³ qui passe par q₀ et q₁, avec −q₁, l’arc suivi par mix et celui suivi par slerp',
    en: 'the great circle of S³ through q₀ and q₁, with −q₁, the arc mix follows and the arc slerp follows',
  },
  'shortestPath.caption': {
    fr: 'Le grand cercle de S³ par q₀ et q₁ : en orange l’arc de mix, vers q₁ tel qu’il est ; en bleu celui de slerp, vers le plus proche de q₁ et −q₁ ; m et s, où en sont mix et slerp à l’instant t. L’objet tourne de deux fois l’arc.',
    en: 'The great circle of S³ through q₀ and q₁: in orange the arc of mix, towards q₁ as it is; in blue that of slerp, towards the nearer of q₁ and −q₁; m and s, where mix and slerp are at instant t. The body turns by twice the arc.',
  },
};
