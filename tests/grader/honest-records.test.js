// Honest records and no lost work, from the student's browser to the instructor's grader (docs/submissions.md):
// an attempt made after the worked solution was shown does not count and is reported; "Erase everything" and an
// import cannot make graded attempts vanish without the file saying so; an anonymous file is exported, says whose
// it is, and the grader refuses to credit it, saying why; the command line reports all of it.
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { engine as loadEngine } from '../core/load.js';
import { CONFIG, LESSONS, course, studentSubmission } from './fixtures.js';
import { detailsCsv, gradeClass } from '../../web/grader/gradebook.js';
import { gradeSubmission } from '../../web/grader/grade.js';
import { validateSubmission } from '../../web/grader/submission.js';
import { say } from '../../web/grader/messages.js';
import { Store } from '../../web/state/store.js';
import { exportSubmission } from '../../web/exercises/export-submission.js';
import { courseId } from '../../web/app/course-config.js';

let engine;
beforeAll(async () => {
  engine = await loadEngine();
});

const alice = { id: 'e001', name: 'Alice Martin' };
const file = (name, value) => ({ name, content: JSON.stringify(value) });

/** A localStorage in memory, and a store whose writes happen at once. */
function memoryStore() {
  const data = new Map();
  const storage = {
    getItem: (k) => (data.has(k) ? data.get(k) : null),
    setItem: (k, v) => data.set(k, String(v)),
    removeItem: (k) => data.delete(k),
  };
  return new Store(storage, { schedule: (fn) => (fn(), 0), cancel: () => {} });
}

const record = (studentId, attempts, extra = {}) => ({
  studentId,
  draft: { fields: [] },
  attempts: attempts.map((at) => ({ at, fields: ['0'], correct: false, score: 0, misconception: null })),
  hintsShown: 0,
  solutionShown: false,
  ...extra,
});

describe('attempts after the worked solution', () => {
  test('do not count, and the grade says how many there were and when the solution was shown', () => {
    const c = course();
    const sub = studentSubmission(engine, c, alice, { 'l1/frame': ['wrong', 'right'] });
    // the solution shown between the two attempts (09:00 and 09:01)
    sub.exercises[0].solutionShownAt = '2026-12-01T09:00:30Z';
    expect(validateSubmission(sub).ok).toBe(true);
    const frame = gradeSubmission(engine, c, sub).results.find((r) => r.key === 'l1/frame');
    expect(frame).toMatchObject({
      fraction: 0,
      attemptsGraded: 1,
      attemptsAfterSolution: 1,
      solutionShownAt: '2026-12-01T09:00:30Z',
    });
    // without the solution time the right answer counts: the check above is the time's doing
    delete sub.exercises[0].solutionShownAt;
    expect(gradeSubmission(engine, c, sub).results[0]).toMatchObject({
      fraction: 1,
      attemptsAfterSolution: 0,
    });
  });

  test('a bad solution time is refused with the reason', () => {
    const sub = studentSubmission(engine, course(), alice, { 'l1/frame': 'right' });
    sub.exercises[0].solutionShownAt = 'yesterday';
    expect(validateSubmission(sub)).toEqual({
      ok: false,
      reason: { code: 'sub.bad-date', params: { field: 'exercises[0].solutionShownAt', value: 'yesterday' } },
    });
  });
});

describe('the ledger: erase and import cannot hide graded attempts', () => {
  test('erasing keeps the count of graded attempts and notes the reset; the export and the grader show it', () => {
    const store = memoryStore();
    store.setStudent({ id: alice.id, name: alice.name });
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record(alice.id, [1000, 2000]));
    store.setExerciseRecord('frames-cosine', 'cosine-entry', record(alice.id, [3000]));
    expect(store.ledger(alice.id).attempts).toEqual([1000, 2000, 3000]);
    store.reset();
    // the progress is gone, and so is the identity...
    expect(store.state.lessons).toEqual({});
    expect(store.student().id).toBeNull();
    // ...but not the ledger, with the reset noted
    expect(store.ledger(alice.id).attempts).toEqual([1000, 2000, 3000]);
    expect(store.ledger(alice.id).resets).toHaveLength(1);

    // the same student gives their id again and answers once: the file says 3 graded attempts are not in it
    store.setStudent({ id: alice.id });
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record(alice.id, [5000]));
    const exported = JSON.parse(exportSubmission(store, { version: 'test' }).text);
    expect(exported.history.gradedAttempts).toBe(4);
    expect(exported.history.resets).toHaveLength(1);
    expect(exported.exercises.reduce((n, e) => n + e.attempts.length, 0)).toBe(1);
    expect(validateSubmission(exported).ok).toBe(true);
  });

  test('an import keeps the ledger, and notes a reset only when it drops graded attempts', () => {
    const store = memoryStore();
    store.setStudent({ id: alice.id });
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record(alice.id, [1000]));
    const backup = store.exportText();
    // importing its own export loses nothing: no reset
    expect(store.importText(backup)).toEqual([]);
    expect(store.ledger(alice.id)).toEqual({ attempts: [1000], resets: [] });
    // an older file without the attempt (or a hand-made one with an empty ledger) drops it: a reset, and the count
    // of attempts stays
    const older = JSON.parse(backup);
    delete older.ledger;
    older.lessons['frames-cosine'].answers = {};
    expect(store.importText(JSON.stringify(older))).toEqual([]);
    expect(store.ledger(alice.id).attempts).toEqual([1000]);
    expect(store.ledger(alice.id).resets).toHaveLength(1);
  });

  test('the grader reports resets and missing attempts, per student, in details.csv', () => {
    const c = course();
    const sub = studentSubmission(engine, c, alice, { 'l1/frame': 'right' });
    sub.history = { gradedAttempts: 4, resets: ['2026-12-01T08:00:00.000Z'] };
    const result = gradeClass(engine, c, [file('a.json', sub)], null);
    expect(result.students[0]).toMatchObject({ attemptsMissing: 3, resets: ['2026-12-01T08:00:00.000Z'] });
    const row = detailsCsv(result).split('\r\n')[1];
    expect(row).toBe('e001,Alice Martin,l1/frame,2,2,1,yes,,,0,2026-12-01T08:00:00.000Z,3,a.json');
  });
});

describe('anonymous work', () => {
  test('is exported at any time, and the file says it is anonymous', () => {
    const store = memoryStore();
    store.proposeLocalId('anonymous-00112233aabb');
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record('anonymous-00112233aabb', [1000]));
    const file = exportSubmission(store, { version: 'test' });
    expect(file.anonymous).toBe(true);
    expect(file.fileName).toBe(`${courseId}-anonymous-00112233aabb.json`);
    const exported = JSON.parse(file.text);
    expect(exported.student).toEqual({ id: 'anonymous-00112233aabb', anonymous: true });
    expect(exported.exercises).toHaveLength(1);
    expect(validateSubmission(exported).ok).toBe(true);
  });

  test('is refused by the grader, which says why and what to do', () => {
    const c = course();
    const sub = studentSubmission(
      engine,
      c,
      { id: 'anonymous-00112233aabb', anonymous: true },
      { 'l1/frame': 'right' },
    );
    expect(sub.student.anonymous).toBe(true);
    const result = gradeClass(engine, c, [file('anon.json', sub)], null);
    expect(result.students).toEqual([]);
    expect(result.rejected).toEqual([
      { file: 'anon.json', code: 'grade.anonymous', params: { id: 'anonymous-00112233aabb' } },
    ]);
    expect(say(result.rejected[0], 'en')).toBe(
      'anonymous (exported before the student entered their id; browser id "anonymous-00112233aabb"): not graded, ask the student to enter their id in a lesson and export again',
    );
    expect(say(result.rejected[0], 'fr')).toMatch(/^anonyme \(exporté avant/);
  });

  test('kept as practice is exported as practice, never graded', () => {
    const store = memoryStore();
    store.setStudent({ id: alice.id, localId: 'anonymous-00112233aabb' });
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record('anonymous-00112233aabb', [1000]));
    store.settleAnonymousRecord('frames-cosine', 'frame-matrix', 'anonymous-00112233aabb', 'practice');
    expect(store.exerciseRecord('frames-cosine', 'frame-matrix')).toBeUndefined();
    expect(store.lesson('frames-cosine').practice['frame-matrix']).toHaveLength(1);
    // settling twice (another tab, a replay) keeps one copy
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record('anonymous-00112233aabb', [1000]));
    store.settleAnonymousRecord('frames-cosine', 'frame-matrix', 'anonymous-00112233aabb', 'practice');
    expect(store.lesson('frames-cosine').practice['frame-matrix']).toHaveLength(1);
    const exported = JSON.parse(exportSubmission(store, { version: 'test' }).text);
    expect(exported.student).toEqual({ id: alice.id });
    expect(exported.exercises).toEqual([]);
    expect(exported.practice).toEqual([
      {
        lessonId: 'frames-cosine',
        exerciseId: 'frame-matrix',
        answeredAs: 'anonymous-00112233aabb',
        attempts: [{ submission: { fields: ['0'] }, at: '1970-01-01T00:00:01.000Z' }],
      },
    ]);
  });
});

describe('the command line', () => {
  let dir;
  beforeAll(() => {
    dir = mkdtempSync(join(tmpdir(), 'honest-'));
    writeFileSync(join(dir, 'course.json'), JSON.stringify(CONFIG));
    for (const [id, lesson] of Object.entries(LESSONS)) {
      mkdirSync(join(dir, 'lessons', id), { recursive: true });
      writeFileSync(join(dir, 'lessons', id, 'lesson.json'), JSON.stringify(lesson));
    }
  });
  afterAll(() => rmSync(dir, { recursive: true, force: true }));

  test('lists what the records say, and why an anonymous file is not graded', () => {
    const c = course();
    const reset = studentSubmission(engine, c, alice, { 'l1/frame': ['wrong', 'right'] });
    reset.history = { gradedAttempts: 5, resets: ['2026-12-01T08:00:00.000Z'] };
    reset.exercises[0].solutionShownAt = '2026-12-01T09:00:30Z';
    const anonymous = studentSubmission(
      engine,
      c,
      { id: 'anonymous-0a0b', anonymous: true },
      { 'l1/frame': 'right' },
    );
    mkdirSync(join(dir, 'in'));
    writeFileSync(join(dir, 'in', 'alice.json'), JSON.stringify(reset));
    writeFileSync(join(dir, 'in', 'anon.json'), JSON.stringify(anonymous));
    const bin = fileURLToPath(new URL('../../bin/grade-submissions.js', import.meta.url));
    const run = spawnSync(
      process.execPath,
      [
        bin,
        '--course',
        join(dir, 'course.json'),
        '--lessons',
        join(dir, 'lessons'),
        '--quiet',
        '--out',
        join(dir, 'out'),
        join(dir, 'in'),
      ],
      { encoding: 'utf8' },
    );
    expect(run.status, run.stderr).toBe(0);
    expect(run.stdout).toContain('To look at (the records say so): 1');
    expect(run.stdout).toContain(
      'alice.json): progress erased 1× (2026-12-01T08:00:00.000Z); 3 graded attempt(s) made in the browser are not in the file; attempts after the solution was shown, not counted: l1/frame (1)',
    );
    expect(run.stdout).toMatch(/anon\.json: anonymous \(exported before the student entered their id/);
    const details = readFileSync(join(dir, 'out', 'details.csv'), 'utf8');
    expect(details).toContain('2026-12-01T09:00:30Z,1,2026-12-01T08:00:00.000Z,3,');
  });
});
