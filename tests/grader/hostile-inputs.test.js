// Hostile inputs on disk and on the command line (issue 21, §4): symbolic links never followed out of the inputs
// and never in a loop, hidden and special files each get a line, a file cannot rewrite the terminal, the exit codes,
// --help, --version, the progress bar only on a terminal, French or English, and a fresh clone told what to run.
import { spawnSync } from 'node:child_process';
import {
  copyFileSync,
  mkdirSync,
  mkdtempSync,
  readFileSync,
  rmSync,
  symlinkSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, test, vi } from 'vitest';
import { collectInputs } from '../../bin/collect-inputs.js';
import { main } from '../../bin/grade-main.js';
import { engine as loadEngine } from '../core/load.js';
import { CONFIG, LESSONS, course, studentSubmission } from './fixtures.js';

// These spawn the command line or inflate megabytes: room for a loaded 2-core machine.
vi.setConfig({ testTimeout: 120_000, hookTimeout: 120_000 });

const bin = fileURLToPath(new URL('../../bin/grade-submissions.js', import.meta.url));
const packageInfo = JSON.parse(readFileSync(new URL('../../package.json', import.meta.url), 'utf8'));
let dir;
let engine;
let alice;

const write = (path, content) => {
  mkdirSync(join(path, '..'), { recursive: true });
  writeFileSync(path, content);
};
const codes = (result) =>
  Object.fromEntries(result.rejected.map((r) => [r.file.slice(dir.length + 1), r.code]));

beforeAll(async () => {
  engine = await loadEngine();
  dir = mkdtempSync(join(tmpdir(), 'grader-hostile-'));
  write(join(dir, 'course.json'), JSON.stringify(CONFIG));
  for (const [id, lesson] of Object.entries(LESSONS))
    write(join(dir, 'lessons', id, 'lesson.json'), JSON.stringify(lesson));
  alice = studentSubmission(engine, course(), { id: 'e001', name: 'Alice Martin' }, { 'l1/frame': 'right' });
});
afterAll(() => rmSync(dir, { recursive: true, force: true }));

function run(args, env = {}) {
  return spawnSync(
    process.execPath,
    [bin, '--course', join(dir, 'course.json'), '--lessons', join(dir, 'lessons'), ...args],
    { encoding: 'utf8', env: { PATH: process.env.PATH, LANG: 'C.UTF-8', ...env } },
  );
}

describe('symbolic links and odd files on disk', () => {
  test('a link inside the inputs is read once; out of them, or back in a loop, it is not followed', () => {
    const subs = join(dir, 'links');
    write(join(subs, 'alice.json'), JSON.stringify(alice));
    write(join(dir, 'outside', 'secret.json'), JSON.stringify(alice));
    symlinkSync(join(subs, 'alice.json'), join(subs, 'again.json'));
    symlinkSync(join(dir, 'outside', 'secret.json'), join(subs, 'out.json'));
    symlinkSync(subs, join(subs, 'loop'));
    symlinkSync(join(dir, 'nowhere.json'), join(subs, 'dangling.json'));
    write(join(subs, '.DS_Store'), 'x');
    spawnSync('mkfifo', [join(subs, 'pipe.json')]);
    const r = collectInputs([subs]);
    expect(r.files.map((f) => f.name.slice(dir.length + 1))).toEqual(['links/alice.json']);
    expect(codes(r)).toEqual({
      'links/.DS_Store': 'input.hidden',
      'links/again.json': 'input.symlink-seen',
      'links/dangling.json': 'input.unreadable',
      'links/loop': 'input.symlink-seen',
      'links/out.json': 'input.symlink-outside',
      'links/pipe.json': 'input.special',
    });
  });

  test('an oversized file is refused from its size, never read', () => {
    const big = join(dir, 'big', 'huge.json');
    write(big, Buffer.alloc(6 * 1024 * 1024, 32));
    expect(collectInputs([big]).rejected[0]).toMatchObject({
      code: 'input.too-large',
      params: { size: 6 * 1024 * 1024 },
    });
  });
});

describe('the command line', () => {
  test('exit 0 when something is graded, 1 when nothing could be or an input is missing, 2 for usage', () => {
    const good = join(dir, 'exit', 'alice.json');
    write(good, JSON.stringify(alice));
    write(join(dir, 'exit', 'bad.json'), '{');
    const out = join(dir, 'exit-out');
    expect(run(['--out', out, good]).status).toBe(0);
    expect(run(['--out', out, join(dir, 'exit', 'bad.json')]).status).toBe(1);
    const missing = run(['--out', out, good, join(dir, 'no-such.zip')]);
    expect(missing.status).toBe(1);
    expect(missing.stdout).toMatch(/no-such\.zip: no such file or folder/);
    expect(run(['--out', out]).status).toBe(2);
    expect(run(['--bogus', good]).status).toBe(2);
    expect(run(['--scale-to', 'twenty', good]).stderr).toMatch(
      /--scale-to takes a positive number of points, not "twenty"/,
    );
    expect(run(['--lang', 'de', good]).status).toBe(2);
  });

  test('--help has an example in either language; --version says the version', () => {
    const help = run(['--help']);
    expect(help.status).toBe(0);
    expect(help.stdout).toMatch(
      /Example[^\n]*\n {2}npm run grade -- --roster grading-worksheet\.csv --scale-to 20/,
    );
    expect(run(['--help', '--lang', 'fr']).stdout).toMatch(/Exemple[^\n]*\n {2}npm run grade -- --roster/);
    expect(run(['--help'], { LANG: 'fr_FR.UTF-8' }).stdout).toMatch(/Recorrige les fichiers de remise/);
    expect(run(['--version']).stdout).toBe(`grade-submissions ${packageInfo.version}\n`);
  });

  test('ids, names, course ids and file names are printed with their control characters escaped', () => {
    const evil = studentSubmission(
      engine,
      course(),
      { id: 'e\u001b[2J\u001b[H666', name: 'Mallory\u001b]0;pwned\u0007' },
      { 'l1/frame': ['right'] },
    );
    evil.exercises.push({ ...evil.exercises[0] }); // listed twice: a note names the student
    const other = { ...alice, courseId: 'x\u001b[31mred\u202e' };
    write(join(dir, 'ctl', 'evil.json'), JSON.stringify(evil));
    write(join(dir, 'ctl', 'other\u001b[1mcourse.json'), JSON.stringify(other));
    const r = run(['--out', join(dir, 'ctl-out'), join(dir, 'ctl')]);
    // eslint-disable-next-line no-control-regex -- no raw control character reaches the terminal
    expect(r.stdout).not.toMatch(/[\u0000-\u0009\u000b-\u001f\u007f-\u009f\u202e]/u);
    expect(r.stdout).toContain('e\\u001b[2J\\u001b[H666');
    expect(r.stdout).toContain(
      'other\\u001b[1mcourse.json: for course "x\\u001b[31mred\\u202e", not "test-course"',
    );
  });

  test('the progress bar shows only on a terminal', async () => {
    const many = join(dir, 'many');
    for (let i = 0; i < 25; i++)
      write(join(many, `s${String(i).padStart(2, '0')}.json`), JSON.stringify(alice));
    const piped = run(['--out', join(dir, 'many-out'), many]);
    expect(piped.status).toBe(0);
    expect(piped.stderr).toBe('');
    const sink = (isTTY) => {
      const chunks = [];
      return { isTTY, chunks, write: (s) => chunks.push(s) };
    };
    const args = [
      '--course',
      join(dir, 'course.json'),
      '--lessons',
      join(dir, 'lessons'),
      '--out',
      join(dir, 'many-tty'),
      many,
    ];
    const tty = sink(true);
    expect(await main(args, { LANG: 'C' }, { stdout: sink(false), stderr: tty })).toBe(0);
    expect(tty.chunks.join('')).toMatch(/\r\[#{30}\] 100% \(25\/25\)\n$/);
    const quiet = sink(true);
    await main(['--quiet', ...args], { LANG: 'C' }, { stdout: sink(false), stderr: quiet });
    expect(quiet.chunks).toEqual([]);
  });

  test('every reason in French when asked, with French typography', () => {
    write(join(dir, 'fr', 'bad.json'), '');
    const r = run(['--lang', 'fr', '--out', join(dir, 'fr-out'), join(dir, 'fr')]);
    expect(r.stdout).toContain('Rejetés (non notés)\u202f: 1');
    expect(r.stdout).toMatch(/bad\.json: fichier vide/);
    expect(r.stdout).toContain('Rien n’a pu être noté.');
  });
});

describe('a fresh clone', () => {
  test('without the engine built, or without the npm packages, one line says what to run', () => {
    const clone = mkdtempSync(join(tmpdir(), 'grader-clone-'));
    try {
      mkdirSync(join(clone, 'bin'));
      copyFileSync(bin, join(clone, 'bin', 'grade-submissions.js'));
      writeFileSync(join(clone, 'package.json'), '{"type": "module"}');
      const bare = spawnSync(process.execPath, [join(clone, 'bin', 'grade-submissions.js'), 'x.zip'], {
        encoding: 'utf8',
        env: { PATH: process.env.PATH, LANG: 'C' },
      });
      expect(bare.status).toBe(1);
      expect(bare.stderr.trim().split('\n')).toHaveLength(1);
      expect(bare.stderr).toMatch(/node_modules \(the npm packages\) is missing: run "npm ci" in /);
      symlinkSync(fileURLToPath(new URL('../../node_modules', import.meta.url)), join(clone, 'node_modules'));
      const noEngine = spawnSync(process.execPath, [join(clone, 'bin', 'grade-submissions.js'), 'x.zip'], {
        encoding: 'utf8',
        env: { PATH: process.env.PATH, LANG: 'fr_FR.UTF-8' },
      });
      expect(noEngine.status).toBe(1);
      expect(noEngine.stderr.trim().split('\n')).toHaveLength(1);
      expect(noEngine.stderr).toMatch(
        /exercise-engine\.wasm \(le moteur d’exercices\) manque : lancez « npm run build:wasm »/,
      );
    } finally {
      rmSync(clone, { recursive: true, force: true });
    }
  });
});
