// From the page's saved records to the instructor's grade: the attempts a student made in the exercise panels,
// exported as a submission and regraded by the grader (web/grader/), give back the results the page showed.
import { beforeAll, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { engine as loadEngine } from '../core/load.js';
import { readLesson } from './course-files.js';
import { emptyState, stateProblems } from '../../web/state/schema.js';
import { submittedExercises } from '../../web/exercises/submission-data.js';
import { courseDefinition } from '../../web/grader/course.js';
import { gradeSubmission } from '../../web/grader/grade.js';
import { makeSubmission, validateSubmission } from '../../web/grader/submission.js';

const config = JSON.parse(readFileSync(new URL('../../course.json', import.meta.url), 'utf8'));
const lessons = Object.fromEntries(config.lessons.map((id) => [id, readLesson(id)]));
const STUDENT = 'e1234567';

let engine;
beforeAll(async () => {
  engine = await loadEngine();
});

/** What the panel does on Check: grade attempt-0's variant, keep the raw answer and the result. */
function attempt(lessonId, exercise, submission, at) {
  const seed = engine.deriveSeed(config.id, STUDENT, `${lessonId}/${exercise.id}`, 0);
  const r = engine.grade(
    exercise.kind,
    exercise.params ?? {},
    seed,
    submission,
    exercise.partialCredit ?? {},
  );
  expect(r.status).toBe('graded');
  return { at, ...submission, correct: r.correct, score: r.score, misconception: r.misconception };
}

it('exports the graded attempts made for the student, and the grader agrees with the page', () => {
  const state = emptyState();
  state.student = { id: STUDENT, name: 'Alice Martin', localId: 'anonymous-0123456789ab' };
  const [frameMatrix] = lessons['frames-cosine'].exercises.filter((e) => e.id === 'frame-matrix');
  const [elementary] = lessons['frames-cosine'].exercises.filter((e) => e.id === 'identify-elementary');
  const seedOf = (e) => engine.deriveSeed(config.id, STUDENT, `frames-cosine/${e.id}`, 0);
  const fm = engine.generate(frameMatrix.kind, frameMatrix.params, seedOf(frameMatrix)).expected;
  const el = engine.generate(elementary.kind, elementary.params, seedOf(elementary)).expected;
  const transposed = [0, 3, 6, 1, 4, 7, 2, 5, 8].map((i) => fm.fields[i]);
  const record = (attempts, studentId = STUDENT) => ({
    studentId,
    draft: { fields: [] },
    attempts,
    hintsShown: 0,
    solutionShown: false,
  });
  state.lessons['frames-cosine'] = {
    lastStep: null,
    understood: [],
    widgets: {},
    updatedAt: 1,
    answers: {
      'frame-matrix': record([
        attempt('frames-cosine', frameMatrix, { fields: transposed }, 1_700_000_000_000),
        attempt('frames-cosine', frameMatrix, { fields: fm.fields }, 1_700_000_100_000),
      ]),
      // the sign flipped: the lesson gives half the points
      'identify-elementary': record([
        attempt(
          'frames-cosine',
          elementary,
          { choice: el.choice, fields: [String(-Number(el.fields[0]))] },
          1_700_000_200_000,
        ),
      ]),
      // answered anonymously, before the student gave their id: another variant, not handed in
      'cosine-entry': record(
        [{ at: 1, fields: ['30'], correct: true, score: 1, misconception: null }],
        'anonymous-0123456789ab',
      ),
    },
  };
  expect(stateProblems(state)).toEqual([]);

  const exercises = submittedExercises(state, STUDENT);
  expect(exercises.map((e) => e.exerciseId)).toEqual(['frame-matrix', 'identify-elementary']);
  expect(exercises[0].attempts[0]).toEqual({
    submission: { fields: transposed },
    at: '2023-11-14T22:13:20.000Z',
  });

  const submission = makeSubmission({
    courseId: config.id,
    student: { id: STUDENT, name: 'Alice Martin' },
    appVersion: '0.1.0',
    coreVersion: engine.version,
    exercises,
  });
  expect(validateSubmission(submission)).toMatchObject({ ok: true });
  const graded = gradeSubmission(engine, courseDefinition(config, lessons), submission);
  const byId = Object.fromEntries(graded.results.map((r) => [r.exerciseId, r]));
  const pageRecords = state.lessons['frames-cosine'].answers;
  expect(byId['frame-matrix'].misconceptions).toEqual(['transposed']);
  expect(byId['frame-matrix'].fraction).toBe(
    Math.max(...pageRecords['frame-matrix'].attempts.map((a) => a.score)),
  );
  expect(byId['identify-elementary'].fraction).toBe(0.5);
  expect(byId['identify-elementary'].misconceptions).toEqual(['angle-sign']);
  expect(byId['cosine-entry'].attemptsGraded).toBe(0);
});
