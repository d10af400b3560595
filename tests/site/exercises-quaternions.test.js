// Lesson 5's exercises (lessons/quaternions/lesson.json) through the JS engine as the page and the grader use it:
// each statement states the tolerance the kind grades with, each worked solution renders its answer, each
// misconception the exercise can meet is fired by a mistake built here from the statement's values with the
// reference maths of tests/core/reference.js (not the kinds' C++) and gets its words; the variants are what the
// issue asks for (a trace near −1, w < 0, quaternions that are not unit); and `npm run grade` grades the lesson.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { engine as loadEngine } from '../core/load.js';
import { MISTAKES } from './quaternions-mistakes.js';
import { readLesson } from './course-files.js';
import { describeLessonExercises } from './lesson-exercises-kit.js';
import { courseDefinition } from '../../web/grader/course.js';
import { makeSubmission } from '../../web/grader/submission.js';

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

describe('npm run grade on the course as configured', () => {
  let dir;
  afterAll(() => dir && rmSync(dir, { recursive: true, force: true }));

  // The grader runs as a child process: on a loaded machine it takes seconds.
  it('grades submissions of lesson 5: right answers score the points, a misconception is named', () => {
    const root = new URL('../../', import.meta.url);
    const config = JSON.parse(readFileSync(new URL('course.json', root), 'utf8'));
    expect(config.lessons).toContain('quaternions');
    const course = courseDefinition(
      config,
      Object.fromEntries(config.lessons.map((id) => [id, readLesson(id)])),
    );
    const ours = course.exercises.filter((e) => e.lessonId === 'quaternions');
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
    dir = mkdtempSync(join(tmpdir(), 'grade-quaternions-'));
    const right = submissionOf({ id: 'e300', name: 'Ana' }, (_ex, v) => v.expected);
    // Bob takes the conjugate for the inverse.
    const bob = submissionOf({ id: 'e301', name: 'Bob' }, (ex, v) =>
      ex.exerciseId === 'quat-inverse' ? MISTAKES[ex.kind](v.values)['conjugate-for-inverse'] : v.expected,
    );
    writeFileSync(join(dir, 'ana.json'), JSON.stringify(right));
    writeFileSync(join(dir, 'bob.json'), JSON.stringify(bob));
    const bin = fileURLToPath(new URL('bin/grade-submissions.js', root));
    const out = join(dir, 'out');
    const r = spawnSync(process.execPath, [bin, '--quiet', '--out', out, dir], { encoding: 'utf8' });
    expect(r.status, r.stderr).toBe(0);
    const points = (id) => ours.find((e) => e.exerciseId === id).points;
    const gradebook = readFileSync(join(out, 'gradebook.csv'), 'utf8').split('\r\n');
    const total = ours.reduce((s, e) => s + e.points, 0);
    const row = (id) => gradebook.find((l) => l.startsWith(`${id},`));
    expect(row('e300')).toBe(`e300,Ana,${total}`);
    expect(row('e301')).toBe(`e301,Bob,${total - points('quat-inverse')}`);
    const details = readFileSync(join(out, 'details.csv'), 'utf8');
    expect(details).toMatch(/e301,.*,quaternions\/quat-inverse,.*conjugate-for-inverse/);
  }, 60_000);
});
