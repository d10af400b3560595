/**
 * Interface words of the euler-angle-input control, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'euler.angles': { fr: 'Angles d’Euler {seq} ({kind})', en: 'Euler angles {seq} ({kind})' },
  'euler.intrinsic': { fr: 'intrinsèques, axes mobiles', en: 'intrinsic, moving axes' },
  'euler.extrinsic': { fr: 'extrinsèques, axes fixes', en: 'extrinsic, fixed axes' },
  'euler.angle': { fr: 'Angle {n} autour de {axis}', en: 'Angle {n} about {axis}' },
  'euler.angleSpoken': {
    fr: 'angle {name} autour de {axis} (angle {n} de la séquence)',
    en: 'angle {name} about {axis} (angle {n} of the sequence)',
  },
  'euler.sequence': { fr: 'Séquence', en: 'Sequence' },
  'euler.proper': { fr: 'Euler propres (ABA)', en: 'Proper Euler (ABA)' },
  'euler.taitBryan': { fr: 'Tait–Bryan (ABC)', en: 'Tait–Bryan (ABC)' },
  'euler.kind': { fr: 'Lecture', en: 'Reading' },
  'euler.readAngles': { fr: 'Angles relus (angles) :', en: 'Angles read back (angles):' },
  'euler.readAlternative': { fr: 'Autre solution (alternative) :', en: 'Other solution (alternative):' },
};
