/**
 * The words of the number reader's refusals (wasm/src/number_reader.cpp, its codes), French and English: what was
 * read ({fragment}, or the whole {text}) and why it is not a number. The widget fields and the exercise boxes show
 * the same words (web/controls/number-reader/number-reader.js), merged into the site's table by web/i18n/strings.js.
 * @type {Record<string, {fr: string, en: string}>}
 */
export const STRINGS = {
  'reader.empty': { fr: 'La case est vide : entrez un nombre.', en: 'The box is empty: type a number.' },
  'reader.tooLong': {
    fr: 'Ce texte est trop long pour un nombre (200 caractères au plus).',
    en: 'This text is too long for a number (200 characters at most).',
  },
  'reader.twoNumbers': {
    fr: '« {fragment} » : deux nombres dans une même case. Un espace ne multiplie pas : une seule valeur par case (2*45 pour un produit).',
    en: '“{fragment}”: two numbers in one box. A space does not multiply: one value per box (2*45 for a product).',
  },
  'reader.thousandsSeparator': {
    fr: '« {fragment} » : un séparateur de milliers. Écrivez le nombre d’un seul tenant (1000 ou 1000,5) : la virgule et le point ne marquent que les décimales.',
    en: '“{fragment}”: a thousands separator. Write the number in one piece (1000 or 1000.5): a comma or a point only marks the decimals.',
  },
  'reader.secondDecimalPoint': {
    fr: '« {fragment} » : deux séparateurs décimaux dans un nombre. Un nombre n’a qu’une virgule (ou un point).',
    en: '“{fragment}”: two decimal separators in one number. A number has one decimal point (or comma).',
  },
  'reader.unknownWord': {
    fr: '« {fragment} » n’est pas un nombre : mot inconnu (seuls pi ou π et sqrt ou √ sont compris).',
    en: '“{fragment}” is not a number: unknown word (only pi or π and sqrt or √ are understood).',
  },
  'reader.unexpectedCharacter': {
    fr: '« {fragment} » n’est pas compris : utilisez des chiffres, + − * / ^, des parenthèses, √ et π.',
    en: '“{fragment}” is not understood: use digits, + − * / ^, parentheses, √ and π.',
  },
  'reader.numberAfterFactor': {
    fr: '« {fragment} » suit π, une racine ou une parenthèse : mettez le nombre devant (2π) ou un * entre les deux.',
    en: '“{fragment}” follows π, a root or a parenthesis: put the number first (2π) or a * between them.',
  },
  'reader.unbalancedParenthesis': {
    fr: '« {fragment} » : cette parenthèse n’a pas sa jumelle.',
    en: '“{fragment}”: this parenthesis has no match.',
  },
  'reader.missingOperand': {
    fr: '« {fragment} » : il manque un nombre à côté de ce signe.',
    en: '“{fragment}”: a number is missing next to this sign.',
  },
  'reader.degreeSignNotAllowed': {
    fr: '« ° » : cette case ne demande pas des degrés. Entrez le nombre sans le signe °.',
    en: '“°”: this box does not ask for degrees. Type the number without the ° sign.',
  },
  'reader.degreeSignNotLast': {
    fr: 'Le signe ° ne se place qu’à la fin du nombre, par exemple 90°.',
    en: 'The ° sign only goes at the end of the number, for example 90°.',
  },
  'reader.piInDegrees': {
    fr: '« {fragment} » : cette case demande des degrés, et π est un angle en radians. Entrez des degrés : π/2 s’écrit 90.',
    en: '“{fragment}”: this box asks for degrees, and π is an angle in radians. Type degrees: π/2 is 90.',
  },
  'reader.notFinite': {
    fr: '« {text} » n’a pas de valeur finie (une division par 0, la racine d’un nombre négatif…).',
    en: '“{text}” has no finite value (a division by 0, the root of a negative number…).',
  },
  'reader.unknown': {
    fr: '« {text} » n’a pas pu être lu comme un nombre.',
    en: '“{text}” could not be read as a number.',
  },
  'reader.readAs': { fr: 'lu : {value}', en: 'read as {value}' },
};
