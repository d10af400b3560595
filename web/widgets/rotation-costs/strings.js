/**
 * Interface words of the rotation-costs widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'costs.title': {
    fr: 'Ce que coûte une rotation : compté, puis mesuré',
    en: 'What a rotation costs: counted, then measured',
  },
  'costs.scene': {
    fr: 'des vecteurs p (gris) et leurs images q p q* (bleu), calculés par le cœur comme ceux que l’on chronomètre',
    en: 'vectors p (grey) and their images q p q* (blue), computed by the core like the ones timed',
  },
  'costs.hint': {
    fr: 'Faites tourner la vue : chaque point bleu est un point gris tourné par sa propre rotation.',
    en: 'Turn the view: each blue point is a grey one turned by a rotation of its own.',
  },
  'costs.counts': {
    fr: 'Opérations comptées dans le code du cœur (M : multiplications, A : additions ou soustractions)',
    en: 'Operations counted in the core’s code (M: multiplications, A: additions or subtractions)',
  },
  'costs.form': { fr: 'Comment', en: 'How' },
  'costs.core': { fr: 'Comptées', en: 'Counted' },
  'costs.slide': { fr: 'Diapositive', en: 'Slide' },
  'costs.storage': {
    fr: 'Nombres à stocker par rotation : 9 pour la matrice R, 4 pour le quaternion q.',
    en: 'Numbers stored per rotation: 9 for the matrix R, 4 for the quaternion q.',
  },
  'costs.compose': { fr: 'composer deux rotations', en: 'compose two rotations' },
  'costs.rotate': { fr: 'tourner un vecteur', en: 'rotate a vector' },
  'costs.sameAsCore': { fr: 'juste', en: 'right' },
  'costs.row.compose-matrix': { fr: 'deux matrices : R₂R₁', en: 'two matrices: R₂R₁' },
  'costs.row.compose-quaternion': { fr: 'deux quaternions : q₂q₁', en: 'two quaternions: q₂q₁' },
  'costs.row.rotate-matrix': { fr: 'par la matrice : R p', en: 'by the matrix: R p' },
  'costs.row.rotate-cross-form': {
    fr: 'q p q* par t = 2v × p, p′ = p + w t + v × t',
    en: 'q p q* by t = 2v × p, p′ = p + w t + v × t',
  },
  'costs.row.rotate-hamilton-products': {
    fr: 'q p q* par deux produits de Hamilton',
    en: 'q p q* by two Hamilton products',
  },
  'costs.size': {
    fr: 'Opérations de chaque sorte (au moins ; une petite mesure est refaite jusqu’à 40 ms) :',
    en: 'Operations of each kind (at least; a short measurement is repeated up to 40 ms):',
  },
  'costs.run': { fr: 'Chronométrer dans ce navigateur', en: 'Time it in this browser' },
  'costs.running': { fr: 'Mesure en cours…', en: 'Measuring…' },
  'costs.progress': { fr: 'avancement de la mesure', en: 'progress of the measurement' },
  'costs.notRun': {
    fr: 'Pas encore mesuré : choisissez votre réponse, puis lancez la mesure.',
    en: 'Not measured yet: pick your answer, then start the measurement.',
  },
  'costs.question': {
    fr: 'Sur votre machine, qu’est-ce qui compose deux rotations le plus vite ?',
    en: 'On your machine, which composes two rotations faster?',
  },
  'costs.pickQuat': { fr: 'deux quaternions', en: 'two quaternions' },
  'costs.pickMatrix': { fr: 'deux matrices', en: 'two matrices' },
  'costs.pickSame': { fr: 'à peu près pareil (moins de 20 % d’écart)', en: 'about the same (within 20 %)' },
  'costs.kernel': { fr: 'Calcul', en: 'Computation' },
  'costs.items': { fr: 'Opérations', en: 'Operations' },
  'costs.time': { fr: 'Temps total', en: 'Total time' },
  'costs.perItem': { fr: 'Par opération', en: 'Per operation' },
  'costs.rate': { fr: 'Millions par seconde', en: 'Millions per second' },
  'costs.kernel.composeQuat': { fr: 'q₂ q₁ (quaternions)', en: 'q₂ q₁ (quaternions)' },
  'costs.kernel.composeMatrix': { fr: 'R₂ R₁ (matrices)', en: 'R₂ R₁ (matrices)' },
  'costs.kernel.rotateQuat': { fr: 'q p q*, forme t = 2v × p', en: 'q p q*, the t = 2v × p form' },
  'costs.kernel.rotateMatrix': { fr: 'R p (matrice)', en: 'R p (matrix)' },
  'costs.ratios': {
    fr: 'Sur cette machine : composer des matrices prend {compose} fois le temps des quaternions ; tourner un vecteur par la matrice prend {rotate} fois le temps de q p q*.',
    en: 'On this machine: composing matrices takes {compose} times as long as quaternions; rotating a vector by the matrix takes {rotate} times as long as q p q*.',
  },
  'costs.caveat': {
    fr: 'Ce sont les chiffres de votre navigateur, aujourd’hui : un autre processeur, un autre compilateur ou une autre charge les change. Le compte d’opérations ne dit pas tout : la mémoire lue (4 ou 9 nombres par rotation) et ce que le processeur fait en parallèle comptent aussi.',
    en: 'These are your browser’s figures, today: another processor, compiler or load changes them. Counting operations does not tell everything: the memory read (4 or 9 numbers per rotation) and what the processor does in parallel count too.',
  },
  'costs.failed': { fr: 'La mesure a échoué : {reason}', en: 'The measurement failed: {reason}' },
};
