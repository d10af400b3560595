// The grading rules that a file cannot game (issue 21, §1–3): strict field types, attempts merged and in time order,
// parsed dates, future and unreadable dates flagged, the tie rule, the uploader checked against the claimed student,
// and the files for the LMS checked against the rules of Moodle's and Canvas's own importers.
import Papa from 'papaparse';
import { beforeAll, describe, expect, test } from 'vitest';
import { gradeClass, preferred } from '../../web/grader/gradebook.js';
import { gradeSubmission } from '../../web/grader/grade.js';
import { canvasCsv, gradebookCsv, unmatchedCsv, worksheetCsv } from '../../web/grader/lms-exports.js';
import { say, STRINGS } from '../../web/grader/messages.js';
import { parseRoster } from '../../web/grader/roster.js';
import { validateSubmission } from '../../web/grader/submission.js';
import { uploaderOf } from '../../web/grader/uploader.js';
import { engine as loadEngine } from '../core/load.js';
import { course, studentSubmission } from './fixtures.js';

let engine;
beforeAll(async () => {
  engine = await loadEngine();
});

const file = (name, value) => ({ name, content: JSON.stringify(value) });
const alice = { id: 'e001', name: 'Alice Martin' };
const bob = { id: 'e002', name: 'Bob Durand' };
const NOW = Date.parse('2026-12-10T12:00:00Z');

describe('fields of the wrong type reject the file, naming the field', () => {
  const base = () => studentSubmission(engine, course(), alice, { 'l1/frame': 'right' });
  test.each([
    ['an email that is a number', (s) => (s.student.email = 42), 'student.email', 'type.number'],
    ['an id that is a list', (s) => (s.student.id = ['e001']), 'student.id', 'type.list'],
    ['a name that is an object', (s) => (s.student.name = { first: 'A' }), 'student.name', 'type.object'],
    ['anonymous as text', (s) => (s.student.anonymous = 'yes'), 'student.anonymous', 'type.long-text'],
    ['exportedAt as a number', (s) => (s.exportedAt = 1733000000), 'exportedAt', 'type.number'],
    ['attempts as an object', (s) => (s.exercises[0].attempts = {}), 'exercises[0].attempts', 'type.object'],
    [
      'an attempt date as a number',
      (s) => (s.exercises[0].attempts[0].at = 5),
      'exercises[0].attempts[0].at',
      'type.number',
    ],
    [
      'a negative count',
      (s) => (s.history = { gradedAttempts: -1, resets: [] }),
      'history.gradedAttempts',
      'type.number',
    ],
    ['a course id that is null', (s) => (s.courseId = null), 'courseId', 'type.null'],
  ])('%s', (_what, spoil, field, actual) => {
    const sub = base();
    spoil(sub);
    const r = validateSubmission(sub);
    expect(r.ok).toBe(false);
    expect(r.reason.code).toBe('sub.wrong-type');
    expect(r.reason.params.field).toBe(field);
    expect(r.reason.params.actual.code).toBe(actual);
    expect(say(r.reason, 'en')).toMatch(
      new RegExp(`^the field ${field.replace(/[[\]().]/g, '\\$&')} should be `),
    );
    expect(say(r.reason, 'fr')).toMatch(/^le champ .* devrait être .*, c’est /);
  });

  test('one such file does not stop the class: the others are graded', () => {
    const bad = base();
    bad.student.email = 42;
    const r = gradeClass(
      engine,
      course(),
      [file('bad.json', bad), file('bob.json', studentSubmission(engine, course(), bob, {}))],
      null,
    );
    expect(r.rejected.map((x) => x.file)).toEqual(['bad.json']);
    expect(r.students.map((s) => s.studentId)).toEqual(['e002']);
  });
});

describe('attempts and dates that cannot be gamed', () => {
  const c = course();
  // l1/frame allows 2 attempts
  test('an exercise listed twice is one exercise: attempts merged, the limit holds', () => {
    const sub = studentSubmission(engine, c, alice, { 'l1/frame': ['wrong', 'wrong', 'right'] });
    const [ex] = sub.exercises;
    // the right answer moved into a second copy of the exercise, as if it had fresh attempts
    sub.exercises = [
      { ...ex, attempts: ex.attempts.slice(0, 2) },
      { ...ex, attempts: ex.attempts.slice(2) },
    ];
    const g = gradeSubmission(engine, c, sub, { now: NOW });
    expect(g.results[0]).toMatchObject({ earned: 0, attemptsGraded: 2, copies: 2 });
    const r = gradeClass(engine, c, [file('a.json', sub)], null, { now: NOW });
    expect(r.students[0].notes.map((n) => n.code)).toEqual(['note.merged']);
  });

  test('attempts are taken in time order, whatever their order in the file', () => {
    const sub = studentSubmission(engine, c, alice, { 'l1/frame': ['wrong', 'wrong', 'right'] });
    sub.exercises[0].attempts.reverse(); // the late right answer first in the file
    expect(gradeSubmission(engine, c, sub, { now: NOW }).results[0]).toMatchObject({
      earned: 0,
      attemptsGraded: 2,
    });
  });

  test('dates are compared as times, not as text (time zones)', () => {
    const a = studentSubmission(engine, c, alice, { 'l1/frame': 'right' }, '2026-12-01T09:00:00+01:00'); // 08:00Z
    const b = studentSubmission(engine, c, alice, { 'l1/frame': 'wrong' }, '2026-12-01T08:30:00Z');
    const r = gradeClass(engine, c, [file('a.json', a), file('b.json', b)], null, { now: NOW });
    expect(r.students[0].file).toBe('b.json'); // as text "09:00+01:00" > "08:30Z", yet it is earlier
  });

  test('an unreadable date keeps its place and is flagged; a future date is flagged', () => {
    const sub = studentSubmission(engine, c, alice, { 'l1/frame': ['wrong', 'right'], 'l2/order': 'right' });
    sub.exercises[0].attempts[0].at = 'last Tuesday';
    sub.exercises[1].attempts[0].at = '2027-06-01T00:00:00Z';
    const g = gradeSubmission(engine, c, sub, { now: NOW });
    expect(g.results[0]).toMatchObject({ earned: 2, undatedAttempts: 1, attemptsGraded: 2 });
    expect(g.results[2]).toMatchObject({ futureAttempts: 1 });
    const r = gradeClass(engine, c, [file('a.json', sub)], null, { now: NOW });
    expect(r.students[0].notes.map((n) => say(n, 'en'))).toEqual([
      'attempts without a readable date, kept in their place in the file: l1/frame',
      'dates in the future (after 2026-12-10T12:00:00.000Z): l2/order',
    ]);
  });

  test('after the solution was shown nothing scores, not even an undated attempt', () => {
    const sub = studentSubmission(engine, c, alice, { 'l1/frame': ['wrong', 'right'] });
    sub.exercises[0].solutionShownAt = '2026-12-01T09:00:30Z'; // between the two attempts
    expect(gradeSubmission(engine, c, sub, { now: NOW }).results[0]).toMatchObject({
      earned: 0,
      attemptsAfterSolution: 1,
    });
    delete sub.exercises[0].attempts[1].at;
    expect(gradeSubmission(engine, c, sub, { now: NOW }).results[0]).toMatchObject({
      earned: 0,
      attemptsAfterSolution: 1,
    });
  });

  test('the site records when the solution was shown, in the submission it exports', async () => {
    const { submittedExercises } = await import('../../web/exercises/submission-data.js');
    const state = {
      lessons: {
        l1: {
          answers: {
            frame: {
              studentId: 'e001',
              attempts: [{ at: 1000, fields: ['1'] }],
              solutionShownAt: Date.parse('2026-12-01T09:00:30Z'),
            },
          },
        },
      },
    };
    expect(submittedExercises(state, 'e001')[0].solutionShownAt).toBe('2026-12-01T09:00:30.000Z');
  });

  test('the tie rule: latest, then the higher total, then the file name that sorts last, in any order', () => {
    const g = (file, total, exportedAtTime) => ({ file, total, exportedAtTime });
    const a = g('a.json', 1, 5);
    const b = g('b.json', 2, 5);
    const c2 = g('c.json', 2, 5);
    expect(preferred(a, b, 'latest')).toBe(b);
    expect(preferred(b, a, 'latest')).toBe(b);
    expect(preferred(b, c2, 'latest')).toBe(c2);
    expect(preferred(c2, b, 'latest')).toBe(c2);
    expect(preferred(g('x', 0, 9), g('y', 4, 1), 'latest').file).toBe('x');
    expect(preferred(g('x', 0, 9), g('y', 4, 1), 'best').file).toBe('y');
    expect(preferred(g('x', 3, null), g('y', 0, 1), 'latest').file).toBe('y'); // an unreadable date is the oldest
  });
});

/** A grading worksheet as Moodle's assignment writes it (English interface). */
const WORKSHEET = [
  'Identifier,Full name,ID number,Email address,Status,Grade,Maximum Grade,Grade can be changed,Last modified (submission),Last modified (grade),Feedback comments',
  '"Participant 101","Alice Martin",e001,alice@example.org,"Submitted for grading",,20.00,Yes,"Tuesday, 1 December 2026, 10:00 AM",-,',
  '"Participant 102","Bob Durand",e002,bob@example.org,"Submitted for grading",,20.00,Yes,"Tuesday, 1 December 2026, 10:05 AM",-,',
  '"Participant 103","Chloé Petit",,chloe@example.org,"No submission",,20.00,Yes,-,-,',
  '"Participant 104","Dan Brown",e004,dan@example.org,"No submission",,20.00,Yes,-,-,',
].join('\r\n');

describe('identity you can trust', () => {
  const c = course();
  const zipped = (folder, name) => `submissions.zip!${folder}_assignsubmission_file_/${name}`;

  test('Moodle folder names are read: name and participant number', () => {
    expect(uploaderOf(zipped('Alice Martin_101', 'alice.json'))).toEqual({
      folder: 'Alice Martin_101_assignsubmission_file_',
      name: 'Alice Martin',
      participant: '101',
    });
    expect(uploaderOf('dl/Bob Durand_102_assignsubmission_file_bob.json')).toMatchObject({
      participant: '102',
    });
    expect(uploaderOf('plain/alice.json')).toBeNull();
  });

  test('a file claiming another student is not graded for them, and is listed', () => {
    const roster = parseRoster(WORKSHEET).students;
    const mine = studentSubmission(engine, c, alice, { 'l1/frame': 'right' }, '2026-12-01T10:00:00Z');
    // Bob hands in, later, a file in Alice's name that gets nothing right
    const spoof = studentSubmission(engine, c, alice, { 'l1/frame': 'wrong' }, '2026-12-02T10:00:00Z');
    const files = [
      file(zipped('Alice Martin_101', 'a.json'), mine),
      file(zipped('Bob Durand_102', 'b.json'), spoof),
    ];
    const r = gradeClass(engine, c, files, roster, { now: NOW });
    expect(r.students).toHaveLength(1);
    expect(r.students[0]).toMatchObject({ studentId: 'e001', total: 2 });
    expect(r.rejected).toHaveLength(1);
    expect(r.rejected[0].code).toBe('grade.spoofed');
    expect(say(r.rejected[0], 'en')).toBe(
      'uploaded by Bob Durand (e002) but in the name of "e001" (Alice Martin): not graded for "e001" (--allow-mismatch grades it anyway)',
    );
    expect(r.spoofed.map((s) => [s.uploader.name, s.claimed.name, s.allowed])).toEqual([
      ['Bob Durand', 'Alice Martin', false],
    ]);
    // Bob handed in nothing of his own that could be graded: his grade is left blank (not 0), and said why
    expect(gradebookCsv(c, r, roster).split('\r\n')).toContain('e002,Bob Durand,');
    expect(unmatchedCsv(c, r, { lang: 'en' })).toContain(
      'e002,Bob Durand,,unmatched.rejected-only,"uploaded files, none of which could be graded (see the rejected): grade left blank"',
    );
    // the explicit override grades it, and says so
    const allowed = gradeClass(engine, c, files, roster, { now: NOW, allowMismatch: true });
    expect(allowed.students[0]).toMatchObject({ file: files[1].name, total: 0 });
    expect(allowed.students[0].notes.map((n) => n.code)).toContain('note.mismatch-allowed');
  });

  test('with the participants export (no participant numbers), the uploader is found by full name', () => {
    const roster = parseRoster(
      'First name,Last name,ID number\r\nAlice,Martin,e001\r\nBob,Durand,e002\r\n',
    ).students;
    const spoof = studentSubmission(engine, c, alice, { 'l1/frame': 'wrong' });
    const r = gradeClass(engine, c, [file(zipped('Bob Durand_102', 'b.json'), spoof)], roster, { now: NOW });
    expect(r.rejected.map((x) => x.code)).toEqual(['grade.spoofed']);
    const stranger = gradeClass(engine, c, [file(zipped('Zoé Inconnue_999', 'z.json'), spoof)], roster, {
      now: NOW,
    });
    expect(stranger.students[0].notes.map((n) => n.code)).toEqual(['note.uploader-unknown']);
  });

  test('the identifier the course matches on is its setting: a roster of emails only', () => {
    const byEmail = course({ studentIdentifier: 'email' });
    const roster = parseRoster('Email address,Full name\r\nAlice@Example.org,Alice Martin\r\n', {
      identifier: 'email',
    });
    expect(roster.ok).toBe(true);
    const sub = studentSubmission(engine, byEmail, { id: 'alice@example.org' }, { 'l1/frame': 'right' });
    const r = gradeClass(engine, byEmail, [file('a.json', sub)], roster.students, { now: NOW });
    expect(r.students).toHaveLength(1);
    expect(gradebookCsv(byEmail, r, roster.students).split('\r\n')[0]).toBe(
      'Email address,Full name,Test total',
    );
    expect(parseRoster('Email address\r\nx@y.z\r\n')).toMatchObject({
      ok: false,
      reason: { code: 'roster.no-column' },
    });
    expect(() => course({ studentIdentifier: 'shoe size' })).toThrow(/studentIdentifier is one of/);
  });

  test('the same identifier on two roster rows is refused', () => {
    expect(say(parseRoster('ID number,Name\r\ne001,A\r\nE001,B\r\n').reason, 'en')).toBe(
      'row 3: "E001" is already on row 2',
    );
  });
});

/** What Moodle's gradebook CSV import (grade/import/csv/classes/load_data.php) would refuse in a file. */
function moodleImportProblems(csv, roster, identifier, max = 100) {
  const rows = Papa.parse(csv, { skipEmptyLines: true }).data;
  const [header, ...body] = rows;
  const problems = [];
  const idColumns = header.filter((h) => ['ID number', 'Email address', 'Username'].includes(h));
  if (idColumns.length !== 1) problems.push(`identifier columns: ${idColumns.join(', ')}`);
  const at = header.indexOf(idColumns[0]);
  const users = new Set(roster.map((s) => String(s[identifier]).toLowerCase()).filter(Boolean));
  for (const row of body) {
    const value = row[at]?.trim();
    if (!value) problems.push('a blank identifier (the grade would go to the row before)');
    else if (!users.has(value.toLowerCase())) problems.push(`unknown user ${value} (aborts the import)`);
    const grade = row.at(-1).trim();
    if (grade !== '' && grade !== '-' && !(Number(grade) >= 0)) problems.push(`bad grade ${grade}`);
    if (Number(grade) > max) problems.push(`grade ${grade} above the maximum ${max}`);
  }
  return problems;
}

/** What the assignment's "Upload grading worksheet" (assignfeedback_offline) needs and would skip. */
function worksheetProblems(csv) {
  const [header, ...body] = Papa.parse(csv, { skipEmptyLines: true }).data;
  const problems = [];
  for (const required of ['Identifier', 'Grade', 'Last modified (grade)'])
    if (!header.includes(required)) problems.push(`no ${required} column`);
  const col = (name) => header.indexOf(name);
  for (const row of body) {
    if (!/^Participant \d+$/.test(row[col('Identifier')]))
      problems.push(`bad identifier ${row[col('Identifier')]}`);
    const grade = row[col('Grade')];
    if (grade === '') continue; // skipped by Moodle: no value
    if (!(Number(grade) >= 0)) problems.push(`grade "${grade}" is not a number (Moodle reads it as 0)`);
    if (Number(grade) > Number(row[col('Maximum Grade')])) problems.push(`grade ${grade} out of range`);
  }
  return problems;
}

describe('the Moodle round trip and Canvas', () => {
  const c = course();
  let result;
  let roster;
  let worksheet;
  beforeAll(() => {
    const parsed = parseRoster(WORKSHEET);
    roster = parsed.students;
    worksheet = parsed.worksheet;
    const a = studentSubmission(engine, c, alice, { 'l1/frame': 'right', 'l2/order': 'right' }); // 3 of 4
    const b = studentSubmission(engine, c, bob, {
      'l1/frame': 'right',
      'l1/quat': 'right',
      'l2/order': 'right',
    });
    const chloe = studentSubmission(engine, c, { id: 'e003', name: 'Chloé' }, { 'l1/frame': 'right' });
    result = gradeClass(
      engine,
      c,
      [
        file('dl/Alice Martin_101_assignsubmission_file_/a.json', a),
        file('dl/Bob Durand_102_assignsubmission_file_/b.json', b),
        file('dl/Chloé Petit_103_assignsubmission_file_/c.json', chloe),
      ],
      roster,
      { now: NOW },
    );
  });

  test('the gradebook has only roster-matched rows, one identifier column, nothing Moodle would refuse', () => {
    const csv = gradebookCsv(c, result, roster, { scaleTo: 20 });
    expect(csv.split('\r\n')).toEqual([
      'ID number,Full name,Test total',
      'e001,Alice Martin,15',
      'e002,Bob Durand,20',
      'e004,Dan Brown,0',
      '',
    ]);
    expect(moodleImportProblems(csv, roster, 'idnumber', 20)).toEqual([]);
    // unscaled totals are out of 4; a file with a blank or unknown identifier would be refused by the check itself
    expect(moodleImportProblems('ID number,Full name,T\r\n,X,1\r\nzz,Y,2\r\n', roster, 'idnumber')).toEqual([
      'a blank identifier (the grade would go to the row before)',
      'unknown user zz (aborts the import)',
    ]);
  });

  test('unmatched students go to their own file, with the reason', () => {
    const rows = Papa.parse(unmatchedCsv(c, result, { lang: 'en' }), { skipEmptyLines: true }).data;
    expect(rows).toEqual([
      ['Identifier', 'Name', 'File', 'Code', 'Reason'],
      [
        '',
        'Chloé Petit',
        '',
        'unmatched.no-identifier',
        'on the roster without a ID number: no import row can name them',
      ],
      [
        'e003',
        '',
        'dl/Chloé Petit_103_assignsubmission_file_/c.json',
        'grade.not-on-roster',
        'student "e003" is not on the roster (ID number)',
      ],
    ]);
  });

  test('the grading worksheet comes back filled in, as its upload accepts it', () => {
    const csv = worksheetCsv(c, result, worksheet, { lang: 'en' });
    expect(worksheetProblems(csv)).toEqual([]);
    const [header, ...rows] = Papa.parse(csv, { skipEmptyLines: true }).data;
    expect(header).toEqual(worksheet.fields);
    const by = Object.fromEntries(rows.map((r) => [r[0], r]));
    const col = (name) => header.indexOf(name);
    expect(by['Participant 101'][col('Grade')]).toBe('15'); // 3/4 scaled to the row's Maximum Grade, 20
    expect(by['Participant 101'][col('Feedback comments')]).toBe(
      'Exercises missed (points earned/points): l1/quat (0/1)',
    );
    expect(by['Participant 102'][col('Feedback comments')]).toBe('Every exercise earned all its points.');
    expect(by['Participant 104'][col('Grade')]).toBe('0');
    expect(by['Participant 103'][col('Grade')]).toBe(''); // her file is not hers to grade: skipped, not zeroed
    expect(by['Participant 101'][col('Last modified (grade)')]).toBe('-');
    expect(by['Participant 101'][col('Last modified (submission)')]).toBe(
      'Tuesday, 1 December 2026, 10:00 AM',
    );
    // --scale-to wins over the worksheet's maximum; French feedback on request
    const fr = Papa.parse(worksheetCsv(c, result, worksheet, { scaleTo: 10, lang: 'fr' }), {
      skipEmptyLines: true,
    }).data;
    expect(fr[1][col('Grade')]).toBe('7.5');
    expect(fr[1][col('Feedback comments')]).toBe(
      'Exercices manqués (points obtenus/points)\u202f: l1/quat (0/1)',
    );
  });

  test('Canvas’s gradebook import: Student, ID, SIS User ID, SIS Login ID, Section, the assignment, Points Possible', () => {
    const rows = Papa.parse(canvasCsv(c, result, roster, { scaleTo: 20 }), { skipEmptyLines: true }).data;
    expect(rows).toEqual([
      ['Student', 'ID', 'SIS User ID', 'SIS Login ID', 'Section', 'Test total'],
      ['Points Possible', '', '', '', '', '20'],
      ['Alice Martin', '', 'e001', 'alice@example.org', '', '15'],
      ['Bob Durand', '', 'e002', 'bob@example.org', '', '20'],
      ['Dan Brown', '', 'e004', 'dan@example.org', '', '0'],
    ]);
  });
});

describe('the messages', () => {
  test('every reason has French and English words with the same placeholders', () => {
    const placeholders = (s) => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
    for (const [key, words] of Object.entries(STRINGS)) {
      expect(key).toMatch(/^grader\./);
      expect(words.fr, key).not.toBe('');
      expect(words.en, key).not.toBe('');
      expect(placeholders(words.fr), key).toEqual(placeholders(words.en));
    }
  });
});
