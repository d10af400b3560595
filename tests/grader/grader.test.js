// The grader: regrading from raw answers, the course's rules (latest/best, missing students,
// other courses, off-roster students) and Moodle's CSV.
import { beforeAll, describe, expect, test } from 'vitest';
import { engine as loadEngine } from '../core/load.js';
import { detailsCsv, detailsJson, gradeClass } from '../../web/grader/gradebook.js';
import { gradebookCsv } from '../../web/grader/lms-exports.js';
import { say } from '../../web/grader/messages.js';
import { gradeSubmission } from '../../web/grader/grade.js';
import { course, studentSubmission } from './fixtures.js';

let engine;
beforeAll(async () => {
  engine = await loadEngine();
});

const file = (name, value) => ({ name, content: JSON.stringify(value) });
const alice = { id: 'e001', name: 'Alice Martin', email: 'alice@example.org' };
const bob = { id: 'e002', name: 'Bob Durand', email: 'bob@example.org' };

describe('grading one submission', () => {
  test('right answers earn the points, mistakes do not, misconceptions are named', () => {
    const c = course();
    const sub = studentSubmission(engine, c, alice, {
      'l1/frame': ['transposed', 'right'],
      'l1/quat': 'wrong',
      'l2/order': 'right',
    });
    const g = gradeSubmission(engine, c, sub);
    expect(g.max).toBe(4);
    const by = Object.fromEntries(g.results.map((r) => [r.key, r]));
    expect(by['l1/frame']).toMatchObject({
      earned: 2,
      correct: true,
      attemptsGraded: 2,
      misconceptions: ['transposed'],
    });
    expect(by['l1/quat']).toMatchObject({ earned: 0, correct: false });
    expect(by['l2/order'].earned).toBe(1);
    expect(g.total).toBe(3);
  });

  test('only the allowed attempts count, and invalid input is not an attempt', () => {
    const c = course();
    // frame allows 2 attempts: the right answer third comes too late; "abc" does not use one up.
    const late = gradeSubmission(
      engine,
      c,
      studentSubmission(engine, c, alice, { 'l1/frame': ['wrong', 'wrong', 'right'] }),
    );
    expect(late.results[0].earned).toBe(0);
    const typo = gradeSubmission(
      engine,
      c,
      studentSubmission(engine, c, alice, { 'l1/frame': ['abc', 'wrong', 'right'] }),
    );
    expect(typo.results[0]).toMatchObject({ earned: 2, attemptsGraded: 2 });
  });

  test('a score reported by the browser is ignored: only the raw answer counts', () => {
    const c = course();
    const sub = studentSubmission(engine, c, alice, { 'l1/frame': 'wrong' });
    sub.exercises[0].attempts[0].result = { correct: true, score: 1 };
    sub.score = 999;
    expect(gradeSubmission(engine, c, sub).total).toBe(0);
  });

  test('each student is graded on their own variant', () => {
    const c = course();
    const aliceAnswers = studentSubmission(engine, c, alice, { 'l1/frame': 'right' });
    // Bob hands in Alice's answers under his own id: they do not fit his variant.
    const copied = { ...aliceAnswers, student: bob };
    expect(gradeSubmission(engine, c, copied).results[0].earned).toBe(0);
  });
});

describe('grading a class', () => {
  const roster = [
    { idnumber: 'e001', email: 'alice@example.org', name: 'Alice Martin', row: 2 },
    { idnumber: 'e002', email: 'bob@example.org', name: 'Bob Durand', row: 3 },
    { idnumber: 'e003', email: 'chloe@example.org', name: 'Chloé Petit', row: 4 },
  ];

  test('latest wins by default; best when the course says so; superseded files are listed', () => {
    const early = studentSubmission(engine, course(), alice, { 'l1/frame': 'right' }, '2026-12-01T10:00:00Z');
    const late = studentSubmission(engine, course(), alice, { 'l1/frame': 'wrong' }, '2026-12-02T10:00:00Z');
    const files = [file('early.json', early), file('late.json', late)];
    const latest = gradeClass(engine, course(), files, roster);
    expect(latest.students).toHaveLength(1);
    expect(latest.students[0]).toMatchObject({ file: 'late.json', total: 0 });
    expect(latest.superseded).toEqual([
      { file: 'early.json', student: 'e001', keptFile: 'late.json', rule: 'latest' },
    ]);
    const best = gradeClass(engine, course({ multipleSubmissions: 'best' }), files, roster);
    expect(best.students[0]).toMatchObject({ file: 'early.json', total: 2 });
  });

  test('roster students without a submission are listed and graded 0 or blank', () => {
    const files = [file('a.json', studentSubmission(engine, course(), alice, { 'l1/frame': 'right' }))];
    const r = gradeClass(engine, course(), files, roster);
    expect(r.missing.map((m) => m.idnumber)).toEqual(['e002', 'e003']);
    const csv = gradebookCsv(course(), r, roster).split('\r\n');
    expect(csv[0]).toBe('ID number,Full name,Test total');
    expect(csv).toContain('e001,Alice Martin,2');
    expect(csv).toContain('e002,Bob Durand,0');
    const blank = gradebookCsv(course({ missingSubmission: 'blank' }), r, roster).split('\r\n');
    expect(blank).toContain('e003,Chloé Petit,');
  });

  test('another course and off-roster students are rejected with the reason', () => {
    const other = studentSubmission(engine, course({ id: 'another-course' }), alice, { 'l1/frame': 'right' });
    const stranger = studentSubmission(
      engine,
      course(),
      { id: 'x999', name: 'Eve' },
      { 'l1/frame': 'right' },
    );
    const r = gradeClass(engine, course(), [file('other.json', other), file('eve.json', stranger)], roster);
    expect(r.rejected.map((x) => [x.file, x.code])).toEqual([
      ['other.json', 'grade.other-course'],
      ['eve.json', 'grade.not-on-roster'],
    ]);
    expect(r.rejected.map((x) => say(x, 'en'))).toEqual([
      'for course "another-course", not "test-course"',
      'student "x999" is not on the roster (ID number)',
    ]);
    expect(r.students).toEqual([]);
  });

  test('without a roster every valid submission is graded, identified by email if no ids', () => {
    const r = gradeClass(
      engine,
      course(),
      [file('b.json', studentSubmission(engine, course(), bob, { 'l2/order': 'right' }))],
      null,
    );
    expect(r.students[0]).toMatchObject({ studentId: 'e002', total: 1 });
    expect(r.missing).toEqual([]);
  });

  test('the detailed outputs carry every exercise and the misconception codes', () => {
    const files = [
      file(
        'a.json',
        studentSubmission(engine, course(), alice, { 'l1/frame': ['transposed', 'transposed'] }),
      ),
    ];
    const r = gradeClass(engine, course(), files, roster);
    const lines = detailsCsv(r).split('\r\n');
    expect(lines[0]).toBe(
      'Student ID,Name,Exercise,Points,Earned,Graded attempts,Correct,Misconceptions,Solution shown at,Attempts after solution (not counted),Progress erased at,Graded attempts missing from the file,File',
    );
    // a file without history (exported before the ledger existed): erase and missing attempts unknown
    expect(lines[1]).toBe(
      'e001,Alice Martin,l1/frame,2,0,2,no,transposed transposed,,0,unknown,unknown,a.json',
    );
    const json = detailsJson(course(), r, engine.version);
    expect(json.course.exercises.map((e) => e.key)).toEqual(['l1/frame', 'l1/quat', 'l2/order']);
    expect(json.students[0].results[0].misconceptions).toEqual(['transposed', 'transposed']);
    expect(json.missing).toHaveLength(2);
  });

  test('partial credit from the lesson data', () => {
    const c = course();
    const ex = c.exercises.find((e) => e.key === 'l1/quat');
    const seed = engine.deriveSeed(c.id, alice.id, ex.key, 0);
    const v = engine.generate(ex.kind, ex.params, seed);
    // The direction typed unnormalized: (cos θ/2, sin θ/2 · d).
    const d = v.values.direction.value;
    const h = (v.values.angle.value * Math.PI) / 360;
    const sub = studentSubmission(engine, c, alice, {});
    sub.exercises.push({
      lessonId: 'l1',
      exerciseId: 'quat',
      attempts: [{ submission: { fields: [Math.cos(h), ...d.map((x) => Math.sin(h) * x)].map(String) } }],
    });
    expect(gradeSubmission(engine, c, sub).results[1]).toMatchObject({
      earned: 0.5,
      misconceptions: ['unnormalized'],
    });
  });
});
