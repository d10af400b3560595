/**
 * Interface words of the axis-angle-pairs widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'axisAnglePairs.title': {
    fr: 'Un axe et un angle, mais pas uniques',
    en: 'One axis and one angle, but not unique',
  },
  'axisAnglePairs.scene': {
    fr: 'l’objet tourné par R(θ, u), son axe, et la copie tournée par le second couple',
    en: 'the body turned by R(θ, u), its axis, and the copy turned by the second pair',
  },
  'axisAnglePairs.change': { fr: 'Former un second couple (θ′, u′) :', en: 'Make a second pair (θ′, u′):' },
  'axisAnglePairs.op.flipBoth': { fr: '(−θ, −u)', en: '(−θ, −u)' },
  'axisAnglePairs.op.flipAxis': { fr: '(θ, −u)', en: '(θ, −u)' },
  'axisAnglePairs.op.addTurn': { fr: '(θ + 360°, u)', en: '(θ + 360°, u)' },
  'axisAnglePairs.op.subtractTurn': { fr: '(θ − 360°, u)', en: '(θ − 360°, u)' },
  'axisAnglePairs.special': { fr: 'Cas particuliers :', en: 'Special cases:' },
  'axisAnglePairs.zero': { fr: 'θ = 0', en: 'θ = 0' },
  'axisAnglePairs.half': { fr: 'θ = 180°', en: 'θ = 180°' },
  'axisAnglePairs.question': {
    fr: 'Le couple {pair} donne-t-il la même rotation que (θ, u) ?',
    en: 'Does the pair {pair} give the same rotation as (θ, u)?',
  },
  'axisAnglePairs.yes': { fr: 'Oui, la même', en: 'Yes, the same' },
  'axisAnglePairs.no': { fr: 'Non, une autre', en: 'No, another one' },
  'axisAnglePairs.pick': {
    fr: 'Choisissez un second couple ci-dessus.',
    en: 'Pick a second pair above.',
  },
  'axisAnglePairs.distance': {
    fr: 'Écart entre les deux rotations : {distance}° — {verdict}',
    en: 'Distance between the two rotations: {distance}° — {verdict}',
  },
  'axisAnglePairs.same': { fr: 'la même rotation', en: 'the same rotation' },
  'axisAnglePairs.different': { fr: 'deux rotations différentes', en: 'two different rotations' },
  'axisAnglePairs.angleSpoken': {
    fr: 'angle θ de la rotation autour de u',
    en: 'angle θ of the rotation about u',
  },
};
