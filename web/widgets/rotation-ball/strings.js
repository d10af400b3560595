/**
 * Interface words of the rotation-ball widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'rotationBall.title': {
    fr: 'La boule des rotations',
    en: 'The ball of rotations',
  },
  'rotationBall.bodyScene': {
    fr: 'l’objet tourné et l’axe fixe du tour',
    en: 'the turned body and the fixed axis of the turn',
  },
  'rotationBall.ballScene': {
    fr: 'la boule de rayon π, ses sphères de même angle et le point θu de la rotation',
    en: 'the ball of radius π, its spheres of equal angle and the point θu of the rotation',
  },
  'rotationBall.bodyTitle': { fr: 'L’objet', en: 'The body' },
  'rotationBall.ballTitle': { fr: 'Son point dans la boule', en: 'Its point in the ball' },
  'rotationBall.hint': {
    fr: 'Glisser sur l’objet : le tourner. Glisser ailleurs : tourner la vue. Les sphères grises sont les rotations de 60°, 120° et 180°.',
    en: 'Drag the body: turn it. Drag elsewhere: turn the view. The grey spheres are the rotations by 60°, 120° and 180°.',
  },
  'rotationBall.turn': {
    fr: 'Tour α autour de a = {axis}',
    en: 'Turn α about a = {axis}',
  },
  'rotationBall.turnSpoken': {
    fr: 'tour alpha autour de l’axe fixe',
    en: 'turn alpha about the fixed axis',
  },
  'rotationBall.question': {
    fr: 'Faites croître α. Quand l’angle de la rotation dépasse 180°, que fait le point ?',
    en: 'Make α grow. When the rotation’s angle goes past 180°, what does the point do?',
  },
  'rotationBall.leaves': { fr: 'il sort de la boule', en: 'it leaves the ball' },
  'rotationBall.stops': { fr: 'il s’arrête sur le bord', en: 'it stops on the boundary' },
  'rotationBall.jumps': {
    fr: 'il saute au point opposé du bord',
    en: 'it jumps to the opposite point of the boundary',
  },
  'rotationBall.back': { fr: 'il revient sur ses pas', en: 'it goes back the way it came' },
  'rotationBall.vector': {
    fr: 'θu = {vector}',
    en: 'θu = {vector}',
  },
  'rotationBall.angle': {
    fr: 'θ = |θu| = {degrees} = {radians} rad, au plus π = {pi}',
    en: 'θ = |θu| = {degrees} = {radians} rad, at most π = {pi}',
  },
  'rotationBall.axis': {
    fr: 'axe u = {axis}',
    en: 'axis u = {axis}',
  },
  'rotationBall.identity': {
    fr: 'C’est l’identité : le centre de la boule, et n’importe quel axe convient.',
    en: 'This is the identity: the centre of the ball, and any axis will do.',
  },
  'rotationBall.noJump': {
    fr: 'Le tour n’a pas encore fait dépasser 180° : faites croître α.',
    en: 'The turn has not yet taken the angle past 180°: make α grow.',
  },
  'rotationBall.jump': {
    fr: 'Au passage de 180° (α ≈ {alpha}) : le point saute de {from} à {to}, un écart de {gap}, alors que l’objet n’a tourné que de {turned} entre ces deux positions. Les deux bords opposés sont la même rotation.',
    en: 'Past 180° (α ≈ {alpha}): the point jumps from {from} to {to}, a gap of {gap}, while the body turned by only {turned} between those two positions. The two opposite sides are the same rotation.',
  },
};
