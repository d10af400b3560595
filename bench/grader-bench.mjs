// The grader's benchmark: 10,000 submissions of 30 answers each (every kind twice, right, wrong or
// with a misconception), graded in one process as the CLI does. Prints the time per answer.
import os from 'node:os';
import { loadExerciseEngine } from '../web/core/exercise-engine.js';
import { courseDefinition } from '../web/grader/course.js';
import { gradeClass } from '../web/grader/gradebook.js';
import { makeSubmission } from '../web/grader/submission.js';

const STUDENTS = Number(process.argv[2] ?? 10_000);
const engine = await loadExerciseEngine();
const kinds = engine.kinds().map((k) => k.kind);
const exercises = [...kinds, ...kinds]
  .slice(0, 30)
  .map((kind, i) => ({ id: `ex${i}`, kind, points: 1, attempts: 3 }));
const course = courseDefinition({ id: 'bench', lessons: ['l'] }, { l: { id: 'l', exercises } });

process.stderr.write(`preparing ${STUDENTS} submissions of ${exercises.length} answers…\n`);
const files = [];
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
  });
  files.push({ name: `${id}.json`, content: JSON.stringify(sub) });
}

const t0 = process.hrtime.bigint();
const result = gradeClass(engine, course, files, null);
const seconds = Number(process.hrtime.bigint() - t0) / 1e9;
const answers = STUDENTS * exercises.length;
console.log(
  `machine: ${os.cpus()[0]?.model ?? 'unknown CPU'}, ${os.cpus().length} cores, node ${process.version}`,
);
console.log(
  `graded ${result.students.length} submissions, ${answers} answers in ${seconds.toFixed(2)} s: ${((seconds / answers) * 1e6).toFixed(1)} µs per answer (JSON parsing and checks included)`,
);
