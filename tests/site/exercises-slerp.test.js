// Lesson 6's exercises (lessons/slerp/lesson.json) through the JS engine as the page and the grader use it: each
// statement states the tolerance the kind grades with, each worked solution renders its answer, each misconception
// the exercise can meet is fired by a mistake built here from the statement's values with the reference maths of
// tests/core/reference.js (not the kinds' C++) and gets its words, every choice has its words; the variants are what
// the lesson needs (q₀·q₁ < 0 in about half, exact components); and `npm run grade` (bin/grade-submissions.js, on the
// real course.json and lessons/) grades a class's submissions of the lesson.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { engine as loadEngine } from '../core/load.js';
import { MISTAKES, rotationAngle, slerpRow, slerpTowards } from './slerp-mistakes.js';
import { readLesson } from './course-files.js';
import { describeLessonExercises } from './lesson-exercises-kit.js';
import { numberTex } from '../../web/exercises/values.js';
import { courseDefinition } from '../../web/grader/course.js';
import { makeSubmission } from '../../web/grader/submission.js';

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

describe('npm run grade on the course as configured', () => {
  let dir;
  afterAll(() => dir && rmSync(dir, { recursive: true, force: true }));

  it('grades submissions of lesson 6: right answers score the points, a misconception is named', () => {
    const root = new URL('../../', import.meta.url);
    const config = JSON.parse(readFileSync(new URL('course.json', root), 'utf8'));
    expect(config.lessons).toContain('slerp');
    const course = courseDefinition(
      config,
      Object.fromEntries(config.lessons.map((id) => [id, readLesson(id)])),
    );
    const ours = course.exercises.filter((e) => e.lessonId === 'slerp');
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
    dir = mkdtempSync(join(tmpdir(), 'grade-slerp-'));
    const right = submissionOf({ id: 'e300', name: 'Ana' }, (_ex, v) => v.expected);
    // Bob gives the LERP point's norm as 1.
    const bob = submissionOf({ id: 'e301', name: 'Bob' }, (ex, v) =>
      ex.exerciseId === 'lerp-norm' ? MISTAKES[ex.kind](v.values)['lerp-unnormalized'] : v.expected,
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
    expect(row('e301')).toBe(`e301,Bob,${total - points('lerp-norm')}`);
    const details = readFileSync(join(out, 'details.csv'), 'utf8');
    expect(details).toMatch(/e301,.*,slerp\/lerp-norm,.*lerp-unnormalized/);
  });
});
