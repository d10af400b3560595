// The grading page and the command line give identical outputs on the same inputs (issue 21, §5–6): the page's run
// (web/grader/grade-run.js, fflate's inflater) and the command line (node's zlib) on one Moodle-style zip, with a
// spoofed file, a damaged entry and a bad file in it.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { strToU8, zipSync } from 'fflate';
import { afterAll, beforeAll, describe, expect, test, vi } from 'vitest';
import { gradeRun } from '../../web/grader/grade-run.js';
import { engine as loadEngine } from '../core/load.js';
import { CONFIG, LESSONS, course, studentSubmission } from './fixtures.js';

// These spawn the command line or inflate megabytes: room for a loaded 2-core machine.
vi.setConfig({ testTimeout: 120_000, hookTimeout: 120_000 });

const bin = fileURLToPath(new URL('../../bin/grade-submissions.js', import.meta.url));
const WORKSHEET = [
  'Identifier,Full name,ID number,Email address,Status,Grade,Maximum Grade,Grade can be changed,Last modified (submission),Last modified (grade),Feedback comments',
  '"Participant 101","Alice Martin",e001,alice@example.org,Submitted,,20.00,Yes,-,-,',
  '"Participant 102","Bob Durand",e002,bob@example.org,Submitted,,20.00,Yes,-,-,',
  '"Participant 103","=cmd|calc",e003,x@example.org,No submission,,20.00,Yes,-,-,',
].join('\r\n');

let dir;
let engine;
let zip;
beforeAll(async () => {
  engine = await loadEngine();
  const c = course();
  const alice = studentSubmission(
    engine,
    c,
    { id: 'e001', name: 'Alice' },
    { 'l1/frame': 'right', 'l2/order': 'right' },
  );
  const bob = studentSubmission(engine, c, { id: 'e002', name: 'Bob' }, { 'l1/quat': ['wrong', 'right'] });
  const spoof = studentSubmission(engine, c, { id: 'e001', name: 'Alice' }, {}, '2026-12-05T00:00:00Z');
  zip = zipSync({
    'Alice Martin_101_assignsubmission_file_/mouvements.json': strToU8(JSON.stringify(alice)),
    'Bob Durand_102_assignsubmission_file_/mine.json': strToU8(JSON.stringify(bob)),
    'Bob Durand_102_assignsubmission_file_/hers.json': strToU8(JSON.stringify(spoof)),
    'Bob Durand_102_assignsubmission_file_/notes.txt': strToU8('hello'),
    'Bob Durand_102_assignsubmission_file_/broken.json': strToU8('{"format":'),
  });
  dir = mkdtempSync(join(tmpdir(), 'grader-parity-'));
  writeFileSync(join(dir, 'submissions.zip'), zip);
  writeFileSync(join(dir, 'worksheet.csv'), WORKSHEET);
  writeFileSync(join(dir, 'course.json'), JSON.stringify(CONFIG));
  for (const [id, lesson] of Object.entries(LESSONS)) {
    mkdirSync(join(dir, 'lessons', id), { recursive: true });
    writeFileSync(join(dir, 'lessons', id, 'lesson.json'), JSON.stringify(lesson));
  }
});
afterAll(() => rmSync(dir, { recursive: true, force: true }));

const withoutTime = (json) => ({ ...JSON.parse(json), generatedAt: 'x' });

describe('the page and the command line', () => {
  test.each(['en', 'fr'])('write the same files and say the same lines (%s)', async (lang) => {
    const out = join(dir, `out-${lang}`);
    const cli = spawnSync(
      process.execPath,
      [
        bin,
        '--course',
        'course.json',
        '--lessons',
        'lessons',
        '--roster',
        'worksheet.csv',
        '--scale-to',
        '20',
        '--lang',
        lang,
        '--out',
        out,
        'submissions.zip',
      ],
      { cwd: dir, encoding: 'utf8' },
    );
    expect(cli.status, cli.stderr).toBe(0);
    const page = await gradeRun({
      engine,
      config: CONFIG,
      lessons: LESSONS,
      files: [{ name: 'submissions.zip', bytes: zip }],
      rosterText: WORKSHEET,
      scaleTo: 20,
      lang,
      pause: () => Promise.resolve(),
      every: 1,
    });
    expect(page.ok).toBe(true);
    expect(Object.keys(page.files)).toEqual([
      'gradebook.csv',
      'unmatched.csv',
      'canvas-gradebook.csv',
      'grading-worksheet.csv',
      'details.csv',
      'details.json',
    ]);
    for (const [name, text] of Object.entries(page.files)) {
      const written = readFileSync(join(out, name), 'utf8');
      if (name === 'details.json') expect(withoutTime(text), name).toEqual(withoutTime(written));
      else expect(text, name).toBe(written);
    }
    // the command line prints the page's lines, with where it wrote the files
    const printed = cli.stdout.trimEnd().split('\n');
    expect(printed.filter((l) => !l.startsWith(lang === 'fr' ? 'Écrit dans' : 'Wrote in'))).toEqual(
      page.lines,
    );
    // what the class holds: Alice graded, Bob's file in her name refused, the bad files named
    expect(page.result.students.map((s) => s.studentId)).toEqual(['e001', 'e002']);
    expect(page.result.rejected.map((r) => r.code).sort()).toEqual([
      'grade.spoofed',
      'input.not-json',
      'json.invalid',
    ]);
    expect(page.files['gradebook.csv']).toContain('e001,Alice Martin,15');
    // a roster name a spreadsheet would run stays text in the worksheet
    expect(page.files['grading-worksheet.csv']).toContain(",'=cmd|calc,");
  });

  test('the page reports progress as it goes, and a bad roster with its reason', async () => {
    const seen = [];
    await gradeRun({
      engine,
      config: CONFIG,
      lessons: LESSONS,
      files: [{ name: 'submissions.zip', bytes: zip }],
      lang: 'en',
      onProgress: (done, total) => seen.push(`${done}/${total}`),
      pause: () => Promise.resolve(),
      every: 1,
    });
    expect(seen).toEqual(['1/4', '2/4', '3/4', '4/4']); // the four .json entries
    const bad = await gradeRun({
      engine,
      config: CONFIG,
      lessons: LESSONS,
      files: [],
      rosterText: 'Prénom\r\nA\r\n',
      lang: 'en',
    });
    expect(bad).toMatchObject({ ok: false, reason: { code: 'roster.no-column' } });
  });
});
