// The grader's benchmark: a class of 2,000 submissions of 30 answers each (every kind twice, right, wrong or with a
// misconception), in a Moodle-style "download all" zip with the grading worksheet, graded
//   - by the command line (bin/grade-main.js: node's zlib, the files written), and
//   - by the grading page's run (web/grader/grade-run.js: fflate's inflater, the files made in memory), here in node;
// each in a process of its own, so that its peak memory (maxRSS) is its own. Prints answers per second and peak
// memory for each. `node bench/grader-bench.mjs [students]`.
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { strToU8, zipSync } from 'fflate';
import { loadExerciseEngine } from '../web/core/exercise-engine.js';
import { courseDefinition } from '../web/grader/course.js';
import { makeSubmission } from '../web/grader/submission.js';
import { deflateBomb, rawZip } from '../tests/grader/hostile-zips.js';

const STUDENTS = Number(process.argv[2] ?? 2000);
const engine = await loadExerciseEngine();
const kinds = engine.kinds().map((k) => k.kind);
const exercises = [...kinds, ...kinds]
  .slice(0, 30)
  .map((kind, i) => ({ id: `ex${i}`, kind, points: 1, attempts: 3 }));
const config = { id: 'bench', title: { fr: 'Banc', en: 'Bench' }, lessons: ['l'] };
const lessons = { l: { id: 'l', exercises } };
const course = courseDefinition(config, lessons);

process.stderr.write(`preparing ${STUDENTS} submissions of ${exercises.length} answers…\n`);
const entries = {};
const worksheet = [
  'Identifier,Full name,ID number,Email address,Status,Grade,Maximum Grade,Grade can be changed,Last modified (submission),Last modified (grade),Feedback comments',
];
for (let n = 0; n < STUDENTS; n++) {
  const id = `s${n}`;
  const answers = course.exercises.map((ex, i) => {
    const seed = engine.deriveSeed(course.id, id, ex.key, 0);
    const submission = structuredClone(engine.generate(ex.kind, ex.params, seed).expected);
    if ((n + i) % 3 === 1 && submission.fields)
      submission.fields[0] = String(Number(submission.fields[0]) + 2);
    return {
      lessonId: 'l',
      exerciseId: ex.exerciseId,
      attempts: [{ submission, at: '2026-12-01T10:00:00Z' }],
    };
  });
  const sub = makeSubmission({
    courseId: course.id,
    student: { id },
    appVersion: 'bench',
    coreVersion: engine.version,
    exercises: answers,
    now: new Date('2026-12-01T11:00:00Z'),
  });
  entries[`Student ${n}_${1000 + n}_assignsubmission_file_/bench-${id}.json`] = strToU8(JSON.stringify(sub));
  worksheet.push(
    `"Participant ${1000 + n}","Student ${n}",${id},${id}@example.org,Submitted,,20.00,Yes,-,-,`,
  );
}
const dir = mkdtempSync(join(os.tmpdir(), 'grader-bench-'));
writeFileSync(join(dir, 'submissions.zip'), zipSync(entries));
writeFileSync(join(dir, 'worksheet.csv'), worksheet.join('\r\n'));
writeFileSync(join(dir, 'course.json'), JSON.stringify(config));
mkdirSync(join(dir, 'lessons', 'l'), { recursive: true });
writeFileSync(join(dir, 'lessons', 'l', 'lesson.json'), JSON.stringify(lessons.l));

const runner = fileURLToPath(new URL('./grader-run.mjs', import.meta.url));
const answers = STUDENTS * exercises.length;
console.log(
  `machine: ${os.cpus()[0]?.model ?? 'unknown CPU'}, ${os.cpus().length} cores, node ${process.version}`,
);
for (const mode of ['cli', 'page']) {
  const r = spawnSync(process.execPath, [runner, mode, dir], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`${mode}: ${r.stderr}`);
  const { seconds, graded, maxRssMB } = JSON.parse(r.stdout.trim().split('\n').at(-1));
  if (graded !== STUDENTS) throw new Error(`${mode}: graded ${graded} of ${STUDENTS}`);
  console.log(
    `grading ${mode === 'cli' ? 'by the command line' : 'by the page’s run (in node)'}: ${STUDENTS} submissions, ${answers} answers in ${seconds.toFixed(2)} s: ${Math.round(answers / seconds)} answers/s (${((seconds / answers) * 1e6).toFixed(1)} µs per answer, unzipping, checks and outputs included), peak memory ${maxRssMB} MB`,
  );
}

// A 10 GB zip bomb, twice: its header saying so, and lying (saying 1 kB): refused by the command line.
const n = Math.ceil((10 * 1024 ** 3) / 258);
const bomb = deflateBomb(n);
writeFileSync(
  join(dir, 'bomb.zip'),
  rawZip([
    { name: 'declared.json', data: bomb, originalSize: 1 + 258 * n, crc: 0 },
    { name: 'lying.json', data: bomb, originalSize: 1000, crc: 0 },
  ]),
);
const r = spawnSync(process.execPath, [runner, 'bomb', dir], { encoding: 'utf8' });
if (r.status !== 0) throw new Error(`bomb: ${r.stderr}`);
const { seconds, maxRssMB } = JSON.parse(r.stdout.trim().split('\n').at(-1));
console.log(
  `a 10 GB zip bomb (${(bomb.length / 1e6).toFixed(1)} MB, declared and lying): refused by the command line in ${(seconds * 1000).toFixed(0)} ms, peak memory ${maxRssMB} MB (the process, engine included)`,
);
rmSync(dir, { recursive: true, force: true });
