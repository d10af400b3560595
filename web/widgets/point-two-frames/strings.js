/**
 * Interface words of the point-two-frames widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'twoFrames.title': { fr: 'Un point, deux repères', en: 'One point, two frames' },
  'twoFrames.preset': {
    fr: 'Repère de l’étape 2 : i₁ = j₀, j₁ = k₀, k₁ = i₀',
    en: 'Frame of step 2: i₁ = j₀, j₁ = k₀, k₁ = i₀',
  },
  'twoFrames.coordinateSpoken': {
    fr: 'coordonnée {n} du point dans le repère {frame}, le long de {axis}',
    en: 'coordinate {n} of the point in frame {frame}, along {axis}',
  },
  'twoFrames.in1': { fr: 'p¹ : coordonnées dans le repère 1', en: 'p¹: coordinates in frame 1' },
  'twoFrames.in0': { fr: 'p⁰ : coordonnées dans le repère 0', en: 'p⁰: coordinates in frame 0' },
  'twoFrames.projections': { fr: 'Projections dessinées', en: 'Projections drawn' },
  'twoFrames.showBoth': { fr: 'sur les deux repères', en: 'on both frames' },
  'twoFrames.show1': { fr: 'sur le repère 1', en: 'on frame 1' },
  'twoFrames.show0': { fr: 'sur le repère 0', en: 'on frame 0' },
  'twoFrames.scene': {
    fr: 'le repère 0, le repère 1 et le point P projeté sur leurs axes',
    en: 'frame 0, frame 1 and the point P projected on their axes',
  },
};
