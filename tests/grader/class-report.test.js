// The class report's numbers, from the grader's own details.json.
import { beforeAll, expect, test } from 'vitest';
import { engine as loadEngine } from '../core/load.js';
import { detailsJson, gradeClass } from '../../web/grader/gradebook.js';
import { classReport, validateGrades } from '../../web/report/class-report.js';
import { course, studentSubmission } from './fixtures.js';

let engine;
beforeAll(async () => {
  engine = await loadEngine();
});

test('distribution, success rates and misconceptions of a graded class', () => {
  const c = course();
  const plans = [
    { 'l1/frame': 'right', 'l1/quat': 'right', 'l2/order': 'right' }, // 4
    { 'l1/frame': ['transposed', 'transposed'], 'l2/order': 'right' }, // 1
    { 'l1/frame': ['transposed', 'right'] }, // 2
    {}, // 0
  ];
  const files = plans.map((plan, i) => ({
    name: `${i}.json`,
    content: JSON.stringify(studentSubmission(engine, c, { id: `s${i}` }, plan)),
  }));
  const grades = detailsJson(c, gradeClass(engine, c, files, null), engine.version);
  const checked = validateGrades(JSON.parse(JSON.stringify(grades)));
  expect(checked.ok).toBe(true);
  const r = classReport(checked.grades, 4);
  expect(r).toMatchObject({ students: 4, max: 4, mean: 7 / 4, median: 1.5 });
  expect(r.histogram.map((h) => h.count)).toEqual([1, 1, 1, 1]);
  const frame = r.perExercise.find((e) => e.key === 'l1/frame');
  expect(frame).toMatchObject({ attempted: 3, correct: 2, successRate: 0.5 });
  expect(frame.misconceptions).toEqual([{ code: 'transposed', count: 3 }]);
  expect(r.perExercise.find((e) => e.key === 'l1/quat').successRate).toBe(0.25);
});

test('a file that is not the grader’s output is refused with a reason', () => {
  expect(validateGrades({ hello: 1 })).toEqual({ ok: false, reason: 'not-grades' });
  expect(validateGrades({ format: 'mouvements-3d/grades', version: 2 })).toEqual({
    ok: false,
    reason: 'version',
  });
  expect(validateGrades({ format: 'mouvements-3d/grades', version: 1, course: {}, students: [] })).toEqual({
    ok: false,
    reason: 'incomplete',
  });
  expect(validateGrades(null).ok).toBe(false);
});

test('an empty class gives zeros, not NaN', () => {
  const r = classReport({ course: { exercises: [{ key: 'a', points: 2 }] }, students: [] });
  expect(r).toMatchObject({ students: 0, mean: 0, median: 0, max: 2 });
  expect(r.perExercise[0].successRate).toBe(0);
});

test('lists the records to look at: erased progress, missing attempts, attempts after the solution', () => {
  const c = course();
  const honest = studentSubmission(engine, c, { id: 'h1' }, { 'l1/frame': 'right' });
  honest.history = { gradedAttempts: 1, resets: [] };
  const erased = studentSubmission(engine, c, { id: 'r1', name: 'Rose' }, { 'l1/frame': ['wrong', 'right'] });
  erased.history = { gradedAttempts: 6, resets: ['2026-12-01T08:00:00.000Z'] };
  erased.exercises[0].solutionShownAt = '2026-12-01T09:00:30Z';
  const files = [honest, erased].map((s, i) => ({ name: `${i}.json`, content: JSON.stringify(s) }));
  const grades = detailsJson(c, gradeClass(engine, c, files, null), engine.version);
  const r = classReport(validateGrades(JSON.parse(JSON.stringify(grades))).grades);
  expect(r.records).toEqual([
    {
      studentId: 'r1',
      name: 'Rose',
      resets: 1,
      attemptsMissing: 4,
      afterSolution: [{ key: 'l1/frame', count: 1 }],
    },
  ]);
});

test('a student’s submission opened instead of details.json is named as such', () => {
  expect(validateGrades({ format: 'mouvements-3d/submission', version: 1 })).toEqual({
    ok: false,
    reason: 'submission',
  });
});

test('the files not graded, with their reason’s code to be said in the page’s language', async () => {
  const { say } = await import('../../web/grader/messages.js');
  const c = course();
  const files = [
    { name: 'ok.json', content: JSON.stringify(studentSubmission(engine, c, { id: 's1' }, {})) },
    { name: 'bad.json', content: '' },
  ];
  const grades = JSON.parse(
    JSON.stringify(detailsJson(c, gradeClass(engine, c, files, null), engine.version)),
  );
  const r = classReport(validateGrades(grades).grades, 4);
  expect(r.rejectedFiles).toEqual([
    { file: 'bad.json', code: 'json.empty', params: {}, words: 'empty file' },
  ]);
  expect(say(r.rejectedFiles[0], 'fr')).toBe('fichier vide');
});
