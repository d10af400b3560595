// Lesson 3's exercises (lessons/rodrigues/lesson.json) through the JS engine as the page and the grader use it:
// each statement states the tolerance the kind grades with, each worked solution renders its answer, each
// misconception the exercise can meet is fired by a mistake built here from the statement's values with the
// reference maths of tests/core/reference.js (not the kinds' C++), and gets its words; and `npm run grade`
// (bin/grade-submissions.js, on the real course.json and lessons/) grades a class's submissions of the lesson.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { engine as loadEngine } from '../core/load.js';
import { MISTAKES } from './rodrigues-mistakes.js';
import { readLesson } from './course-files.js';
import { describeLessonExercises } from './lesson-exercises-kit.js';
import { courseDefinition } from '../../web/grader/course.js';
import { makeSubmission } from '../../web/grader/submission.js';

const lesson = readLesson('rodrigues');
const SEEDS = 60;

let engine;
beforeAll(async () => {
  engine = await loadEngine();
});

it('has at least six exercises on six kinds, for the steps that teach them', () => {
  expect(lesson.exercises.length).toBeGreaterThanOrEqual(6);
  expect(new Set(lesson.exercises.map((e) => e.kind))).toEqual(new Set(Object.keys(MISTAKES)));
  const half = lesson.exercises.find((e) => e.params?.halfTurn);
  expect(half?.kind).toBe('axis-angle-from-matrix');
});

describeLessonExercises({
  lesson,
  engine: () => engine,
  mistakes: MISTAKES,
  seeds: SEEDS,
  mistakeMayBeRight: true,
  // a half turn is its own inverse: the axis's sign cannot be wrong
  cannotFire: (exercise) => (exercise.params?.halfTurn ? ['acos-axis-sign'] : []),
});

describe('exact forms, as the statements invite', () => {
  // sin and cos of the multiples of 30° as a student types them
  const SIN = { 30: '1/2', 60: 'sqrt(3)/2', 90: '1', 120: 'sqrt(3)/2', 150: '1/2' };
  const COS = { 30: 'sqrt(3)/2', 60: '1/2', 90: '0', 120: '-1/2', 150: '-sqrt(3)/2' };

  it('matrix-from-axis-angle grades entries typed as I + sin θ U + (1 − cos θ)(uuᵀ − I), term by term', () => {
    const exercise = lesson.exercises.find((e) => e.kind === 'matrix-from-axis-angle');
    for (let i = 0; i < 20; i++) {
      const seed = engine.deriveSeed('exact-forms', `student-${i}`, exercise.id, 0);
      const { values } = engine.generate(exercise.kind, exercise.params ?? {}, seed);
      const d = values.direction.value;
      const n = Math.round(Math.hypot(...d));
      const deg = values.angle.value;
      const U = [
        [0, -d[2], d[1]],
        [d[2], 0, -d[0]],
        [-d[1], d[0], 0],
      ];
      const typed = [0, 1, 2].flatMap((r) =>
        [0, 1, 2].map((c) => {
          const delta = r === c ? 1 : 0;
          return `${delta} + (${SIN[deg]})*(${U[r][c]}/${n}) + (1 - (${COS[deg]}))*((${d[r] * d[c]})/${n * n} - ${delta})`;
        }),
      );
      const r = engine.grade(exercise.kind, exercise.params ?? {}, seed, { fields: typed }, {});
      expect(r, typed.join(' | ')).toMatchObject({ status: 'graded', correct: true });
    }
  });
});

describe('npm run grade on the course as configured', () => {
  let dir;
  afterAll(() => dir && rmSync(dir, { recursive: true, force: true }));

  it('grades submissions of lesson 3: right answers score the points, a misconception is named', () => {
    const root = new URL('../../', import.meta.url);
    const config = JSON.parse(readFileSync(new URL('course.json', root), 'utf8'));
    expect(config.lessons).toContain('rodrigues');
    const course = courseDefinition(
      config,
      Object.fromEntries(config.lessons.map((id) => [id, readLesson(id)])),
    );
    const ours = course.exercises.filter((e) => e.lessonId === 'rodrigues');
    expect(ours.length).toBe(lesson.exercises.length);
    const submissionOf = (student, answer) =>
      makeSubmission({
        courseId: config.id,
        student,
        appVersion: 'test',
        coreVersion: engine.version,
        now: new Date('2026-12-15T10:00:00Z'),
        exercises: ours.map((ex) => {
          const seed = engine.deriveSeed(config.id, student.id, ex.key, 0);
          const v = engine.generate(ex.kind, ex.params, seed);
          return {
            lessonId: ex.lessonId,
            exerciseId: ex.exerciseId,
            attempts: [{ submission: answer(ex, v), at: '2026-12-15T09:00:00Z' }],
          };
        }),
      });
    dir = mkdtempSync(join(tmpdir(), 'grade-rodrigues-'));
    const right = submissionOf({ id: 'e100', name: 'Ana' }, (_ex, v) => v.expected);
    // Bob builds every matrix with the sign of the U term flipped: Rᵀ.
    const bob = submissionOf({ id: 'e101', name: 'Bob' }, (ex, v) =>
      ex.exerciseId === 'matrix-from-axis-angle'
        ? MISTAKES[ex.kind](v.values)['cross-term-sign']
        : v.expected,
    );
    writeFileSync(join(dir, 'ana.json'), JSON.stringify(right));
    writeFileSync(join(dir, 'bob.json'), JSON.stringify(bob));
    const bin = fileURLToPath(new URL('bin/grade-submissions.js', root));
    const out = join(dir, 'out');
    const r = spawnSync(process.execPath, [bin, '--quiet', '--out', out, dir], { encoding: 'utf8' });
    expect(r.status, r.stderr).toBe(0);
    const total = ours.reduce((s, e) => s + e.points, 0);
    const points = ours.find((e) => e.exerciseId === 'matrix-from-axis-angle').points;
    const gradebook = readFileSync(join(out, 'gradebook.csv'), 'utf8').split('\r\n');
    expect(gradebook).toContain(`e100,Ana,${total}`);
    expect(gradebook).toContain(`e101,Bob,${total - points}`);
    const details = readFileSync(join(out, 'details.csv'), 'utf8');
    expect(details).toMatch(/e101,.*,rodrigues\/matrix-from-axis-angle,.*cross-term-sign/);
  });
});
