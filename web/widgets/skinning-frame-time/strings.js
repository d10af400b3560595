/**
 * Interface words of the skinning-frame-time widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'skinningFrameTime.title': {
    fr: 'Le cœur à chaque image : combien de sommets tiennent en 16,7 ms ?',
    en: 'The core every frame: how many vertices fit in 16.7 ms?',
  },
  'skinningFrameTime.scene': {
    fr: 'le bras animé, déformé à chaque image par le cœur : à gauche par LBS, à droite par DLB',
    en: 'the animated arm, deformed every frame by the core: on the left by LBS, on the right by DLB',
  },
  'skinningFrameTime.hint': {
    fr: 'Chaque image, le cœur (WebAssembly) recalcule tous les sommets des deux bras ; les temps sont mesurés dans cette page, sur cet appareil.',
    en: 'Every frame the core (WebAssembly) recomputes every vertex of both arms; the times are measured in this page, on this device.',
  },
  'skinningFrameTime.size': { fr: 'Taille du maillage', en: 'Mesh size' },
  'skinningFrameTime.vertices': { fr: '{n} sommets', en: '{n} vertices' },
  'skinningFrameTime.play': { fr: 'Animer', en: 'Animate' },
  'skinningFrameTime.pause': { fr: 'Pause', en: 'Pause' },
  'skinningFrameTime.frames': {
    fr: '{frames} images mesurées (médiane des {window} dernières ; chaque mesure : la moyenne de {reps} déformations du maillage)',
    en: '{frames} frames measured (median of the last {window}; each the mean of {reps} deformations of the mesh)',
  },
  'skinningFrameTime.waiting': { fr: 'Mesure en cours…', en: 'Measuring…' },
  'skinningFrameTime.lbs': {
    fr: 'LBS : {ms} ms par image, {share} % d’une image de 16,7 ms',
    en: 'LBS: {ms} ms per frame, {share}% of a 16.7 ms frame',
  },
  'skinningFrameTime.dlb': {
    fr: 'DLB : {ms} ms par image, {share} % d’une image de 16,7 ms',
    en: 'DLB: {ms} ms per frame, {share}% of a 16.7 ms frame',
  },
  'skinningFrameTime.fit': {
    fr: 'À ce rythme, une image de 16,7 ms tiendrait environ {n} sommets en DLB (le dessin en plus).',
    en: 'At this rate one 16.7 ms frame would hold about {n} vertices with DLB (drawing aside).',
  },
  'skinningFrameTime.question': {
    fr: 'Combien de sommets le cœur peut-il déformer par DLB en une image de 16,7 ms, sur cet appareil ?',
    en: 'How many vertices can the core deform by DLB in one 16.7 ms frame, on this device?',
  },
  'skinningFrameTime.below10k': { fr: 'moins de 10 000', en: 'fewer than 10,000' },
  'skinningFrameTime.below100k': { fr: '10 000 à 100 000', en: '10,000 to 100,000' },
  'skinningFrameTime.below1m': { fr: '100 000 à un million', en: '100,000 to a million' },
  'skinningFrameTime.over1m': { fr: 'plus d’un million', en: 'more than a million' },
};
