// A small course for the grader's tests, built from the core's kinds (not from the lessons being
// written), and students who answer it right, wrong or with a misconception.
import { makeSubmission } from '../../web/grader/submission.js';
import { courseDefinition } from '../../web/grader/course.js';

export const LESSONS = {
  l1: {
    id: 'l1',
    exercises: [
      { id: 'frame', kind: 'frame-matrix', points: 2, attempts: 2 },
      {
        id: 'quat',
        kind: 'quat-from-axis-angle',
        points: 1,
        attempts: 3,
        partialCredit: { unnormalized: 0.5 },
      },
    ],
  },
  l2: { id: 'l2', exercises: [{ id: 'order', kind: 'euler-product-order', points: 1, attempts: 1 }] },
};
export const CONFIG = { id: 'test-course', title: { fr: 'Test', en: 'Test' }, lessons: ['l1', 'l2'] };
export const course = (overrides = {}) => courseDefinition({ ...CONFIG, ...overrides }, LESSONS);

const transposeFields = (f) => [0, 3, 6, 1, 4, 7, 2, 5, 8].map((i) => f[i]);

/**
 * A student's submission. `answers`: exercise key → 'right' | 'wrong' | 'transposed' | 'abc' | list of those.
 */
export function studentSubmission(engine, c, student, answers, exportedAt = '2026-12-01T10:00:00Z') {
  const exercises = [];
  for (const ex of c.exercises) {
    const plan = [answers[ex.key] ?? []].flat();
    if (plan.length === 0) continue;
    const seed = engine.deriveSeed(c.id, student.id, ex.key, 0);
    const v = engine.generate(ex.kind, ex.params, seed);
    const attempts = plan.map((how, i) => {
      let submission = structuredClone(v.expected);
      if (how === 'wrong' && submission.fields)
        submission.fields[0] = String(Number(submission.fields[0]) + 3);
      if (how === 'wrong' && submission.order) submission.order = [...submission.order].reverse();
      if (how === 'transposed') submission.fields = transposeFields(submission.fields);
      if (how === 'abc') submission.fields = submission.fields.map(() => 'abc');
      return { submission, at: `2026-12-01T09:0${i}:00Z` };
    });
    exercises.push({ lessonId: ex.lessonId, exerciseId: ex.exerciseId, attempts });
  }
  return makeSubmission({
    courseId: c.id,
    student,
    appVersion: 'test',
    coreVersion: engine.version,
    exercises,
    now: new Date(exportedAt),
  });
}
