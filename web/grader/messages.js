/**
 * Every reason the grader gives (a file not graded, a record to look at) and every line its summary prints, with a
 * stable code and its words in French and English. The code travels in the outputs (details.json, the unmatched
 * file) so a script or the class report can act on it; the words are for people: the command line says them in
 * `--lang fr|en`, the site's pages in their own language (web/i18n/strings/grader.js merges this table into the
 * site's). French gets the site's typography (web/content/french-typography.js) before the values are put in, so a
 * file name or an id is printed exactly as it is.
 */
import { typeset } from '../content/french-typography.js';

/** @type {Record<string, {fr: string, en: string}>} keys are `grader.<code>` */
export const STRINGS = {
  // What the inputs are (bin/collect-inputs.js, web/grader/zip-entries.js)
  'grader.input.missing': { fr: 'fichier ou dossier introuvable', en: 'no such file or folder' },
  'grader.input.unreadable': { fr: 'illisible ({detail})', en: 'cannot be read ({detail})' },
  'grader.input.empty-folder': {
    fr: 'dossier vide : aucun fichier de remise',
    en: 'empty folder: no submission files',
  },
  'grader.input.not-json': { fr: 'ni un fichier .json ni un .zip', en: 'not a .json or .zip file' },
  'grader.input.hidden': {
    fr: 'fichier caché ou fichier système (nom commençant par « . », __MACOSX) : ignoré',
    en: 'hidden or system file (name starting with ".", __MACOSX): skipped',
  },
  'grader.input.symlink-outside': {
    fr: 'lien symbolique vers {target}, hors des dossiers donnés : non suivi',
    en: 'symbolic link to {target}, outside the folders given: not followed',
  },
  'grader.input.symlink-seen': {
    fr: 'lien symbolique vers {target}, déjà lu (boucle ou doublon) : non suivi',
    en: 'symbolic link to {target}, already read (a loop or a duplicate): not followed',
  },
  'grader.input.special': {
    fr: 'ni un fichier ordinaire ni un dossier',
    en: 'neither a regular file nor a folder',
  },
  'grader.input.too-large': {
    fr: 'fichier trop gros ({size} octets ; la limite est {limit})',
    en: 'file too large ({size} bytes; the limit is {limit})',
  },
  'grader.zip.unreadable': { fr: 'zip illisible ({detail})', en: 'not a readable zip ({detail})' },
  'grader.zip.empty': { fr: 'le zip ne contient aucun fichier', en: 'the zip holds no files' },
  'grader.zip.too-deep': {
    fr: 'zip imbriqué trop profondément (plus de {limit} niveaux)',
    en: 'zip nested too deeply (more than {limit} levels)',
  },
  'grader.zip.too-many-entries': {
    fr: 'le zip annonce {count} entrées (la limite est {limit}) : non lu',
    en: 'the zip declares {count} entries (the limit is {limit}): not read',
  },
  'grader.zip.unsafe-path': {
    fr: 'chemin dangereux dans le zip (absolu ou avec « .. »)',
    en: 'unsafe path in the zip (absolute or with "..")',
  },
  'grader.zip.duplicate': {
    fr: 'le zip contient {count} entrées de ce nom : aucune n’est notée',
    en: 'the zip holds {count} entries of this name: none is graded',
  },
  'grader.zip.symlink': {
    fr: 'lien symbolique dans le zip : non suivi',
    en: 'symbolic link in the zip: not followed',
  },
  'grader.zip.encrypted': {
    fr: 'entrée chiffrée (protégée par mot de passe) : non lue',
    en: 'encrypted (password-protected) entry: not read',
  },
  'grader.zip.unsupported-method': {
    fr: 'méthode de compression {method} non prise en charge (seules 0 et 8, deflate, le sont)',
    en: 'compression method {method} not supported (only 0 and 8, deflate, are)',
  },
  'grader.zip.damaged': { fr: 'entrée abîmée ({detail})', en: 'damaged entry ({detail})' },
  'grader.zip.entry-too-large': {
    fr: 'l’entrée annonce {size} octets une fois décompressée ; la limite est {limit} : non décompressée',
    en: 'the entry declares {size} bytes uncompressed; the limit is {limit}: not inflated',
  },
  'grader.zip.total-too-large': {
    fr: 'les entrées du zip dépasseraient ensemble {limit} octets décompressés : celle-ci n’est pas lue',
    en: 'the zip’s entries together would inflate past {limit} bytes: this one is not read',
  },
  'grader.zip.inflates-past': {
    fr: 'se décompresse au-delà de {limit} octets (une bombe de décompression) : arrêté',
    en: 'inflates past {limit} bytes (a zip bomb): stopped',
  },
  'grader.zip.size-mismatch': {
    fr: 'se décompresse en {actual} octets, pas les {declared} annoncés : entrée abîmée ou falsifiée',
    en: 'inflates to {actual} bytes, not the {declared} declared: a damaged or forged entry',
  },

  // Reading a file as JSON (web/grader/safe-json.js)
  'grader.json.too-large': {
    fr: 'fichier trop gros ({size} octets ; la limite est {limit})',
    en: 'file too large ({size} bytes; the limit is {limit})',
  },
  'grader.json.empty': { fr: 'fichier vide', en: 'empty file' },
  'grader.json.invalid': { fr: 'JSON invalide ({detail})', en: 'not valid JSON ({detail})' },
  'grader.json.too-deep': {
    fr: 'imbriqué sur plus de {limit} niveaux',
    en: 'nested deeper than {limit} levels',
  },
  'grader.json.forbidden-key': { fr: 'clé interdite « {key} »', en: 'forbidden key "{key}"' },

  // The submission's shape (web/grader/submission.js)
  'grader.sub.not-object': {
    fr: 'pas une remise (un objet JSON est attendu)',
    en: 'not a submission (expected a JSON object)',
  },
  'grader.sub.format': {
    fr: 'pas un fichier de remise (le format n’est pas « {format} »)',
    en: 'not a submission file (format is not "{format}")',
  },
  'grader.sub.version': {
    fr: 'version de remise {version} non prise en charge (ce correcteur lit la {supported})',
    en: 'unsupported submission version {version} (this grader reads {supported})',
  },
  'grader.sub.wrong-type': {
    fr: 'le champ {field} devrait être {expected}, c’est {actual}',
    en: 'the field {field} should be {expected}, it is {actual}',
  },
  'grader.sub.missing': { fr: 'champ {field} manquant', en: 'missing field {field}' },
  'grader.sub.bad-date': {
    fr: 'le champ {field} n’est pas une date lisible : « {value} »',
    en: 'the field {field} is not a readable date: "{value}"',
  },
  'grader.type.text': { fr: 'un texte (1 à {max} caractères)', en: 'text (1 to {max} characters)' },
  'grader.type.optional-text': { fr: 'un texte', en: 'text' },
  'grader.type.string': { fr: 'un texte', en: 'text' },
  'grader.type.number': { fr: 'un nombre', en: 'a number' },
  'grader.type.count': { fr: 'un entier positif ou nul', en: 'a whole number ≥ 0' },
  'grader.type.boolean': { fr: 'vrai ou faux', en: 'true or false' },
  'grader.type.list': { fr: 'une liste', en: 'a list' },
  'grader.type.object': { fr: 'un objet', en: 'an object' },
  'grader.type.null': { fr: 'null', en: 'null' },
  'grader.type.date-list': { fr: 'une liste de dates', en: 'a list of dates' },
  'grader.type.empty-text': { fr: 'un texte vide', en: 'empty text' },
  'grader.type.long-text': { fr: 'un texte de {length} caractères', en: 'text of {length} characters' },
  'grader.sub.too-many-attempts': {
    fr: '{where} : trop d’essais ({count})',
    en: '{where}: too many attempts ({count})',
  },

  // Grading (web/grader/gradebook.js)
  'grader.grade.other-course': {
    fr: 'pour le cours « {found} », pas « {expected} »',
    en: 'for course "{found}", not "{expected}"',
  },
  'grader.grade.anonymous': {
    fr: 'anonyme (exporté avant que l’étudiant donne son identifiant ; identifiant du navigateur « {id} ») : non noté, demandez à l’étudiant de saisir son identifiant dans une leçon et d’exporter à nouveau',
    en: 'anonymous (exported before the student entered their id; browser id "{id}"): not graded, ask the student to enter their id in a lesson and export again',
  },
  'grader.grade.not-on-roster': {
    fr: 'l’étudiant « {id} » n’est pas sur la liste de la classe ({identifier})',
    en: 'student "{id}" is not on the roster ({identifier})',
  },
  'grader.grade.spoofed': {
    fr: 'déposé par {uploader} mais au nom de « {claimed} » ({claimedName}) : non noté pour « {claimed} » (--allow-mismatch pour le noter quand même)',
    en: 'uploaded by {uploader} but in the name of "{claimed}" ({claimedName}): not graded for "{claimed}" (--allow-mismatch grades it anyway)',
  },
  'grader.grade.failed': { fr: 'impossible à noter ({detail})', en: 'could not be graded ({detail})' },

  // What a grade's records say (web/grader/grade.js, attempts.js): listed under "To look at", never silent
  'grader.note.resets': {
    fr: 'progression effacée {count} fois ({dates})',
    en: 'progress erased {count}× ({dates})',
  },
  'grader.note.attempts-missing': {
    fr: '{count} essai(s) noté(s) faits dans le navigateur absents du fichier',
    en: '{count} graded attempt(s) made in the browser are not in the file',
  },
  'grader.note.after-solution': {
    fr: 'essais après l’affichage de la solution, non comptés : {list}',
    en: 'attempts after the solution was shown, not counted: {list}',
  },
  'grader.note.merged': {
    fr: 'exercices présents plusieurs fois, fusionnés (la limite d’essais tient) : {list}',
    en: 'exercises listed more than once, merged (the attempt limit holds): {list}',
  },
  'grader.note.bad-dates': {
    fr: 'essais sans date lisible, gardés à leur place dans le fichier : {list}',
    en: 'attempts without a readable date, kept in their place in the file: {list}',
  },
  'grader.note.future-dates': {
    fr: 'dates dans le futur (après {now}) : {list}',
    en: 'dates in the future (after {now}): {list}',
  },
  'grader.note.mismatch-allowed': {
    fr: 'déposé par {uploader} pour « {claimed} », noté quand même (--allow-mismatch)',
    en: 'uploaded by {uploader} for "{claimed}", graded anyway (--allow-mismatch)',
  },
  'grader.note.uploader-unknown': {
    fr: 'dossier de dépôt « {folder} » introuvable sur la liste : le déposant n’a pas pu être vérifié',
    en: 'upload folder "{folder}" not found on the roster: the uploader could not be checked',
  },

  // The feedback column of the grading worksheet
  'grader.feedback.missed': {
    fr: 'Exercices manqués (points obtenus/points) : {list}',
    en: 'Exercises missed (points earned/points): {list}',
  },
  'grader.feedback.all-correct': {
    fr: 'Tous les exercices sont réussis.',
    en: 'Every exercise earned all its points.',
  },
  'grader.feedback.none': { fr: 'Aucune remise.', en: 'No submission.' },

  // Rows of the unmatched file (unmatched.csv)
  'grader.unmatched.rejected-only': {
    fr: 'a déposé des fichiers dont aucun n’a pu être noté (voir les rejetés) : note laissée vide',
    en: 'uploaded files, none of which could be graded (see the rejected): grade left blank',
  },
  'grader.unmatched.no-identifier': {
    fr: 'sur la liste sans {identifier} : aucune ligne d’import ne peut le désigner',
    en: 'on the roster without a {identifier}: no import row can name them',
  },

  // The roster (web/grader/roster.js)
  'grader.roster.no-column': {
    fr: 'aucune colonne {identifier} (colonnes trouvées : {columns})',
    en: 'no {identifier} column (columns found: {columns})',
  },
  'grader.roster.empty': { fr: 'la liste ne contient aucun étudiant', en: 'the roster lists no students' },
  'grader.roster.duplicate': {
    fr: 'ligne {row} : « {value} » figure déjà ligne {first}',
    en: 'row {row}: "{value}" is already on row {first}',
  },

  // The identifier the course matches on (course.json "studentIdentifier")
  'grader.identifier.idnumber': { fr: 'numéro d’étudiant', en: 'ID number' },
  'grader.identifier.email': { fr: 'adresse e-mail', en: 'email address' },
  'grader.identifier.username': { fr: 'nom d’utilisateur', en: 'username' },

  // The command line's summary (bin/grade-submissions.js)
  'grader.cli.course': {
    fr: 'Cours {course} : {exercises} exercice(s), {max} points.',
    en: 'Course {course}: {exercises} exercises, {max} points.',
  },
  'grader.cli.graded': {
    fr: 'Notés : {count} étudiant(s) ; moyenne {mean} / {max}.',
    en: 'Graded: {count} student(s); mean {mean} / {max}.',
  },
  'grader.cli.scaled': { fr: 'Notes ramenées sur {scale}.', en: 'Grades scaled to {scale}.' },
  'grader.cli.superseded': {
    fr: '  remplacée (règle {rule}, gardé {kept}) : {file}',
    en: '  superseded ({rule} kept {kept}): {file}',
  },
  'grader.cli.missing-zero': {
    fr: 'Sur la liste sans remise (notés 0) : {count}',
    en: 'On the roster without a submission (graded 0): {count}',
  },
  'grader.cli.missing-blank': {
    fr: 'Sur la liste sans remise (laissés vides) : {count}',
    en: 'On the roster without a submission (left blank): {count}',
  },
  'grader.cli.look-at': {
    fr: 'À examiner (les fichiers le disent) : {count}',
    en: 'To look at (the records say so): {count}',
  },
  'grader.cli.spoofed': {
    fr: 'Déposants et étudiants qui ne correspondent pas : {count}',
    en: 'Uploader and student do not match: {count}',
  },
  'grader.cli.rejected': { fr: 'Rejetés (non notés) : {count}', en: 'Rejected (not graded): {count}' },
  'grader.cli.unmatched': {
    fr: 'Hors de l’import (voir unmatched.csv) : {count}',
    en: 'Left out of the import (see unmatched.csv): {count}',
  },
  'grader.cli.wrote': { fr: 'Écrit dans {dir} : {files}.', en: 'Wrote in {dir}: {files}.' },
  'grader.cli.nothing': {
    fr: 'Rien n’a pu être noté.',
    en: 'Nothing could be graded.',
  },
};

/**
 * A reason as data: its code and its values. The words come later, in the reader's language.
 * @param {string} code without the `grader.` prefix
 * @param {Record<string, string|number>} [params]
 * @returns {{ code: string, params: Record<string, string|number> }}
 */
export const reason = (code, params = {}) => ({ code, params });

const typesetCache = new Map();

/**
 * The words of a reason (or of a summary line) in `lang`; values are put in as they are.
 * @param {{ code: string, params?: Record<string, string|number> }} r
 * @param {'fr'|'en'} lang
 * @returns {string}
 */
export function say(r, lang = 'en') {
  const entry = STRINGS[`grader.${r.code}`];
  if (!entry) return r.code;
  const key = `${lang} ${r.code}`;
  if (!typesetCache.has(key)) typesetCache.set(key, typeset(entry[lang] ?? entry.en, lang));
  const params = r.params ?? {};
  // a value that is itself a reason (a type's name) is said in the same language
  const value = (v) =>
    v !== null && typeof v === 'object' && typeof v.code === 'string' ? say(v, lang) : String(v);
  return typesetCache
    .get(key)
    .replace(/\{(\w+)\}/g, (whole, name) => (name in params ? value(params[name]) : whole));
}

/**
 * The language to speak in: `--lang` when given, else the terminal's locale (LANG, LC_ALL, LC_MESSAGES), else
 * English.
 * @param {string|undefined} flag
 * @param {Record<string, string|undefined>} env
 * @returns {'fr'|'en'|null} null: the flag names a language the course does not have
 */
export function languageOf(flag, env) {
  if (flag !== undefined) return flag === 'fr' || flag === 'en' ? flag : null;
  const locale = env.LC_ALL || env.LC_MESSAGES || env.LANG || '';
  return /^fr/i.test(locale) ? 'fr' : 'en';
}
