/**
 * Interface words of the interpolation-racers widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'racers.title': { fr: 'LERP, NLERP, SLERP : trois coureurs', en: 'LERP, NLERP, SLERP: three racers' },
  'racers.scene': {
    fr: 'trois objets tournés de q₀ vers q₁ : de gauche à droite par LERP, NLERP et SLERP',
    en: 'three bodies turned from q₀ towards q₁: from left to right by LERP, NLERP and SLERP',
  },
  'racers.hint': {
    fr: 'De gauche à droite : LERP (agrandi ou réduit par |⁠q⁠|⁠²), NLERP, SLERP. Glisser : tourner la vue.',
    en: 'Left to right: LERP (scaled by |⁠q⁠|⁠²), NLERP, SLERP. Drag: turn the view.',
  },
  'racers.angleSpoken': {
    fr: 'angle de la rotation de q₀ à q₁, en degrés',
    en: 'angle of the rotation from q₀ to q₁, in degrees',
  },
  'racers.tLabel': { fr: 'Avancement t', en: 'Progress t' },
  'racers.tSpoken': { fr: 'avancement t, en centièmes', en: 'progress t, in hundredths' },
  'racers.question': {
    fr: 'Pour θ = 180°, combien de fois NLERP va-t-il plus vite au plus rapide qu’au plus lent ?',
    en: 'For θ = 180°, how many times faster is NLERP at its fastest than at its slowest?',
  },
  'racers.one': { fr: '1 : vitesse constante', en: '1: constant speed' },
  'racers.sqrt2': { fr: 'environ 1,4', en: 'about 1.4' },
  'racers.two': { fr: '2', en: '2' },
  'racers.four': { fr: '4', en: '4' },
  'racers.circle': {
    fr: 'le grand cercle de S³ par q₀ et q₁, à plat : la corde de LERP, l’arc de NLERP et de SLERP, et les trois points à t',
    en: 'the great circle of S³ through q₀ and q₁, flat: the chord of LERP, the arc of NLERP and SLERP, and the three points at t',
  },
  'racers.caption': {
    fr: 'Le grand cercle de q₀ et q₁ : L sur la corde, N et S sur l’arc.',
    en: 'The great circle of q₀ and q₁: L on the chord, N and S on the arc.',
  },
  'racers.plot': {
    fr: 'la vitesse angulaire de chaque chemin en fonction de t',
    en: 'the angular speed of each path against t',
  },
  'racers.speedAxis': { fr: 'vitesse (°/unité de t)', en: 'speed (°/unit of t)' },
  'racers.legendLerp': { fr: 'LERP (même vitesse que NLERP)', en: 'LERP (same speed as NLERP)' },
  'racers.legendNlerp': { fr: 'NLERP', en: 'NLERP' },
  'racers.legendSlerp': { fr: 'SLERP', en: 'SLERP' },
  'racers.norm': {
    fr: 'LERP à t = {t} : norme |⁠q⁠| = {norm}, l’objet est mis à l’échelle {scale}.',
    en: 'LERP at t = {t}: norm |⁠q⁠| = {norm}, the body is scaled by {scale}.',
  },
  'racers.speeds': {
    fr: 'Vitesses à t = {t} : NLERP {nlerp}, SLERP {slerp} (°/unité de t).',
    en: 'Speeds at t = {t}: NLERP {nlerp}, SLERP {slerp} (°/unit of t).',
  },
  'racers.ratio': {
    fr: 'NLERP va de {min} à {max} : rapport {ratio} ; SLERP reste à {slerp}.',
    en: 'NLERP goes from {min} to {max}: ratio {ratio}; SLERP stays at {slerp}.',
  },
  'racers.ahead': {
    fr: 'À t = {t}, NLERP est à {gap} de SLERP.',
    en: 'At t = {t}, NLERP is {gap} away from SLERP.',
  },
  'racers.projection': {
    fr: 'la projection stéréographique de S³ depuis −1 : le grand arc de q₀ à q₁, un trait par dixième de t pour chaque méthode, et les trois coureurs à t',
    en: 'the stereographic projection of S³ from −1: the great arc from q₀ to q₁, a tick every tenth of t for each method, and the three racers at t',
  },
  'racers.projectionCaption': {
    fr: 'S³ projetée depuis −1 comme à la leçon 4 (1 au centre, les demi-tours sur la sphère) : l’arc de q₀ à q₁, un trait par dixième de t pour S (SLERP), N (NLERP) et L (LERP). Les points de LERP, à l’intérieur de S³, n’ont pas d’image : divisés par |⁠q|⁠, ce sont ceux de NLERP ; une perle orange les marque sur les traits de NLERP, à |⁠q|⁠ de leur longueur.',
    en: 'S³ projected from −1 as in lesson 4 (1 at the centre, the half turns on the sphere): the arc from q₀ to q₁, a tick every tenth of t for S (SLERP), N (NLERP) and L (LERP). LERP’s points, inside S³, have no image: divided by |⁠q|⁠ they are NLERP’s; an orange bead marks them on NLERP’s ticks, at |⁠q|⁠ of their length.',
  },
  'racers.ticks': {
    fr: 'D’un trait au suivant, SLERP tourne toujours de {slerp} ; NLERP de {ends} aux bouts et jusqu’à {middle} au milieu ; la norme |⁠q|⁠ de LERP descend à {norm}. La projection étire S³ loin de son centre : des pas égaux y paraissent plus longs vers q₁.',
    en: 'From one tick to the next, SLERP always turns by {slerp}; NLERP by {ends} at the ends and up to {middle} in the middle; LERP’s norm |⁠q|⁠ sags to {norm}. The projection stretches S³ away from its centre: equal steps look longer towards q₁.',
  },
};
