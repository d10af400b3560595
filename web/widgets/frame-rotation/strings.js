/**
 * Interface words of the frame-rotation widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'frameRotation.title': {
    fr: 'Tourner le repère 1 par rapport au repère 0',
    en: 'Turn frame 1 against frame 0',
  },
  'frameRotation.matrix': {
    fr: 'Les colonnes de ⁰R₁ sont les axes {axes} du repère 1 exprimés dans le repère 0.',
    en: 'The columns of ⁰R₁ are frame 1’s axes {axes} expressed in frame 0.',
  },
  'frameRotation.scene': { fr: 'le repère 0 et le repère 1 tourné', en: 'frame 0 and the rotated frame 1' },
};
