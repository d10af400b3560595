/**
 * Interface words of the euler-chart widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'eulerChart.title': {
    fr: 'Les angles d’Euler comme coordonnées : où la carte se déchire',
    en: 'Euler angles as coordinates: where the chart tears',
  },
  'eulerChart.scene': {
    fr: 'la boule des rotations (θu/π, rayon 1) : la surface des rotations dont l’angle du milieu est fixé, et la boucle des rotations données par un cercle de triplets',
    en: 'the ball of rotations (θu/π, radius 1): the surface of the rotations whose middle angle is fixed, and the loop of the rotations a circle of triples gives',
  },
  'eulerChart.hint': {
    fr: 'Points gris : toutes les rotations (φ, θ, ψ) pour ce θ. Trait orange : le cercle de triplets (φ₀ + t, θ, ψ₀ ± t). Glisser : tourner la vue.',
    en: 'Grey points: every rotation (φ, θ, ψ) for this θ. Orange line: the circle of triples (φ₀ + t, θ, ψ₀ ± t). Drag: turn the view.',
  },
  'eulerChart.distance': {
    fr: 'distance d de l’angle du milieu au blocage',
    en: 'distance d of the middle angle to the lock',
  },
  'eulerChart.middle': {
    fr: 'Séquence {seq} ({kind}) : angle du milieu θ = {middle}, à {distance} du blocage.',
    en: 'Sequence {seq} ({kind}): middle angle θ = {middle}, {distance} from the lock.',
  },
  'eulerChart.intrinsic': { fr: 'intrinsèque', en: 'intrinsic' },
  'eulerChart.extrinsic': { fr: 'extrinsèque', en: 'extrinsic' },
  'eulerChart.family': {
    fr: 'Le cercle de triplets : (φ₀ + t, θ, ψ₀ {sign} t), t de 0 à 360°, long de {length} dans l’espace des triplets.',
    en: 'The circle of triples: (φ₀ + t, θ, ψ₀ {sign} t), t from 0 to 360°, {length} long in the space of triples.',
  },
  'eulerChart.question': {
    fr: 'Quand d tend vers 0, que devient la boucle des rotations données par ce cercle de triplets ?',
    en: 'As d goes to 0, what becomes of the loop of rotations this circle of triples gives?',
  },
  'eulerChart.point': { fr: 'elle se réduit à un point', en: 'it shrinks to a point' },
  'eulerChart.same': { fr: 'elle garde sa taille', en: 'it keeps its size' },
  'eulerChart.grows': { fr: 'elle grandit', en: 'it grows' },
  'eulerChart.spread': {
    fr: 'Les rotations de la boucle sont au plus à {spread} de celle de t = 0 (distance géodésique).',
    en: 'The rotations of the loop are at most {spread} away from the one at t = 0 (geodesic distance).',
  },
  'eulerChart.collapsed': {
    fr: 'Au blocage, tout le cercle de triplets donne une seule rotation, et la surface se réduit à une ligne : la carte n’y est plus inversible.',
    en: 'At the lock the whole circle of triples gives one single rotation, and the surface shrinks to a line: the chart cannot be inverted there.',
  },
  'eulerChart.flaw': {
    fr: 'Aucune carte à trois nombres n’échappe à un tel défaut : l’espace des rotations est borné et refermé sur lui-même, une carte lisse et inversible de tout l’espace n’existe pas. La latitude et la longitude ont le même défaut aux pôles de la sphère.',
    en: 'No chart of three numbers escapes such a flaw: the space of rotations is bounded and closed on itself, and no smooth invertible chart of the whole space exists. Latitude and longitude have the same flaw at the poles of the sphere.',
  },
};
