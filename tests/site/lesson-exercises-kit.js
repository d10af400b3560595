// What every lesson's exercises must do through the JS engine, as the page and the grader use it, written once for
// the lessons' exercise suites (tests/site/exercises-<lesson>.test.js): each statement states the tolerance its kind
// grades with, each statement and worked solution renders with its values typeset, every choice it can offer has
// its words, the right answer is graded right, and each mistake the suite builds from a statement's values (with the
// reference maths of tests/core/reference.js, never the kinds' C++) is named, scores its partial credit, and has its
// words (the exercise's own when it gives them).
import { describe, expect, it } from 'vitest';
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
