// Lesson 7's exercises (lessons/dual-quaternions/lesson.json) through the JS engine as the page and the grader use
// it: each statement states the tolerance the kind grades with, each worked solution renders its answer, each
// misconception the exercise can meet is fired by a mistake built here from the statement's values with the
// reference maths of tests/core/reference.js (not the kinds' C++) and gets its words; the variants are what the
// lesson needs (bone 2's sign against bone 1's in about half, nothing along an axis, no zero translation); and
// `npm run grade` (bin/grade-submissions.js, on the real course.json and lessons/) grades a class's submissions.
import { beforeAll, describe, expect, it } from 'vitest';
import { engine as loadEngine } from '../core/load.js';
import { MISTAKES, RIGHT } from './dual-quaternions-mistakes.js';
import { readLesson } from './course-files.js';
import { describeGradingByNpm, describeLessonExercises } from './lesson-exercises-kit.js';

const lesson = readLesson('dual-quaternions');
const dot4 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];

let engine;
beforeAll(async () => {
  engine = await loadEngine();
});

it('has seven exercises on seven kinds, each in a step of the lesson', () => {
  expect(lesson.exercises.length).toBe(7);
  expect(new Set(lesson.exercises.map((e) => e.kind))).toEqual(new Set(Object.keys(MISTAKES)));
  const steps = new Set(lesson.steps.map((s) => s.id));
  for (const e of lesson.exercises) expect(steps.has(e.step), `${e.id} in ${e.step}`).toBe(true);
});

describeLessonExercises({
  lesson,
  engine: () => engine,
  mistakes: MISTAKES,
  requireTolerance: true,
});

describe('what the variants are, checked independently', () => {
  const exercise = (kind) => lesson.exercises.find((e) => e.kind === kind);
  const variants = (kind, n = 200) =>
    Array.from({ length: n }, (_, i) =>
      engine.generate(kind, exercise(kind).params ?? {}, engine.deriveSeed('variants', `s${i}`, kind, 0)),
    );

  it('DLB needs the sign alignment in about half the variants; the right answers agree with the maths here', () => {
    const dlb = variants('dlb-vertex');
    const negative = dlb.filter((v) => dot4(v.values.q1.value, v.values.q2.value) < 0).length;
    expect(negative).toBeGreaterThan(60);
    expect(negative).toBeLessThan(140);
    const close = (a, b) => Math.max(...a.map((x, i) => Math.abs(x - b[i])));
    for (const v of dlb.slice(0, 50))
      expect(close(v.expected.fields.map(Number), RIGHT.dlb(v.values))).toBeLessThan(1e-4);
    for (const v of variants('lbs-vertex', 50))
      expect(close(v.expected.fields.map(Number), RIGHT.lbs(v.values))).toBeLessThan(1e-4);
    for (const v of variants('screw-slide', 50)) {
      expect(Number(v.expected.fields[0])).toBeCloseTo(RIGHT.slide(v.values), 4);
      expect(v.values.qr.value[0]).toBeGreaterThan(0);
    }
  });

  it('shows every rotation exactly: components ±0.5, or ±0.2, ±0.4, ±0.8 (never 4/7 rounded)', () => {
    const exact = new Set([0.5, 0.2, 0.4, 0.8]);
    const kinds = {
      'dual-quat-translation': ['qr'],
      'compose-rigid-motions': ['qa', 'qb'],
      'dlb-vertex': ['q1', 'q2'],
    };
    for (const [kind, names] of Object.entries(kinds))
      for (const v of variants(kind, 60))
        for (const name of names)
          for (const x of v.values[name].value)
            expect(exact.has(Math.round(Math.abs(x) * 1e12) / 1e12), `${kind} ${name} ${x}`).toBe(true);
  });

  it('never a zero translation, never a rotation about a principal axis', () => {
    for (const kind of ['dual-quat-from-motion', 'compose-rigid-motions']) {
      for (const v of variants(kind, 100)) {
        for (const name of ['t', 'ta', 'tb'].filter((n) => v.values[n])) {
          const zeros = v.values[name].value.filter((x) => x === 0).length;
          expect(zeros, `${kind} ${name}`).toBeLessThanOrEqual(1);
        }
        for (const name of ['qr', 'qa', 'qb'].filter((n) => v.values[n])) {
          const axisZeros = v.values[name].value.slice(1).filter((x) => Math.abs(x) < 1e-12).length;
          expect(axisZeros, `${kind} ${name}`).toBe(0);
        }
      }
    }
  });
});

describeGradingByNpm({
  lesson,
  engine: () => engine,
  mistakes: MISTAKES,
  mistaken: { exerciseId: 'dlb-vertex', code: 'blend-method-swapped' },
});
