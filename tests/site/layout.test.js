import { describe, expect, it } from 'vitest';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

/**
 * "A lesson is one folder": nothing outside lessons/ (and the tests) may know a lesson by its id or its number, so that
 * adding, removing or reordering a lesson never touches shared code (docs/adding-a-lesson.md).
 */
const root = fileURLToPath(new URL('../../', import.meta.url));
const manifest = JSON.parse(readFileSync(join(root, 'lessons/manifest.json'), 'utf8'));
const lessonIds = manifest.lessons.map((lesson) => lesson.id);
/** lesson ids that are also names the core gives to things: 'slerp' is one of its interpolation methods */
const MATHS_NAMES = new Set(['slerp']);
const SOURCE = /\.(js|mjs|ts|css|html|cpp|hpp|h|sh|json|txt|cmake)$/;

function* sourceFiles(dir) {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (name === 'gen' || name === 'node_modules') continue; // build output
    if (statSync(path).isDirectory()) yield* sourceFiles(path);
    else if (SOURCE.test(name) || name === 'CMakeLists.txt') yield path;
  }
}
const files = ['web', 'wasm', 'bin', 'scripts'].flatMap((dir) => [...sourceFiles(join(root, dir))]);

describe('a lesson is one folder', () => {
  it('finds the source files it checks', () => {
    expect(files.length).toBeGreaterThan(50);
  });

  it('no source file is named after a lesson number', () => {
    const named = files
      .map((f) => relative(root, f))
      .filter((f) => /lesson[-_ ]?\d|(^|[/._-])l\d+[._-]/i.test(f));
    expect(named).toEqual([]);
  });

  it.each(lessonIds)('no source file names the lesson id %s (as a string or a path)', (id) => {
    // A quoted string, a path segment or a URL parameter. A lesson id that is also the name of a thing of the maths
    // is only looked for as a path or a URL parameter.
    const quoted = MATHS_NAMES.has(id) ? [] : [`(['"\`])${id}\\1`];
    const pattern = new RegExp([...quoted, `/${id}/`, `[?&]id=${id}\\b`].join('|'));
    const naming = files.filter((f) => pattern.test(readFileSync(f, 'utf8'))).map((f) => relative(root, f));
    expect(naming).toEqual([]);
  });

  it('no interface string key is numbered after a lesson (l1.*, lesson2.*)', () => {
    const keyed = files
      .filter((f) => f.endsWith('.js'))
      .filter((f) => /(['"`])(l|lesson)\d+\.[a-z]/i.test(readFileSync(f, 'utf8')))
      .map((f) => relative(root, f));
    expect(keyed).toEqual([]);
  });
});
