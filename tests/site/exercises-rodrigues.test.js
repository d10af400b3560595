// Lesson 3's exercises (lessons/rodrigues/lesson.json) through the JS engine as the page and the grader use it:
// each statement states the tolerance the kind grades with, each worked solution renders its answer, each
// misconception the exercise can meet is fired by a mistake built here from the statement's values with the
// reference maths of tests/core/reference.js (not the kinds' C++), and gets its words; and `npm run grade`
// (bin/grade-submissions.js, on the real course.json and lessons/) grades a class's submissions of the lesson.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { engine as loadEngine } from '../core/load.js';
import { matrixOfQuat, mul, qaxis, qrotate, transpose } from '../core/reference.js';
import { readLesson } from './course-files.js';
import { answerMarkdown, fillTemplate } from '../../web/exercises/values.js';
import { attachFeedback } from '../../web/exercises/feedback.js';
import { courseDefinition } from '../../web/grader/course.js';
import { makeSubmission } from '../../web/grader/submission.js';
import table from '../../lessons/misconceptions.json';

const lesson = readLesson('rodrigues');
const DEG = Math.PI / 180;
const SEEDS = 60;

let engine;
let kinds;
beforeAll(async () => {
  engine = await loadEngine();
  kinds = new Map(engine.kinds().map((k) => [k.kind, k]));
});

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a) => a.map((x) => x / Math.sqrt(dot(a, a)));
const add = (...vs) => [0, 1, 2].map((i) => vs.reduce((s, v) => s + v[i], 0));
const scale = (k, v) => v.map((x) => k * x);
/** The matrix of v ↦ k × v, column j being k × e_j. */
const crossOf = (k) => {
  const cols = [0, 1, 2].map((j) =>
    cross(
      k,
      [0, 1, 2].map((i) => (i === j ? 1 : 0)),
    ),
  );
  return [0, 1, 2].flatMap((r) => cols.map((c) => c[r]));
};
const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const combine = (a, A, b, B) => I.map((x, i) => x + a * A[i] + b * B[i]);
const fields = (numbers) => ({ fields: numbers.map((x) => String(x)) });
const trace = (m) => m[0] + m[4] + m[8];

/** For each kind, the mistakes a student makes, built from what the statement shows: code → submission. */
const MISTAKES = {
  'matrix-from-axis-angle'(values) {
    const d = values.direction.value;
    const u = unit(d);
    const t = values.angle.value * DEG;
    const [s, c] = [Math.sin(t), Math.cos(t)];
    const U = crossOf(u);
    const D = crossOf(d);
    const R = matrixOfQuat(qaxis(u, t));
    return {
      unnormalized: fields(combine(s, D, 1 - c, mul(D, D))),
      'sin-cos-swapped': fields(combine(c, U, 1 - s, mul(U, U))),
      'cross-term-sign': fields(transpose(R)),
      'degrees-radians': fields(matrixOfQuat(qaxis(u, values.angle.value))),
    };
  },
  'cross-matrix'(values) {
    const d = values.direction.value;
    return {
      unnormalized: fields(crossOf(d)),
      'cross-term-sign': fields(crossOf(unit(d)).map((x) => -x)),
    };
  },
  'rotate-by-rodrigues'(values) {
    const d = values.direction.value;
    const v = values.v.value;
    const u = unit(d);
    const deg = values.angle.value;
    const t = deg * DEG;
    const along = scale(dot(u, v), u);
    const across = add(v, scale(-1, along));
    return {
      unnormalized: fields(
        add(scale(Math.cos(t), v), scale(Math.sin(t), cross(d, v)), scale((1 - Math.cos(t)) * dot(d, v), d)),
      ),
      'sin-cos-swapped': fields(add(along, scale(Math.sin(t), across), scale(Math.cos(t), cross(u, v)))),
      'cross-term-sign': fields(qrotate(qaxis(u, -t), v)),
      'degrees-radians': fields(qrotate(qaxis(u, deg), v)),
    };
  },
  'angle-from-trace'(values) {
    return { 'degrees-radians': fields([Math.acos((trace(values.R.value) - 1) / 2)]) };
  },
  'axis-angle-from-matrix'(values, expected) {
    const R = values.R.value;
    const e = expected.fields.map(Number);
    const w = [R[7] - R[5], R[2] - R[6], R[3] - R[1]];
    const theta = Math.acos(Math.max(-1, Math.min(1, (trace(R) - 1) / 2))) / DEG;
    const m = {
      unnormalized: fields([3 * e[0], 3 * e[1], 3 * e[2], e[3]]),
      'degrees-radians': fields([e[0], e[1], e[2], e[3] * DEG]),
    };
    // θ from acos, the axis against R − Rᵀ: the inverse (not at a half turn, which is its own inverse)
    if (Math.hypot(...w) > 1e-6) m['acos-axis-sign'] = fields([...scale(-1, unit(w)), theta]);
    return m;
  },
  'same-rotation'(values, expected) {
    const R1 = matrixOfQuat(qaxis(unit(values.direction1.value), values.angle1.value * DEG));
    const R2 = matrixOfQuat(qaxis(unit(values.direction2.value), values.angle2.value * DEG));
    const same = R1.every((x, i) => Math.abs(x - R2[i]) < 1e-9);
    expect(expected.choice).toBe(same ? 'same' : 'different');
    const code = !same
      ? 'angle-sign'
      : values.angle1.value === 180
        ? 'half-turn-one-axis'
        : 'axis-angle-not-unique';
    return { [code]: { choice: same ? 'different' : 'same' } };
  },
};

it('has at least six exercises on six kinds, for the steps that teach them', () => {
  expect(lesson.exercises.length).toBeGreaterThanOrEqual(6);
  expect(new Set(lesson.exercises.map((e) => e.kind))).toEqual(new Set(Object.keys(MISTAKES)));
  const half = lesson.exercises.find((e) => e.params?.halfTurn);
  expect(half?.kind).toBe('axis-angle-from-matrix');
});

describe.each(lesson.exercises.map((e) => [e.id, e]))('%s', (_id, exercise) => {
  const paramsOf = () => ({ ...kinds.get(exercise.kind).params, ...(exercise.params ?? {}) });
  const seedOf = (i) => engine.deriveSeed('rodrigues-test', `student-${i}`, exercise.id, 0);

  it('states the tolerance it is graded with, in both languages', () => {
    const p = paramsOf();
    if ('tolerance' in p) {
      expect(exercise.statement.en).toContain(`within ${p.tolerance}`);
      expect(exercise.statement.fr).toContain(`à ${String(p.tolerance).replace('.', ',')} près`);
    }
    if ('toleranceDeg' in p) {
      expect(exercise.statement.en).toContain(`within ${p.toleranceDeg}°`);
      expect(exercise.statement.fr).toContain(`à ${String(p.toleranceDeg).replace('.', ',')}° près`);
    }
  });

  it('renders its worked solution with the answer typeset, never as raw data', () => {
    for (let i = 0; i < 12; i++) {
      const v = engine.generate(exercise.kind, exercise.params ?? {}, seedOf(i));
      for (const lang of ['fr', 'en']) {
        const answer = answerMarkdown(v.answer, v.expected, lang, exercise.options);
        const text = fillTemplate(exercise.solution[lang].replaceAll('{{answer}}', answer), v.values, lang);
        expect(text).not.toMatch(/"fields"|\{\{|undefined|NaN/);
      }
    }
  });

  it(`names each mistake built from the statement, over ${SEEDS} variants, with words for it`, () => {
    const fired = new Set();
    for (let i = 0; i < SEEDS; i++) {
      const seed = seedOf(i);
      const v = engine.generate(exercise.kind, exercise.params ?? {}, seed);
      for (const [code, submission] of Object.entries(MISTAKES[exercise.kind](v.values, v.expected))) {
        const r = engine.grade(
          exercise.kind,
          exercise.params ?? {},
          seed,
          submission,
          exercise.partialCredit ?? {},
        );
        // a constructed mistake may happen to build the right answer (radians that land on the same rotation)
        if (r.correct) continue;
        expect(r.misconception, `${code} ${JSON.stringify(v.values)}`).toBe(code);
        expect(r.score).toBe(exercise.partialCredit?.[code] ?? 0);
        const words = attachFeedback(table, r, exercise).explanation;
        expect(words?.fr && words?.en, code).toBeTruthy();
        if (exercise.feedback?.[code]) expect(words).toEqual(exercise.feedback[code]);
        fired.add(code);
      }
    }
    const possible = new Set(kinds.get(exercise.kind).misconceptions);
    if (exercise.params?.halfTurn) possible.delete('acos-axis-sign'); // a half turn is its own inverse
    expect([...fired].sort()).toEqual([...possible].sort());
  });
});

describe('npm run grade on the course as configured', () => {
  let dir;
  afterAll(() => dir && rmSync(dir, { recursive: true, force: true }));

  it('grades submissions of lesson 3: right answers score the points, a misconception is named', () => {
    const root = new URL('../../', import.meta.url);
    const config = JSON.parse(readFileSync(new URL('course.json', root), 'utf8'));
    expect(config.lessons).toContain('rodrigues');
    const course = courseDefinition(
      config,
      Object.fromEntries(config.lessons.map((id) => [id, readLesson(id)])),
    );
    const ours = course.exercises.filter((e) => e.lessonId === 'rodrigues');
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
    dir = mkdtempSync(join(tmpdir(), 'grade-rodrigues-'));
    const right = submissionOf({ id: 'e100', name: 'Ana' }, (_ex, v) => v.expected);
    // Bob builds every matrix with the sign of the U term flipped: Rᵀ.
    const bob = submissionOf({ id: 'e101', name: 'Bob' }, (ex, v) =>
      ex.exerciseId === 'matrix-from-axis-angle'
        ? MISTAKES[ex.kind](v.values)['cross-term-sign']
        : v.expected,
    );
    writeFileSync(join(dir, 'ana.json'), JSON.stringify(right));
    writeFileSync(join(dir, 'bob.json'), JSON.stringify(bob));
    const bin = fileURLToPath(new URL('bin/grade-submissions.js', root));
    const out = join(dir, 'out');
    const r = spawnSync(process.execPath, [bin, '--quiet', '--out', out, dir], { encoding: 'utf8' });
    expect(r.status, r.stderr).toBe(0);
    const total = ours.reduce((s, e) => s + e.points, 0);
    const points = ours.find((e) => e.exerciseId === 'matrix-from-axis-angle').points;
    const gradebook = readFileSync(join(out, 'gradebook.csv'), 'utf8').split('\r\n');
    expect(gradebook).toContain(`e100,Ana,${total}`);
    expect(gradebook).toContain(`e101,Bob,${total - points}`);
    const details = readFileSync(join(out, 'details.csv'), 'utf8');
    expect(details).toMatch(/e101,.*,rodrigues\/matrix-from-axis-angle,.*cross-term-sign/);
  });
});
