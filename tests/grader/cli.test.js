// The grader's command line on a corpus of good and bad files, as an instructor would run it: each
// bad file gets one line saying which file and why, every good file is still graded, and the
// outputs are what Moodle and a spreadsheet expect.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { zipSync, strToU8 } from 'fflate';
import { afterAll, beforeAll, describe, expect, test, vi } from 'vitest';
import { engine as loadEngine } from '../core/load.js';
import { CONFIG, LESSONS, course, studentSubmission } from './fixtures.js';

// These spawn the command line or inflate megabytes: room for a loaded 2-core machine.
vi.setConfig({ testTimeout: 120_000, hookTimeout: 120_000 });

const bin = fileURLToPath(new URL('../../bin/grade-submissions.js', import.meta.url));
let dir;
let engine;

function write(path, content) {
  mkdirSync(join(path, '..'), { recursive: true });
  writeFileSync(path, content);
}

beforeAll(async () => {
  engine = await loadEngine();
  dir = mkdtempSync(join(tmpdir(), 'grader-'));
  // The course and its lessons, as files.
  write(join(dir, 'course.json'), JSON.stringify(CONFIG));
  for (const [id, lesson] of Object.entries(LESSONS))
    write(join(dir, 'lessons', id, 'lesson.json'), JSON.stringify(lesson));
  const c = course();
  const alice = studentSubmission(
    engine,
    c,
    { id: 'e001', name: 'Alice Martin' },
    { 'l1/frame': 'right', 'l2/order': 'right' },
  );
  const bob = studentSubmission(
    engine,
    c,
    { id: 'e002', name: '=HYPERLINK("http://x")' },
    { 'l1/frame': ['transposed', 'right'] },
  );
  const dan = studentSubmission(engine, c, { id: 'e004', name: 'Dan' }, { 'l1/quat': 'right' });
  const subs = join(dir, 'subs');
  write(join(subs, 'alice.json'), JSON.stringify(alice));
  write(join(subs, 'malformed.json'), '{"format": "mouvements-3d/submission", ');
  write(join(subs, 'wrong-types.json'), JSON.stringify({ ...alice, student: { id: 42 } }));
  write(
    join(subs, 'nan-strings.json'),
    JSON.stringify({
      ...alice,
      student: { id: 'e003', name: 'Chloé' },
      exercises: [
        {
          lessonId: 'l1',
          exerciseId: 'frame',
          attempts: [
            { submission: { fields: Array(9).fill('NaN') } },
            { submission: { fields: Array(9).fill('Infinity') } },
          ],
        },
      ],
    }),
  );
  write(join(subs, 'huge.json'), `{"pad": "${'x'.repeat(6 * 1024 * 1024)}"}`);
  let deep = '1';
  for (let i = 0; i < 60; i++) deep = `[${deep}]`;
  write(join(subs, 'deep.json'), `{"format": "mouvements-3d/submission", "deep": ${deep}}`);
  write(
    join(subs, 'proto.json'),
    JSON.stringify(alice).replace('{"format"', '{"__proto__": {"polluted": true}, "format"'),
  );
  write(join(subs, 'notes.txt'), 'not a submission');
  mkdirSync(join(subs, 'empty-folder'), { recursive: true });
  // The LMS's "download all": folders per student, and a hostile entry name.
  write(
    join(dir, 'moodle.zip'),
    zipSync({
      'Bob Durand_123_assignsubmission_file/': new Uint8Array(0),
      'Bob Durand_123_assignsubmission_file/submission.json': strToU8(JSON.stringify(bob)),
      'Dan_124_assignsubmission_file/nested/dan.json': strToU8(JSON.stringify(dan)),
      '../../evil.json': strToU8(JSON.stringify(alice)),
    }),
  );
  write(join(dir, 'broken.zip'), 'PK this is not a zip');
  // The roster as a French LMS exports it: BOM, semicolons.
  write(
    join(dir, 'roster.csv'),
    '\uFEFFNuméro d’identification;Nom complet;Adresse de courriel\r\ne001;Alice Martin;alice@example.org\r\ne002;Bob Durand;bob@example.org\r\ne003;Chloé Petit;chloe@example.org\r\ne004;Dan Brown;dan@example.org\r\ne005;Eve Noir;eve@example.org\r\n',
  );
  write(join(dir, 'bad-roster.csv'), 'Prénom,Groupe\r\nAlice,A\r\n');
});

afterAll(() => rmSync(dir, { recursive: true, force: true }));

function run(...args) {
  return spawnSync(
    process.execPath,
    [bin, '--course', join(dir, 'course.json'), '--lessons', join(dir, 'lessons'), '--quiet', ...args],
    {
      encoding: 'utf8',
    },
  );
}

describe('grade-submissions', () => {
  test('grades the good files and names every bad one with its reason', () => {
    const out = join(dir, 'out');
    const r = run(
      '--roster',
      join(dir, 'roster.csv'),
      '--out',
      out,
      join(dir, 'subs'),
      join(dir, 'moodle.zip'),
      join(dir, 'broken.zip'),
    );
    expect(r.status, r.stderr).toBe(0);
    const lines = r.stdout.split('\n');
    const reasonOf = (name) => lines.find((l) => l.includes(name) && l.includes(': '));
    expect(reasonOf('malformed.json')).toMatch(/not valid JSON/);
    expect(reasonOf('wrong-types.json')).toMatch(
      /the field student\.id should be text \(1 to 200 characters\), it is a number/,
    );
    expect(reasonOf('huge.json')).toMatch(/too large/);
    expect(reasonOf('deep.json')).toMatch(/nested deeper than/);
    expect(reasonOf('proto.json')).toMatch(/forbidden key "__proto__"/);
    expect(reasonOf('notes.txt')).toMatch(/not a \.json or \.zip file/);
    expect(reasonOf('empty-folder')).toMatch(/empty folder/);
    expect(reasonOf('evil.json')).toMatch(/unsafe path/);
    expect(reasonOf('broken.zip')).toMatch(/not a readable zip/);
    expect(r.stdout).toMatch(/Rejected \(not graded\): 9/);
    expect(r.stdout).toMatch(/Graded: 4 student\(s\)/);
    expect(r.stdout).toMatch(/without a submission \(graded 0\): 1\n {2}e005 Eve Noir/);

    const gradebook = readFileSync(join(out, 'gradebook.csv'), 'utf8').split('\r\n');
    expect(gradebook[0]).toBe('ID number,Full name,Test total');
    expect(gradebook).toContain('e001,Alice Martin,3'); // 2 + 1
    expect(gradebook).toContain('e002,Bob Durand,2'); // the roster's name, not the file's
    expect(gradebook).toContain('e003,Chloé Petit,0'); // NaN / Infinity typed: invalid, not counted
    expect(gradebook).toContain('e004,Dan Brown,1');
    expect(gradebook).toContain('e005,Eve Noir,0');
    const details = readFileSync(join(out, 'details.csv'), 'utf8');
    // A name that a spreadsheet would run as a formula is neutralised.
    expect(details).toContain(`"'=HYPERLINK(""http://x"")"`);
    expect(details).toMatch(/e002,.*,l1\/frame,2,2,2,yes,transposed,/);
    const json = JSON.parse(readFileSync(join(out, 'details.json'), 'utf8'));
    expect(json.students.map((s) => s.studentId)).toEqual(['e001', 'e002', 'e003', 'e004']);
    expect(json.rejected).toHaveLength(9);
  });

  test('a roster without an id or email column is refused with a clear message', () => {
    const r = run(
      '--roster',
      join(dir, 'bad-roster.csv'),
      '--out',
      join(dir, 'out2'),
      join(dir, 'subs', 'alice.json'),
    );
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/no ID number column \(columns found: prénom, groupe\)/);
  });

  test('no input, a missing course file, or an unknown option: usage errors, not crashes', () => {
    expect(run().stderr).toMatch(/no submissions given/);
    const missing = spawnSync(process.execPath, [bin, '--course', join(dir, 'nope.json'), 'x.json'], {
      encoding: 'utf8',
    });
    expect(missing.status).toBe(2);
    expect(missing.stderr).toMatch(/cannot read the course configuration/);
    expect(run('--frobnicate').stderr).toMatch(/Unknown option/);
  });

  test('--help', () => {
    expect(execFileSync(process.execPath, [bin, '--help'], { encoding: 'utf8' })).toMatch(/--roster FILE/);
  });
});
