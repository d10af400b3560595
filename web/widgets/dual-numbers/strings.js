/**
 * Interface words of the dual-numbers widget, French and English (merged into the site's table by
 * web/i18n/strings.js).
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'dualNumbers.title': { fr: 'Calculer avec les nombres duaux', en: 'Computing with dual numbers' },
  'dualNumbers.product': {
    fr: 'Produit de deux nombres duaux (a + εb)(c + εd)',
    en: 'Product of two dual numbers (a + εb)(c + εd)',
  },
  'dualNumbers.function': {
    fr: 'Une fonction d’un nombre dual f(a + εb)',
    en: 'A function of a dual number f(a + εb)',
  },
  'dualNumbers.f': { fr: 'fonction f', en: 'function f' },
  'dualNumbers.sin': { fr: 'sinus', en: 'sine' },
  'dualNumbers.cos': { fr: 'cosinus', en: 'cosine' },
  'dualNumbers.exp': { fr: 'exponentielle', en: 'exponential' },
  'dualNumbers.sqrt': { fr: 'racine carrée √x', en: 'square root √x' },
  'dualNumbers.square': { fr: 'carré x²', en: 'square x²' },
  'dualNumbers.inverse': { fr: 'inverse 1/x', en: 'reciprocal 1/x' },
  'dualNumbers.refused': { fr: 'Case {name} : {why}', en: 'Box {name}: {why}' },
  'dualNumbers.outside': {
    fr: 'La fonction {f} n’a pas de dérivée en a = {a} : choisissez un autre a.',
    en: 'The function {f} has no derivative at a = {a}: choose another a.',
  },
  'dualNumbers.struck': { fr: 'nul car ε² = 0', en: 'zero since ε² = 0' },
  'dualNumbers.derivative': {
    fr: 'La partie en ε est la dérivée f′(a) = {slope} multipliée par b = {b}.',
    en: 'The ε part is the derivative f′(a) = {slope} times b = {b}.',
  },
  'dualNumbers.plot': {
    fr: 'le graphe de f et sa tangente au point d’abscisse a',
    en: 'the graph of f and its tangent line at a',
  },
  'dualNumbers.caption': {
    fr: 'Le graphe de f (trait plein) et sa tangente en a (tirets), de pente f′(a).',
    en: 'The graph of f (solid) and its tangent line at a (dashed), of slope f′(a).',
  },
  'dualNumbers.legendCurve': { fr: 'y = f(x)', en: 'y = f(x)' },
  'dualNumbers.legendTangent': { fr: 'tangente en a', en: 'tangent line at a' },
  'dualNumbers.question': {
    fr: 'Quelle est la partie en ε de (2 + ε)² ?',
    en: 'What is the ε part of (2 + ε)²?',
  },
};
