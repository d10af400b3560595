/**
 * Interface words of the inverse-transpose widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'inverse.title': { fr: 'L’inverse est la transposée', en: 'The inverse is the transpose' },
  'inverse.swap': { fr: 'Échanger les rôles des repères', en: 'Swap the roles of the frames' },
  'inverse.swapBack': { fr: 'Revenir au repère 0', en: 'Back to frame 0' },
  'inverse.seenFrom0': {
    fr: 'Vu du repère 0 : le repère 1 est tourné par ⁰R₁.',
    en: 'Seen from frame 0: frame 1 is turned by ⁰R₁.',
  },
  'inverse.seenFrom1': {
    fr: 'Vu du repère 1 : le repère 0 est tourné par ¹R₀ = ⁰R₁ᵀ.',
    en: 'Seen from frame 1: frame 0 is turned by ¹R₀ = ⁰R₁ᵀ.',
  },
  'inverse.columns01': {
    fr: 'Colonnes : les axes {axes} du repère 1 écrits dans le repère 0.',
    en: 'Columns: frame 1’s axes {axes} written in frame 0.',
  },
  'inverse.columns10': {
    fr: 'Colonnes : les axes {axes} du repère 0 écrits dans le repère 1 ; ce sont les lignes de ⁰R₁.',
    en: 'Columns: frame 0’s axes {axes} written in frame 1; they are the rows of ⁰R₁.',
  },
  'inverse.defect': {
    fr: '‖⁰R₁ᵀ ⁰R₁ − I‖ = {orth}, det = {det} : la transposée est l’inverse.',
    en: '‖⁰R₁ᵀ ⁰R₁ − I‖ = {orth}, det = {det}: the transpose is the inverse.',
  },
  'inverse.scene': {
    fr: 'le repère 0 et le repère 1, vus de l’un ou de l’autre',
    en: 'frame 0 and frame 1, seen from one or the other',
  },
};
