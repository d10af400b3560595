/**
 * Interface words of the skinned-arm widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'skinnedArm.title': {
    fr: 'Un bras, deux os : mélange linéaire ou quaternions duaux',
    en: 'One arm, two bones: linear blending or dual quaternions',
  },
  'skinnedArm.scene': {
    fr: 'deux bras identiques déformés par les mêmes os : à gauche par mélange linéaire des matrices (LBS), à droite par mélange des quaternions duaux (DLB)',
    en: 'two identical arms deformed by the same bones: on the left by blending the matrices (LBS), on the right by blending the dual quaternions (DLB)',
  },
  'skinnedArm.hint': {
    fr: 'À gauche LBS (orange), à droite DLB (bleu). Chaque sommet est recalculé par le cœur à chaque changement. Glisser : tourner la vue.',
    en: 'Left LBS (orange), right DLB (blue). The core recomputes every vertex on every change. Drag: turn the view.',
  },
  'skinnedArm.twist': {
    fr: 'torsion de l’avant-bras autour de son axe',
    en: 'twist of the forearm about its axis',
  },
  'skinnedArm.bend': { fr: 'flexion du coude', en: 'bend of the elbow' },
  'skinnedArm.halfTurn': { fr: 'Torsion d’un demi-tour', en: 'Half-turn twist' },
  'skinnedArm.mesh': {
    fr: '{vertices} sommets, 2 os par sommet ; déformation par le cœur : {ms} ms',
    en: '{vertices} vertices, 2 bones per vertex; deformed by the core in {ms} ms',
  },
  'skinnedArm.question': {
    fr: 'Avec une torsion d’un demi-tour (180°), que fait le mélange linéaire (LBS) au poignet ?',
    en: 'With a half-turn twist (180°), what does linear blending (LBS) do to the wrist?',
  },
  'skinnedArm.keeps': { fr: 'il garde son épaisseur', en: 'it keeps its thickness' },
  'skinnedArm.collapses': { fr: 'il s’écrase en un point', en: 'it collapses to a point' },
  'skinnedArm.swells': { fr: 'il gonfle', en: 'it swells' },
  'skinnedArm.areaLbs': {
    fr: 'LBS : section du coude {area} % de la section au repos',
    en: 'LBS: the elbow’s cross-section is {area}% of its rest area',
  },
  'skinnedArm.areaDlb': {
    fr: 'DLB : section du coude {area} % de la section au repos',
    en: 'DLB: the elbow’s cross-section is {area}% of its rest area',
  },
  'skinnedArm.why': {
    fr: 'Au coude, chaque sommet est à moitié sur chaque os : LBS fait la moyenne de I et de la rotation de l’avant-bras, qui n’est pas une rotation ; à 180° autour de l’axe, cette moyenne envoie tout le cercle sur l’axe. DLB mélange les quaternions duaux puis normalise : chaque sommet subit un vrai mouvement rigide, ici une torsion de 90°.',
    en: 'At the elbow every vertex is half on each bone: LBS averages I and the forearm’s rotation, which is no rotation; at 180° about the axis that average sends the whole circle onto the axis. DLB blends the dual quaternions and normalises: every vertex gets a true rigid motion, here a 90° twist.',
  },
};
