// Lesson 5's exercises (lessons/quaternions/lesson.json) through the JS engine as the page and the grader use it:
// each statement states the tolerance the kind grades with, each worked solution renders its answer, each
// misconception the exercise can meet is fired by a mistake built here from the statement's values with the
// reference maths of tests/core/reference.js (not the kinds' C++) and gets its words; the variants are what the
// issue asks for (a trace near −1, w < 0, quaternions that are not unit); and `npm run grade` grades the lesson.
import { beforeAll, describe, expect, it } from 'vitest';
import { engine as loadEngine } from '../core/load.js';
import { MISTAKES } from './quaternions-mistakes.js';
import { readLesson } from './course-files.js';
import { describeGradingByNpm, describeLessonExercises } from './lesson-exercises-kit.js';

const lesson = readLesson('quaternions');

let engine;
let kinds;
beforeAll(async () => {
  engine = await loadEngine();
  kinds = new Map(engine.kinds().map((k) => [k.kind, k]));
});

it('has eight exercises on eight kinds, each in a step of the lesson', () => {
  expect(lesson.exercises.length).toBe(8);
  expect(new Set(lesson.exercises.map((e) => e.kind))).toEqual(new Set(Object.keys(MISTAKES)));
  const steps = new Set(lesson.steps.map((s) => s.id));
  for (const e of lesson.exercises) expect(steps.has(e.step), `${e.id} in ${e.step}`).toBe(true);
});

it('covers the misconceptions issue 16 names', () => {
  const codes = new Set(lesson.exercises.flatMap((e) => kinds.get(e.kind).misconceptions));
  for (const code of [
    'half-angle',
    'reversed-order',
    'scalar-last',
    'unnormalized',
    'conjugate-for-inverse',
    'slide-w-formula',
    'slide-angle-formula',
  ])
    expect(codes.has(code), code).toBe(true);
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
  const trace = (m) => m[0] + m[4] + m[8];

  it('quat-from-matrix gives exact half turns (trace −1) and traces near −1 in a good share of variants', () => {
    const traces = variants('quat-from-matrix').map((v) => trace(v.values.R.value));
    const halfTurns = traces.filter((t) => Math.abs(t + 1) < 1e-12).length;
    const near = traces.filter((t) => t > -1 + 1e-12 && t < -0.5).length;
    expect(halfTurns).toBeGreaterThan(25);
    expect(near).toBeGreaterThan(25);
    expect(traces.filter((t) => t > 0).length).toBeGreaterThan(25);
  });

  it('axis-angle-from-quat always shows w < 0, and never a half turn', () => {
    for (const v of variants('axis-angle-from-quat')) {
      expect(v.values.q.value[0]).toBeLessThan(-1e-3);
      expect(Math.abs(Math.hypot(...v.values.q.value) - 1)).toBeLessThan(1e-12);
    }
  });

  it('quat-inverse and matrix-from-quat give quaternions that are not unit, with an integer norm', () => {
    for (const kind of ['quat-inverse', 'matrix-from-quat'])
      for (const v of variants(kind, 60)) {
        const n = Math.hypot(...v.values.q.value);
        expect(n, kind).toBeGreaterThan(1.5);
        expect(Math.abs(n - Math.round(n)), kind).toBeLessThan(1e-12);
      }
  });

  it('quat-product: ab and ba always differ (the cross term is never zero)', () => {
    for (const v of variants('quat-product')) {
      const [a, b] = [v.values.a.value.slice(1), v.values.b.value.slice(1)];
      const cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
      expect(Math.hypot(...cross)).toBeGreaterThan(0.5);
    }
  });

  it('rotate-by-quaternion always moves p', () => {
    for (const v of variants('rotate-by-quaternion')) {
      const p = v.values.p.value,
        image = v.expected.fields.map(Number);
      expect(Math.max(...p.map((x, i) => Math.abs(x - image[i])))).toBeGreaterThan(0.4);
    }
  });
});

describeGradingByNpm({
  lesson,
  engine: () => engine,
  mistakes: MISTAKES,
  mistaken: { exerciseId: 'quat-inverse', code: 'conjugate-for-inverse' },
});
