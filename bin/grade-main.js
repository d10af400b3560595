/**
 * The grader's command line (started by grade-submissions.js once it knows the packages and the engine are there):
 * reads the course, the roster and the submissions, grades with the course's WebAssembly exercise engine, writes
 * the LMS files and the details, and says what it did in French or English. Exit codes: 0 graded, 1 nothing could
 * be graded or an input is missing, 2 a usage error (bad option, unreadable course or roster). Everything a file
 * says (ids, names, file names) is printed with its control characters escaped (printable.js).
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { courseDefinition } from '../web/grader/course.js';
import { gradeClass } from '../web/grader/gradebook.js';
import { outputFiles, summaryLines } from '../web/grader/outputs.js';
import { languageOf, reason, say } from '../web/grader/messages.js';
import { printable } from '../web/grader/printable.js';
import { parseRoster } from '../web/grader/roster.js';
import { collectInputs } from './collect-inputs.js';

const packageRoot = fileURLToPath(new URL('../', import.meta.url));
const packageInfo = JSON.parse(readFileSync(join(packageRoot, 'package.json'), 'utf8'));

const HELP = {
  en: `grade-submissions [options] <submission files, folders or .zip>...

Regrades the students' submission files with the course's exercise engine and writes the files an LMS imports.

  --course FILE       course configuration (default: course.json of the course)
  --lessons DIR       lessons folder (default: lessons/ of the course)
  --roster FILE       the class: Moodle's grading worksheet (best: it tells who uploaded each file) or the
                      participants export; it must have the course's identifier column (course.json
                      "studentIdentifier": idnumber, email or username). Without it every valid file is graded.
  --out DIR           where to write the outputs (default: ./grades)
  --scale-to N        scale totals to N points (e.g. 20), as the LMS grade item is out of N
  --allow-mismatch    grade a file for the student it names even when another student uploaded it (flagged)
  --multiple RULE     several submissions of one student: latest | best (default: the course's, else latest)
  --missing RULE      roster students without a submission: zero | blank (default: the course's, else zero)
  --lang fr|en        language of the messages (default: from LANG)
  --quiet             no progress bar (it shows only on a terminal anyway)
  -v, --version       the grader's version
  -h, --help          this text

Example (Moodle: "Download all submissions" and "Download grading worksheet" of the assignment):
  npm run grade -- --roster grading-worksheet.csv --scale-to 20 --out grades submissions.zip

Writes gradebook.csv (Moodle's gradebook import), grading-worksheet.csv (the assignment's "Upload grading
worksheet", when the roster is the worksheet), canvas-gradebook.csv, unmatched.csv (who was left out, and why),
details.csv and details.json (for the class report page). Exit status: 0 graded, 1 nothing could be graded or an
input is missing, 2 usage error.
`,
  fr: `grade-submissions [options] <fichiers de remise, dossiers ou .zip>...

Recorrige les fichiers de remise des étudiants avec le moteur d’exercices du cours et écrit les fichiers qu’un
LMS importe.

  --course FICHIER    configuration du cours (par défaut : course.json du cours)
  --lessons DOSSIER   dossier des leçons (par défaut : lessons/ du cours)
  --roster FICHIER    la classe : la feuille d’évaluation de Moodle (le mieux : elle dit qui a déposé chaque
                      fichier) ou l’export des participants ; elle doit avoir la colonne de l’identifiant du cours
                      (course.json « studentIdentifier » : idnumber, email ou username). Sans elle, tout fichier
                      valide est noté.
  --out DOSSIER       où écrire les résultats (par défaut : ./grades)
  --scale-to N        ramener les notes sur N points (par ex. 20), comme l’élément d’évaluation du LMS
  --allow-mismatch    noter un fichier pour l’étudiant qu’il nomme même si un autre l’a déposé (signalé)
  --multiple RÈGLE    plusieurs remises d’un étudiant : latest | best (par défaut : celle du cours, sinon latest)
  --missing RÈGLE     étudiants de la liste sans remise : zero | blank (par défaut : celle du cours, sinon zero)
  --lang fr|en        langue des messages (par défaut : d’après LANG)
  --quiet             pas de barre de progression (elle ne s’affiche de toute façon que dans un terminal)
  -v, --version       la version du correcteur
  -h, --help          ce texte

Exemple (Moodle : « Télécharger tous les travaux remis » et « Télécharger la feuille d’évaluation ») :
  npm run grade -- --roster feuille-evaluation.csv --scale-to 20 --out notes travaux.zip

Écrit gradebook.csv (import du carnet de notes de Moodle), grading-worksheet.csv (« Déposer la feuille
d’évaluation » du devoir, quand la liste est la feuille), canvas-gradebook.csv, unmatched.csv (qui a été laissé
de côté, et pourquoi), details.csv et details.json (pour la page du rapport de classe). Code de sortie : 0 noté,
1 rien n’a pu être noté ou une entrée manque, 2 erreur d’utilisation.
`,
};

/** A usage error: the words, then the exit status 2. */
class UsageError extends Error {}

function progressBar(stream) {
  let last = -1;
  return (done, total) => {
    const pct = total === 0 ? 100 : Math.floor((100 * done) / total);
    if (pct === last) return;
    last = pct;
    const width = 30;
    const filled = Math.round((width * pct) / 100);
    stream.write(`\r[${'#'.repeat(filled)}${'.'.repeat(width - filled)}] ${pct}% (${done}/${total})`);
    if (done === total) stream.write('\n');
  };
}

function readText(path, what, lang) {
  try {
    return readFileSync(path, 'utf8');
  } catch (error) {
    throw new UsageError(
      lang === 'fr'
        ? `impossible de lire ${what} ${path} : ${error.message}`
        : `cannot read the ${what} ${path}: ${error.message}`,
    );
  }
}

function readJson(path, what, lang) {
  const text = readText(path, what, lang);
  try {
    return JSON.parse(text);
  } catch (error) {
    throw new UsageError(
      lang === 'fr'
        ? `${what} ${path} : JSON invalide (${error.message})`
        : `the ${what} ${path}: not valid JSON (${error.message})`,
    );
  }
}

/**
 * @param {string[]} argv the arguments after the script
 * @param {Record<string, string|undefined>} env
 * @param {{ stdout?: NodeJS.WriteStream, stderr?: NodeJS.WriteStream }} [io]
 * @returns {Promise<number>} the exit status
 */
export async function main(argv, env, { stdout = process.stdout, stderr = process.stderr } = {}) {
  let lang = languageOf(undefined, env) ?? 'en';
  const usage = (message) => {
    stderr.write(`grade-submissions: ${message}\n\n${HELP[lang]}`);
    return 2;
  };
  let args;
  try {
    args = parseArgs({
      args: argv,
      allowPositionals: true,
      options: {
        course: { type: 'string' },
        lessons: { type: 'string' },
        roster: { type: 'string' },
        out: { type: 'string', default: 'grades' },
        multiple: { type: 'string' },
        missing: { type: 'string' },
        'scale-to': { type: 'string' },
        'allow-mismatch': { type: 'boolean', default: false },
        lang: { type: 'string' },
        quiet: { type: 'boolean', default: false },
        version: { type: 'boolean', short: 'v', default: false },
        help: { type: 'boolean', short: 'h', default: false },
      },
    });
  } catch (error) {
    return usage(error.message);
  }
  const { values, positionals } = args;
  const chosen = languageOf(values.lang, env);
  if (chosen === null) return usage(`--lang is fr or en, not "${printable(values.lang)}"`);
  lang = chosen;
  if (values.help) return (stdout.write(HELP[lang]), 0);
  if (values.version) return (stdout.write(`grade-submissions ${packageInfo.version}\n`), 0);
  if (positionals.length === 0) return usage(lang === 'fr' ? 'aucune remise donnée' : 'no submissions given');
  let scaleTo;
  if (values['scale-to'] !== undefined) {
    scaleTo = Number(values['scale-to'].replace(',', '.'));
    if (!Number.isFinite(scaleTo) || scaleTo <= 0)
      return usage(
        lang === 'fr'
          ? `--scale-to attend un nombre de points positif, pas « ${printable(values['scale-to'])} »`
          : `--scale-to takes a positive number of points, not "${printable(values['scale-to'])}"`,
      );
  }

  let course;
  let roster = null;
  let worksheet = null;
  try {
    const config = readJson(
      values.course ?? join(packageRoot, 'course.json'),
      lang === 'fr' ? 'la configuration du cours' : 'course configuration',
      lang,
    );
    if (values.multiple) config.multipleSubmissions = values.multiple;
    if (values.missing) config.missingSubmission = values.missing;
    const lessonsDir = values.lessons ?? join(packageRoot, 'lessons');
    const lessons = {};
    for (const id of Array.isArray(config.lessons) ? config.lessons : [])
      if (typeof id === 'string')
        lessons[id] = readJson(
          join(lessonsDir, id, 'lesson.json'),
          lang === 'fr' ? 'la leçon' : 'lesson',
          lang,
        );
    try {
      course = courseDefinition(config, lessons);
    } catch (error) {
      throw new UsageError(error.message);
    }
    if (values.roster) {
      const parsed = parseRoster(readText(values.roster, lang === 'fr' ? 'la liste' : 'roster', lang), {
        identifier: course.studentIdentifier,
      });
      if (!parsed.ok) throw new UsageError(`roster ${values.roster}: ${say(parsed.reason, lang)}`);
      roster = parsed.students;
      worksheet = parsed.worksheet;
    }
  } catch (error) {
    if (error instanceof UsageError) return usage(error.message);
    throw error;
  }

  const inputs = collectInputs(positionals);
  const { loadExerciseEngine } = await import('../web/core/exercise-engine.js');
  const engine = await loadExerciseEngine();
  const showProgress = !values.quiet && Boolean(stderr.isTTY) && inputs.files.length >= 20;
  const result = gradeClass(engine, course, inputs.files, roster, {
    onProgress: showProgress ? progressBar(stderr) : undefined,
    allowMismatch: values['allow-mismatch'],
  });
  result.rejected = [...inputs.rejected, ...result.rejected];

  const out = resolve(values.out);
  mkdirSync(out, { recursive: true });
  const written = outputFiles(course, result, {
    roster,
    worksheet,
    scaleTo,
    lang,
    coreVersion: engine.version,
  });
  for (const [name, text] of Object.entries(written)) writeFileSync(join(out, name), text);
  const lines = summaryLines(course, result, { lang, scaleTo });
  // the nothing-graded line last, after where the files are
  const nothing = result.students.length === 0 ? lines.pop() : null;
  for (const l of lines) stdout.write(`${l}\n`);
  stdout.write(`${say(reason('cli.wrote', { dir: out, files: Object.keys(written).join(', ') }), lang)}\n`);
  if (nothing) stdout.write(`${nothing}\n`);
  const missingInput = inputs.rejected.some((r) => r.code === 'input.missing');
  return result.students.length === 0 || missingInput ? 1 : 0;
}
