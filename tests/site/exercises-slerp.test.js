// Lesson 6's exercises (lessons/slerp/lesson.json) through the JS engine as the page and the grader use it: each
// statement states the tolerance the kind grades with, each worked solution renders its answer, each misconception
// the exercise can meet is fired by a mistake built here from the statement's values with the reference maths of
// tests/core/reference.js (not the kinds' C++) and gets its words, every choice has its words; the variants are what
// the lesson needs (q₀·q₁ < 0 in about half, exact components); and `npm run grade` (bin/grade-submissions.js, on the
// real course.json and lessons/) grades a class's submissions of the lesson.
import { beforeAll, describe, expect, it } from 'vitest';
import { engine as loadEngine } from '../core/load.js';
import { MISTAKES, rotationAngle, slerpRow, slerpTowards } from './slerp-mistakes.js';
import { readLesson } from './course-files.js';
import { describeGradingByNpm, describeLessonExercises } from './lesson-exercises-kit.js';
import { numberTex } from '../../web/exercises/values.js';

const lesson = readLesson('slerp');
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
});

describe('what the variants are, checked independently', () => {
  const exercise = (kind) => lesson.exercises.find((e) => e.kind === kind);
  const variants = (kind, n = 200) =>
    Array.from({ length: n }, (_, i) =>
      engine.generate(kind, exercise(kind).params ?? {}, engine.deriveSeed('variants', `s${i}`, kind, 0)),
    );

  it('needs the sign check in about half the variants, and never in lerp-norm', () => {
    for (const kind of ['slerp-midpoint', 'slerp-omega', 'sign-check', 'slerp-speed']) {
      const negative = variants(kind).filter((v) => dot4(v.values.q0.value, v.values.q1.value) < 0).length;
      expect(negative, kind).toBeGreaterThan(60);
      expect(negative, kind).toBeLessThan(140);
    }
    for (const v of variants('lerp-norm', 100))
      expect(dot4(v.values.q0.value, v.values.q1.value)).toBeGreaterThan(0);
    const wNegative = variants('slerp-at-t').filter((v) => v.values.q1.value[0] < 0).length;
    expect(wNegative).toBeGreaterThan(60);
    expect(wNegative).toBeLessThan(140);
  });

  it('shows the quaternions of the pairs in exact form (½, √2/2, √3/2, √6/4…)', () => {
    for (const kind of ['slerp-midpoint', 'slerp-omega', 'lerp-norm'])
      for (const v of variants(kind, 40))
        for (const x of [...v.values.q0.value, ...v.values.q1.value])
          expect(numberTex(x, 'en'), `${kind} ${x}`).not.toMatch(/\d\.\d/);
  });

  it('slerp-midpoint: the answer is the half-way point of the short arc', () => {
    for (const v of variants('slerp-midpoint', 100)) {
      const q0 = v.values.q0.value,
        q1 = v.values.q1.value;
      const target = dot4(q0, q1) < 0 ? q1.map((x) => -x) : q1;
      const m = slerpTowards(q0, target, 0.5);
      const got = v.expected.fields.map(Number);
      const diff = Math.min(...[1, -1].map((s) => Math.max(...m.map((x, i) => Math.abs(s * x - got[i])))));
      expect(diff).toBeLessThan(1e-5);
    }
  });

  it('which-path: exactly one row is SLERP’s and it is the answer; the others are off it', () => {
    for (const v of variants('which-path', 100)) {
      const row = slerpRow(v.values);
      const slerps = ['A', 'B', 'C'].filter(
        (l) =>
          v.values[`angles${l}`].value.every((x, i) => Math.abs(x - row[i]) < 6e-4) &&
          v.values[`norms${l}`].value.every((n) => Math.abs(n - 1) < 1e-9),
      );
      expect(slerps.map((l) => `path-${l.toLowerCase()}`)).toEqual([v.expected.choice]);
      expect(rotationAngle(v.values.q0.value, v.values.q1.value)).toBeGreaterThanOrEqual(119.99);
      expect(v.values.theta.value).toBeCloseTo(rotationAngle(v.values.q0.value, v.values.q1.value), 2);
    }
  });
});

describeGradingByNpm({
  lesson,
  engine: () => engine,
  mistakes: MISTAKES,
  mistaken: { exerciseId: 'lerp-norm', code: 'lerp-unnormalized' },
});
