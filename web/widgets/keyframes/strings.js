/**
 * Interface words of the keyframes widget, French and English (merged into the site's table by web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'keyframes.title': {
    fr: 'Plusieurs images clés : SLERP par morceaux ou SQUAD',
    en: 'Several keyframes: piecewise SLERP or SQUAD',
  },
  'keyframes.scene': {
    fr: 'deux objets menés par les mêmes images clés : à gauche par SLERP par morceaux, à droite par SQUAD, avec la trace de leur nez et les images clés en points',
    en: 'two bodies driven through the same keyframes: on the left by piecewise SLERP, on the right by SQUAD, with the trail of their noses and the keys as dots',
  },
  'keyframes.hint': {
    fr: 'À gauche SLERP par morceaux, à droite SQUAD ; la trace suit le nez de chaque objet. Glisser : tourner la vue.',
    en: 'Left piecewise SLERP, right SQUAD; the trail follows each body’s nose. Drag: turn the view.',
  },
  'keyframes.presets': { fr: 'Exemples :', en: 'Examples:' },
  'keyframes.preset.zigzag': { fr: 'zigzag', en: 'zigzag' },
  'keyframes.preset.oneAxis': { fr: 'un seul axe, pas égaux', en: 'one axis, equal steps' },
  'keyframes.preset.tumble': { fr: 'culbute', en: 'tumble' },
  'keyframes.keys': { fr: 'Image clé à modifier :', en: 'Keyframe to edit:' },
  'keyframes.key': { fr: 'clé {n}', en: 'key {n}' },
  'keyframes.keyAt': {
    fr: 'Clé {n}, en t = {t} : q = {q}',
    en: 'Key {n}, at t = {t}: q = {q}',
  },
  'keyframes.tLabel': { fr: 'Paramètre t', en: 'Parameter t' },
  'keyframes.tSpoken': { fr: 'paramètre t, en centièmes', en: 'parameter t, in hundredths' },
  'keyframes.play': { fr: 'Jouer de 0 à 1', en: 'Play from 0 to 1' },
  'keyframes.pause': { fr: 'Pause', en: 'Pause' },
  'keyframes.question': {
    fr: 'Le SLERP par morceaux suit un arc de grand cercle, à vitesse constante, entre deux clés successives. Où le mouvement donne-t-il des à-coups ?',
    en: 'Piecewise SLERP follows a great arc at constant speed between two successive keys. Where does the motion jerk?',
  },
  'keyframes.atKeys': { fr: 'aux images clés', en: 'at the keyframes' },
  'keyframes.midway': { fr: 'au milieu de chaque segment', en: 'halfway along each segment' },
  'keyframes.nowhere': { fr: 'nulle part', en: 'nowhere' },
  'keyframes.jumps': {
    fr: 'Saut de la vitesse angulaire ω aux clés intérieures, ‖ω⁺ − ω⁻‖ : SLERP par morceaux {piecewise} ; SQUAD {squad} (rad par unité de t).',
    en: 'Jump of the angular velocity ω at the inner keys, ‖ω⁺ − ω⁻‖: piecewise SLERP {piecewise}; SQUAD {squad} (rad per unit t).',
  },
  'keyframes.verdictKinks': {
    fr: 'Le SLERP par morceaux change brusquement d’axe ou de vitesse à chaque clé : une accélération infinie, l’à-coup. SQUAD passe par les mêmes clés avec une vitesse angulaire continue.',
    en: 'Piecewise SLERP changes its axis or its speed at once at each key: an infinite acceleration, the jerk. SQUAD goes through the same keys with a continuous angular velocity.',
  },
  'keyframes.verdictSmooth': {
    fr: 'Ici les clés sont sur un même grand cercle, à pas égaux : le SLERP par morceaux n’est qu’un seul SLERP, sans à-coup ; SQUAD le suit.',
    en: 'Here the keys lie on one great circle at equal steps: piecewise SLERP is a single SLERP, with no jerk; SQUAD follows it.',
  },
  'keyframes.plot': {
    fr: 'la vitesse angulaire ‖ω‖ en fonction de t, pour le SLERP par morceaux et pour SQUAD, les clés en traits verticaux',
    en: 'the angular speed ‖ω‖ against t, for piecewise SLERP and for SQUAD, the keys as vertical lines',
  },
  'keyframes.plotCaption': {
    fr: 'Vitesse angulaire ‖ω‖ (rad par unité de t) en fonction de t ; les clés en pointillés.',
    en: 'Angular speed ‖ω‖ (rad per unit t) against t; the keys dotted.',
  },
  'keyframes.axisT': { fr: 't', en: 't' },
  'keyframes.axisSpeed': { fr: '‖ω‖', en: '‖ω‖' },
  'keyframes.legendPiecewise': { fr: 'SLERP par morceaux', en: 'piecewise SLERP' },
  'keyframes.legendSquad': { fr: 'SQUAD', en: 'SQUAD' },
};
