/**
 * Interface words of the euler-extraction widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'extract.title': { fr: 'Relire les angles dans une matrice', en: 'Reading the angles back from a matrix' },
  'extract.hint': {
    fr: 'Objet bleu : le premier triplet relu ; fil de fer orange : l’autre. Ils coïncident avec le repère 1.',
    en: 'Blue object: the first triple read back; orange wireframe: the other one. Both coincide with frame 1.',
  },
  'extract.scene': {
    fr: 'le repère 1 et les deux objets posés par les angles relus',
    en: 'frame 1 and the two objects posed by the angles read back',
  },
  'extract.random': { fr: 'Rotation au hasard', en: 'Random rotation' },
  'extract.readback': { fr: 'Ce que le noyau relit dans M', en: 'What the core reads back from M' },
  'extract.rangesProper': {
    fr: 'Intervalles : θ ∈ [0°, 180°], φ et ψ ∈ ]−180°, 180°].',
    en: 'Ranges: θ ∈ [0°, 180°], φ and ψ ∈ (−180°, 180°].',
  },
  'extract.rangesTaitBryan': {
    fr: 'Intervalles : θ ∈ [−90°, 90°], φ et ψ ∈ ]−180°, 180°].',
    en: 'Ranges: θ ∈ [−90°, 90°], φ and ψ ∈ (−180°, 180°].',
  },
  'extract.rebuilds': { fr: 'redonne M à {error} rad près', en: 'rebuilds M within {error} rad' },
  'extract.twoSolutions': {
    fr: 'Hors blocage : exactement deux triplets redonnent M ; les intervalles en choisissent un (angles), l’autre (alternative) a son angle du milieu hors de l’intervalle.',
    en: 'Away from the lock: exactly two triples rebuild M; the ranges pick one (angles), the other (alternative) has its middle angle out of range.',
  },
  'extract.locked': {
    fr: 'Blocage de cardan (gimbalLock) : une famille infinie de triplets, tous avec {relation} = {value}. Le noyau choisit {free} = 0.',
    en: 'Gimbal lock (gimbalLock): an infinite family of triples, all with {relation} = {value}. The core picks {free} = 0.',
  },
  'extract.freeAngle': {
    fr: 'Parcourir la famille : {angle} libre',
    en: 'Move along the family: free {angle}',
  },
  'extract.familyMember': { fr: 'Triplet de la famille :', en: 'Triple of the family:' },
};
