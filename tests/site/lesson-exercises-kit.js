// What every lesson's exercises must do through the JS engine, as the page and the grader use it, written once for
// the lessons' exercise suites (tests/site/exercises-<lesson>.test.js): each statement states the tolerance its kind
// grades with, each statement and worked solution renders with its values typeset, every choice it can offer has
// its words, the right answer is graded right, and each mistake the suite builds from a statement's values (with the
// reference maths of tests/core/reference.js, never the kinds' C++) is named, scores its partial credit, and has its
// words (the exercise's own when it gives them).
import { afterAll, describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { readLesson } from './course-files.js';
import { courseDefinition } from '../../web/grader/course.js';
import { makeSubmission } from '../../web/grader/submission.js';
import { answerMarkdown, fillTemplate } from '../../web/exercises/values.js';
import { attachFeedback } from '../../web/exercises/feedback.js';
import table from '../../lessons/misconceptions.json';

/**
 * @param {{
 *   lesson: { id: string, exercises: object[] },
 *   engine: () => any, the loaded exercise engine (read when the tests run)
 *   mistakes: Record<string, (values: object, expected: object) => Record<string, unknown>>, by kind: the
 *     submissions that make each misconception
 *   seeds?: number, how many variants each mistake is tried on
 *   requireTolerance?: boolean, every exercise's kind grades within a `tolerance` its statement states
 *   mistakeMayBeRight?: boolean, a built mistake may happen to be the right answer (then it is skipped)
 *   cannotFire?: (exercise: object) => string[], the kind's misconceptions this exercise's variants cannot meet
 * }} options
 */
export function describeLessonExercises({
  lesson,
  engine: engineOf,
  mistakes,
  seeds = 80,
  requireTolerance = false,
  mistakeMayBeRight = false,
  cannotFire = () => [],
}) {
  describe.each(lesson.exercises.map((e) => [e.id, e]))('%s', (_id, exercise) => {
    const kindOf = () =>
      engineOf()
        .kinds()
        .find((k) => k.kind === exercise.kind);
    const paramsOf = () => ({ ...kindOf().params, ...(exercise.params ?? {}) });
    const seedOf = (i) => engineOf().deriveSeed(`${lesson.id}-test`, `student-${i}`, exercise.id, 0);
    const variant = (i) => engineOf().generate(exercise.kind, exercise.params ?? {}, seedOf(i));

    it('states the tolerance it is graded with, in both languages', () => {
      const p = paramsOf();
      if (requireTolerance) expect('tolerance' in p).toBe(true);
      if ('tolerance' in p) {
        expect(exercise.statement.en).toContain(`within ${p.tolerance}`);
        expect(exercise.statement.fr).toContain(`à ${String(p.tolerance).replace('.', ',')} près`);
      }
      if ('toleranceDeg' in p) {
        expect(exercise.statement.en).toContain(`within ${p.toleranceDeg}°`);
        expect(exercise.statement.fr).toContain(`à ${String(p.toleranceDeg).replace('.', ',')}° près`);
      }
    });

    it('renders its statement and worked solution with every value typeset, never as raw data', () => {
      for (let i = 0; i < 12; i++) {
        const v = variant(i);
        for (const lang of ['fr', 'en']) {
          const answer = answerMarkdown(v.answer, v.expected, lang, exercise.options);
          const text = fillTemplate(exercise.solution[lang].replaceAll('{{answer}}', answer), v.values, lang);
          expect(text).not.toMatch(/"fields"|\{\{|undefined|NaN/);
          expect(fillTemplate(exercise.statement[lang], v.values, lang)).not.toMatch(/\{\{|undefined|NaN/);
        }
      }
    });

    it('has words for every choice it can offer', () => {
      if (kindOf().answer !== 'choice') return;
      for (let i = 0; i < 30; i++)
        for (const option of variant(i).answer.options) {
          expect(exercise.options?.[option]?.fr, option).toBeTruthy();
          expect(exercise.options?.[option]?.en, option).toBeTruthy();
        }
    });

    it(`names each mistake built from the statement, over ${seeds} variants, with words for it`, () => {
      const engine = engineOf();
      const fired = new Set();
      for (let i = 0; i < seeds; i++) {
        const seed = seedOf(i);
        const v = engine.generate(exercise.kind, exercise.params ?? {}, seed);
        const right = engine.grade(exercise.kind, exercise.params ?? {}, seed, v.expected, {});
        expect(right).toMatchObject({ status: 'graded', correct: true, misconception: null });
        for (const [code, submission] of Object.entries(mistakes[exercise.kind](v.values, v.expected))) {
          const r = engine.grade(
            exercise.kind,
            exercise.params ?? {},
            seed,
            submission,
            exercise.partialCredit ?? {},
          );
          if (mistakeMayBeRight && r.correct) continue;
          expect(r.correct, `${code} ${JSON.stringify(v.values)}`).toBe(false);
          expect(r.misconception, `${code} ${JSON.stringify(v.values)}`).toBe(code);
          expect(r.score).toBe(exercise.partialCredit?.[code] ?? 0);
          const words = attachFeedback(table, r, exercise).explanation;
          expect(words?.fr && words?.en, code).toBeTruthy();
          if (exercise.feedback?.[code]) expect(words).toEqual(exercise.feedback[code]);
          fired.add(code);
        }
      }
      const possible = kindOf().misconceptions.filter((code) => !cannotFire(exercise).includes(code));
      expect([...fired].sort()).toEqual([...possible].sort());
    });
  });
}

/**
 * `npm run grade` (bin/grade-submissions.js, on the real course.json and lessons/) grades two students' submissions of
 * the lesson: Ana answers every exercise right and scores the lesson's points; Bob makes the misconception `code` in
 * exercise `exerciseId` (built by `mistakes`), loses that exercise's points, and the details name the misconception.
 * @param {{ lesson: { id: string, exercises: object[] }, engine: () => any,
 *   mistakes: Record<string, (values: object, expected: object) => Record<string, unknown>>,
 *   mistaken: { exerciseId: string, code: string } }} options
 */
export function describeGradingByNpm({ lesson, engine: engineOf, mistakes, mistaken }) {
  describe('npm run grade on the course as configured', () => {
    let dir;
    afterAll(() => dir && rmSync(dir, { recursive: true, force: true }));

    // The grader runs as a child process: on a loaded machine it takes seconds.
    it(`grades submissions of ${lesson.id}: right answers score the points, a misconception is named`, () => {
      const engine = engineOf();
      const root = new URL('../../', import.meta.url);
      const config = JSON.parse(readFileSync(new URL('course.json', root), 'utf8'));
      expect(config.lessons).toContain(lesson.id);
      const course = courseDefinition(
        config,
        Object.fromEntries(config.lessons.map((id) => [id, readLesson(id)])),
      );
      const ours = course.exercises.filter((e) => e.lessonId === lesson.id);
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
      dir = mkdtempSync(join(tmpdir(), `grade-${lesson.id}-`));
      const right = submissionOf({ id: 'e300', name: 'Ana' }, (_ex, v) => v.expected);
      const bob = submissionOf({ id: 'e301', name: 'Bob' }, (ex, v) =>
        ex.exerciseId === mistaken.exerciseId
          ? mistakes[ex.kind](v.values, v.expected)[mistaken.code]
          : v.expected,
      );
      writeFileSync(join(dir, 'ana.json'), JSON.stringify(right));
      writeFileSync(join(dir, 'bob.json'), JSON.stringify(bob));
      const bin = fileURLToPath(new URL('bin/grade-submissions.js', root));
      const out = join(dir, 'out');
      const r = spawnSync(process.execPath, [bin, '--quiet', '--out', out, dir], { encoding: 'utf8' });
      expect(r.status, r.stderr).toBe(0);
      const points = (id) => ours.find((e) => e.exerciseId === id).points;
      const gradebook = readFileSync(join(out, 'gradebook.csv'), 'utf8').split('\r\n');
      expect(gradebook[0].split(',').length).toBeGreaterThan(2);
      const total = ours.reduce((s, e) => s + e.points, 0);
      const row = (id) => gradebook.find((l) => l.startsWith(`${id},`));
      // other lessons' exercises were not submitted: each student's total is this lesson's share
      expect(row('e300')).toBe(`e300,Ana,${total}`);
      expect(row('e301')).toBe(`e301,Bob,${total - points(mistaken.exerciseId)}`);
      const details = readFileSync(join(out, 'details.csv'), 'utf8');
      expect(details).toMatch(new RegExp(`e301,.*,${lesson.id}/${mistaken.exerciseId},.*${mistaken.code}`));
    }, 60_000);
  });
}
