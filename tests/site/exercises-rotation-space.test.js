// Lesson 4's exercises (lessons/rotation-space/lesson.json) through the JS engine as the page and the grader use
// it: each statement states the tolerance the kind grades with, each worked solution renders its answer, each
// misconception the exercise can meet is fired by a mistake built here from the statement's values with the
// reference maths of tests/core/reference.js (not the kinds' C++) and gets its words, every choice has its words;
// and `npm run grade` (bin/grade-submissions.js, on the real course.json and lessons/) grades a class's submissions.
import { beforeAll, describe, expect, it } from 'vitest';
import { engine as loadEngine } from '../core/load.js';
import {
  MISTAKES,
  UNIFORM_SAMPLINGS,
  distanceOfTriples,
  rotationOfPoint,
} from './rotation-space-mistakes.js';
import { readLesson } from './course-files.js';
import { describeGradingByNpm, describeLessonExercises } from './lesson-exercises-kit.js';

const lesson = readLesson('rotation-space');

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

  it('rotation-vector and angle-at-point give a point with w < 0 in about half the variants', () => {
    for (const kind of ['rotation-vector', 'angle-at-point']) {
      const negative = variants(kind).filter((v) => v.values.q.value[0] < 0).length;
      expect(negative, kind).toBeGreaterThan(60);
      expect(negative, kind).toBeLessThan(140);
    }
  });

  it('same-point is the same rotation in about half its variants, and shows both kinds of point', () => {
    const vs = variants('same-point');
    const same = vs.filter((v) => {
      const a = rotationOfPoint(v.values.first),
        b = rotationOfPoint(v.values.second);
      return Math.max(...a.map((x, i) => Math.abs(x - b[i]))) < 1e-9;
    });
    for (const v of same) expect(v.expected.choice).toBe('same');
    expect(same.length).toBeGreaterThan(70);
    expect(same.length).toBeLessThan(130);
    expect(vs.some((v) => v.values.first.type === 'vector' && v.values.second.type === 'quaternion')).toBe(
      true,
    );
  });

  it('rotation-distance: near rotations, far triples; its answer is the angle of R₁ᵀR₂ from the triples', () => {
    for (const v of variants('rotation-distance')) {
      const d = distanceOfTriples(v.values);
      // the expected field is written to 6 significant digits
      expect(Math.abs(Number(v.expected.fields[0]) - d)).toBeLessThan(1e-3);
      const a = v.values.angles1.value,
        b = v.values.angles2.value;
      expect(Math.hypot(...a.map((x, i) => x - b[i]))).toBeGreaterThan(d + 29.5);
      expect(d).toBeGreaterThan(19.5);
    }
  });

  it('double-cover-turn turns by whole turns, odd and even, never zero', () => {
    const turns = variants('double-cover-turn').map((v) => v.values.turn.value / 360);
    for (const k of turns) expect(Number.isInteger(k) && k !== 0).toBe(true);
    expect(turns.some((k) => k % 2 === 0)).toBe(true);
    expect(turns.some((k) => k % 2 !== 0)).toBe(true);
  });

  it('uniform-sampling offers two samplings, both and neither; its answer agrees with the Haar test', () => {
    for (const v of variants('uniform-sampling')) {
      const [a, b] = [v.values.first.value, v.values.second.value];
      expect(v.answer.options).toEqual([a, b, 'both', 'neither']);
      const ua = UNIFORM_SAMPLINGS.includes(a),
        ub = UNIFORM_SAMPLINGS.includes(b);
      expect(v.expected.choice).toBe(ua && ub ? 'both' : ua ? a : ub ? b : 'neither');
    }
  });
});

describe('exact forms, as the statements invite', () => {
  it('rotation-vector grades components typed as multiples of π', () => {
    const exercise = lesson.exercises.find((e) => e.kind === 'rotation-vector');
    for (let i = 0; i < 20; i++) {
      const seed = engine.deriveSeed('exact-forms', `student-${i}`, exercise.id, 0);
      const { values } = engine.generate(exercise.kind, exercise.params ?? {}, seed);
      const q = values.q.value.map((x) => (values.q.value[0] < 0 ? -x : x));
      const deg = Math.round((2 * Math.acos(q[0]) * 180) / Math.PI);
      const vn = Math.hypot(q[1], q[2], q[3]);
      // the axis has integer coordinates over an integer length (3, 7, 9 or 11)
      const n = [3, 7, 9, 11].find((m) =>
        q.slice(1).every((x) => Math.abs((m * x) / vn - Math.round((m * x) / vn)) < 1e-9),
      );
      const typed = q.slice(1).map((x) => `${deg * Math.round((n * x) / vn)}π/${180 * n}`);
      const r = engine.grade(exercise.kind, exercise.params ?? {}, seed, { fields: typed }, {});
      expect(r, typed.join(' | ')).toMatchObject({ status: 'graded', correct: true });
    }
  });
});

describeGradingByNpm({
  lesson,
  engine: () => engine,
  mistakes: MISTAKES,
  mistaken: { exerciseId: 'rotation-distance', code: 'euler-distance' },
});
