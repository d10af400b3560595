/**
 * Interface words of the rotation-distance widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'rotationDistance.title': {
    fr: 'La distance entre deux rotations',
    en: 'The distance between two rotations',
  },
  'rotationDistance.scene': {
    fr: 'deux objets : à gauche tourné par R₁, à droite par R₂',
    en: 'two bodies: on the left turned by R₁, on the right by R₂',
  },
  'rotationDistance.hint': {
    fr: 'À gauche R₁, à droite R₂, chacun avec ses axes. Glisser : tourner la vue.',
    en: 'Left R₁, right R₂, each with its axes. Drag: turn the view.',
  },
  'rotationDistance.first': { fr: 'Première rotation R₁', en: 'First rotation R₁' },
  'rotationDistance.second': { fr: 'Seconde rotation R₂', en: 'Second rotation R₂' },
  'rotationDistance.presets': { fr: 'Exemples :', en: 'Examples:' },
  'rotationDistance.preset.wrap': { fr: 'de part et d’autre de ±180°', en: 'either side of ±180°' },
  'rotationDistance.preset.lock': { fr: 'près du blocage', en: 'near the lock' },
  'rotationDistance.preset.far': { fr: 'vraiment éloignées', en: 'truly far apart' },
  'rotationDistance.naive': {
    fr: 'Distance euclidienne des triplets : √(Δφ² + Δθ² + Δψ²) = {distance}',
    en: 'Euclidean distance of the triples: √(Δφ² + Δθ² + Δψ²) = {distance}',
  },
  'rotationDistance.question': {
    fr: 'Les deux triplets d’angles sont à {distance} l’un de l’autre. Et les deux rotations ?',
    en: 'The two triples of angles are {distance} apart. And the two rotations?',
  },
  'rotationDistance.near': { fr: 'proches : moins de 30°', en: 'close: less than 30°' },
  'rotationDistance.far': { fr: 'éloignées : plus de 30°', en: 'far apart: more than 30°' },
  'rotationDistance.quats': { fr: 'q₁ = {q1}\nq₂ = {q2}', en: 'q₁ = {q1}\nq₂ = {q2}' },
  'rotationDistance.dot': {
    fr: 'q₁·q₂ = {dot} (la partie réelle de q₁* q₂)',
    en: 'q₁·q₂ = {dot} (the real part of q₁* q₂)',
  },
  'rotationDistance.geodesic': {
    fr: 'Distance des rotations : 2 acos |q₁·q₂| = {geodesic} ; angle de R₁ᵀR₂ : {relative}',
    en: 'Distance of the rotations: 2 acos |q₁·q₂| = {geodesic}; angle of R₁ᵀR₂: {relative}',
  },
  'rotationDistance.ratio': {
    fr: 'Les triplets sont {ratio} fois plus éloignés que les rotations.',
    en: 'The triples are {ratio} times as far apart as the rotations.',
  },
  'rotationDistance.same': {
    fr: 'Les deux triplets donnent la même rotation : leur distance ne dit rien.',
    en: 'The two triples give the same rotation: their distance means nothing.',
  },
  'rotationDistance.alongLabel': { fr: 'Le long de la géodésique', en: 'Along the geodesic' },
  'rotationDistance.alongSpoken': {
    fr: 'position t le long de la géodésique de R₁ à R₂, en pour cent',
    en: 'position t along the geodesic from R₁ to R₂, in percent',
  },
  'rotationDistance.along': {
    fr: 'En t = {t} (objet bleu, point q(t)) : à {from} de R₁ et à {to} de R₂ ; la somme est la distance, le chemin le plus court est un seul tour autour d’un axe.',
    en: 'At t = {t} (blue body, point q(t)): {from} from R₁ and {to} from R₂; they add up to the distance, and the shortest way is one turn about one axis.',
  },
  'rotationDistance.circle': {
    fr: 'le grand cercle de S³ qui passe par q₁ et q₂, avec −q₁, −q₂ et l’arc géodésique le plus court de q₁ à ±q₂',
    en: 'the great circle of S³ through q₁ and q₂, with −q₁, −q₂ and the shortest geodesic arc from q₁ to ±q₂',
  },
  'rotationDistance.caption': {
    fr: 'Le grand cercle de S³ par q₁ et q₂ : l’arc bleu, vers q₂ ou vers −q₂ (la même rotation), mesure la moitié de l’angle entre les rotations.',
    en: 'The great circle of S³ through q₁ and q₂: the blue arc, to q₂ or to −q₂ (the same rotation), is half the angle between the rotations.',
  },
};
