#!/usr/bin/env node
/**
 * The instructor's grader: regrades students' submission files with the course's WebAssembly exercise engine.
 * Usage and decisions: README "Grading a class"; run with --help.
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { loadExerciseEngine } from '../web/core/exercise-engine.js';
import { courseDefinition } from '../web/grader/course.js';
import { detailsCsv, detailsJson, gradeClass, gradebookCsv } from '../web/grader/gradebook.js';
import { parseRoster } from '../web/grader/roster.js';
import { collectInputs } from './collect-inputs.js';

const packageRoot = fileURLToPath(new URL('../', import.meta.url));
const HELP = `grade-submissions [options] <submission files, folders or .zip>...

  --course FILE     course configuration (default: course.json of the course)
  --lessons DIR     lessons folder (default: lessons/ of the course)
  --roster FILE     class roster CSV (ID number and/or email, name); without it every valid submission is graded
  --out DIR         where to write gradebook.csv, details.csv, details.json (default: ./grades)
  --multiple RULE   several submissions of one student: latest | best (default: the course's, else latest)
  --missing RULE    roster students without a submission: zero | blank (default: the course's, else zero)
  --quiet           no progress bar
  -h, --help        this text
`;

function fail(message) {
  process.stderr.write(`grade-submissions: ${message}\n`);
  process.exit(2);
}

function readJsonFile(path, what) {
  try {
    return JSON.parse(readFileSync(path, 'utf8'));
  } catch (error) {
    return fail(`cannot read the ${what} ${path}: ${error.message}`);
  }
}

function progressBar(enabled) {
  if (!enabled) return undefined;
  let last = -1;
  return (done, total) => {
    const pct = total === 0 ? 100 : Math.floor((100 * done) / total);
    if (pct === last) return;
    last = pct;
    const width = 30;
    const filled = Math.round((width * pct) / 100);
    process.stderr.write(`\r[${'#'.repeat(filled)}${'.'.repeat(width - filled)}] ${pct}% (${done}/${total})`);
    if (done === total) process.stderr.write('\n');
  };
}

async function main() {
  let args;
  try {
    args = parseArgs({
      allowPositionals: true,
      options: {
        course: { type: 'string' },
        lessons: { type: 'string' },
        roster: { type: 'string' },
        out: { type: 'string', default: 'grades' },
        multiple: { type: 'string' },
        missing: { type: 'string' },
        quiet: { type: 'boolean', default: false },
        help: { type: 'boolean', short: 'h', default: false },
      },
    });
  } catch (error) {
    return fail(`${error.message}\n\n${HELP}`);
  }
  const { values, positionals } = args;
  if (values.help) return process.stdout.write(HELP);
  if (positionals.length === 0) return fail(`no submissions given\n\n${HELP}`);

  const config = readJsonFile(values.course ?? join(packageRoot, 'course.json'), 'course configuration');
  if (values.multiple) config.multipleSubmissions = values.multiple;
  if (values.missing) config.missingSubmission = values.missing;
  const lessonsDir = values.lessons ?? join(packageRoot, 'lessons');
  const lessons = {};
  for (const id of config.lessons ?? [])
    lessons[id] = readJsonFile(join(lessonsDir, id, 'lesson.json'), 'lesson');
  let course;
  try {
    course = courseDefinition(config, lessons);
  } catch (error) {
    return fail(error.message);
  }

  let roster = null;
  if (values.roster) {
    let text;
    try {
      text = readFileSync(values.roster, 'utf8');
    } catch (error) {
      return fail(`cannot read the roster ${values.roster}: ${error.message}`);
    }
    const parsed = parseRoster(text);
    if (!parsed.ok) return fail(`roster ${values.roster}: ${parsed.reason}`);
    roster = parsed.students;
  }

  const inputs = collectInputs(positionals);
  const engine = await loadExerciseEngine();
  const showProgress = !values.quiet && inputs.files.length >= 20;
  const result = gradeClass(engine, course, inputs.files, roster, { onProgress: progressBar(showProgress) });
  result.rejected = [...inputs.rejected, ...result.rejected];

  const out = resolve(values.out);
  mkdirSync(out, { recursive: true });
  writeFileSync(join(out, 'gradebook.csv'), gradebookCsv(course, result, roster));
  writeFileSync(join(out, 'details.csv'), detailsCsv(result));
  writeFileSync(
    join(out, 'details.json'),
    JSON.stringify(detailsJson(course, result, engine.version), null, 2),
  );

  const log = (line = '') => process.stdout.write(`${line}\n`);
  const max = course.exercises.reduce((s, e) => s + e.points, 0);
  const mean = result.students.length
    ? result.students.reduce((s, x) => s + x.total, 0) / result.students.length
    : 0;
  log(`Course ${course.id}: ${course.exercises.length} exercises, ${max} points.`);
  log(`Graded: ${result.students.length} student(s); mean ${mean.toFixed(2)} / ${max}.`);
  for (const s of result.superseded) log(`  superseded (${s.rule} kept ${s.keptFile}): ${s.file}`);
  if (result.missing.length) {
    log(
      `On the roster without a submission (${course.missingSubmission === 'zero' ? 'graded 0' : 'left blank'}): ${result.missing.length}`,
    );
    for (const m of result.missing) log(`  ${m.id || m.email} ${m.name}`);
  }
  // Honest records (docs/submissions.md): what the files themselves say happened.
  const flagged = result.students.filter(
    (st) => st.resets?.length || st.attemptsMissing || st.results.some((r) => r.attemptsAfterSolution),
  );
  if (flagged.length) {
    log(`To look at (the records say so): ${flagged.length}`);
    for (const st of flagged) {
      const notes = [];
      if (st.resets?.length) notes.push(`progress erased ${st.resets.length}× (${st.resets.join(', ')})`);
      if (st.attemptsMissing)
        notes.push(`${st.attemptsMissing} graded attempt(s) made in the browser are not in the file`);
      const after = st.results.filter((r) => r.attemptsAfterSolution);
      if (after.length)
        notes.push(
          `attempts after the solution was shown, not counted: ${after.map((r) => `${r.key} (${r.attemptsAfterSolution})`).join(', ')}`,
        );
      log(`  ${st.studentId} (${st.file}): ${notes.join('; ')}`);
    }
  }
  if (result.rejected.length) {
    log(`Rejected (not graded): ${result.rejected.length}`);
    for (const r of result.rejected) log(`  ${r.file}: ${r.reason}`);
  }
  log(`Wrote ${join(out, 'gradebook.csv')}, details.csv and details.json.`);
}

main().catch((error) => fail(error.stack ?? String(error)));
