// Every code the core can return has its words in French and English (lessons/misconceptions.json), and
// web/exercises/feedback.js attaches them. The codes are collected twice: read from the kinds' and the engine's
// sources, and returned by grading constructed mistakes over many variants (so a code added in C++ without words
// fails here).
import { beforeAll, describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { engine as loadEngine } from '../core/load.js';
import table from '../../lessons/misconceptions.json';
import { attachFeedback, knownCodes, verdictOf, wordsFor } from '../../web/exercises/feedback.js';
import { renderInline } from '../../web/content/markdown.js';
import { isReaderRefusal, refusalText } from '../../web/controls/number-reader/refusals.js';

const lessonExercise = (lessonId, id) =>
  JSON.parse(
    read(fileURLToPath(new URL(`../../lessons/${lessonId}/lesson.json`, import.meta.url))),
  ).exercises.find((e) => e.id === id);
const exerciseSrc = fileURLToPath(new URL('../../wasm/src/exercise/', import.meta.url));
const read = (path) => readFileSync(path, 'utf8');

/** Misconception codes written in the kinds: `{false, "code"}`, `misconception = "code"`, `{"code", wrongValue}`. */
function codesInKinds() {
  const codes = new Set();
  const kindDirs = readdirSync(`${exerciseSrc}kinds`, { withFileTypes: true }).filter((d) => d.isDirectory());
  for (const { name } of kindDirs) {
    const text = read(`${exerciseSrc}kinds/${name}/kind.cpp`);
    for (const m of text.matchAll(/\{\s*false,\s*"([a-z-]+)"\s*\}/g)) codes.add(m[1]);
    for (const m of text.matchAll(/misconception\s*=\s*"([a-z-]+)"/g)) codes.add(m[1]);
    // a (code, wrong value) pair of judgeAgainst or of a candidate list: the value is an expression, not a string
    for (const m of text.matchAll(
      /\{\s*"([a-z][a-z-]*)",\s*(?!")(?:glm::|m\[|image\(|row\(|wrong\b|R\b|quat\()/g,
    ))
      codes.add(m[1]);
  }
  return codes;
}

/** Invalid-input codes of the engine, of the number reader it reads every box with, and the facade's `malformed`. */
function invalidCodes() {
  const codes = new Set();
  const engine = read(`${exerciseSrc}engine.cpp`);
  for (const m of engine.matchAll(/invalid\(\s*"([a-z-]+)"/g)) codes.add(m[1]);
  for (const m of engine.matchAll(/\?\s*"([a-z-]+)"\s*:\s*"([a-z-]+)"/g)) codes.add(m[1]).add(m[2]);
  const reader = read(fileURLToPath(new URL('../../wasm/src/number_reader.cpp', import.meta.url)));
  for (const m of reader.matchAll(/case ReadingError::\w+:\s*return\s+"([a-z-]+)";/g)) codes.add(m[1]);
  const facade = read(fileURLToPath(new URL('../../web/core/exercise-engine.js', import.meta.url)));
  for (const m of facade.matchAll(/code:\s*'([a-z-]+)'/g)) codes.add(m[1]);
  return codes;
}

const bilingual = (entry) =>
  typeof entry?.fr === 'string' &&
  entry.fr.trim().length > 20 &&
  typeof entry?.en === 'string' &&
  entry.en.trim().length > 20;

describe('lessons/misconceptions.json', () => {
  it('words every misconception code the kinds can return, in both languages', () => {
    const codes = codesInKinds();
    // the source scan must see the codes we know of, or it is not reading the kinds any more
    for (const known of [
      'transposed',
      'half-angle',
      'unnormalized',
      'sum-difference',
      'wrong-frame-direction',
    ])
      expect(codes, known).toContain(known);
    for (const code of codes) expect(bilingual(table.misconceptions[code]), code).toBe(true);
  });

  it('words every invalid-input code, in both languages', () => {
    const codes = invalidCodes();
    expect([...codes].sort()).toEqual(
      expect.arrayContaining([
        'empty',
        'malformed',
        'not-a-number',
        'not-a-permutation',
        'not-finite',
        'two-numbers',
        'thousands-separator',
        'unknown-choice',
        'wrong-count',
      ]),
    );
    for (const code of codes) {
      // the engine's own codes in lessons/misconceptions.json, the reader's in its table (refusals.js)
      const entry = isReaderRefusal(code) && code !== 'empty' ? refusalText({ code }) : table.invalid[code];
      expect(entry && entry.fr.length > 0 && entry.en.length > 0, code).toBe(true);
    }
  });

  it('typesets its formulas (the panel renders the words as inline Markdown with KaTeX)', () => {
    for (const section of ['misconceptions', 'invalid'])
      for (const [code, entry] of Object.entries(table[section]))
        for (const words of [entry, entry.noField].filter(Boolean))
          for (const lang of ['fr', 'en']) {
            expect((words[lang].match(/\$/g) ?? []).length % 2, `${code}.${lang}: unbalanced $`).toBe(0);
            expect(renderInline(words[lang], lang), `${code}.${lang}`).not.toMatch(/katex-error/);
          }
  });

  it('has the documented codes too, and only well-formed entries', () => {
    for (const code of ['reversed-order', 'intrinsic-extrinsic', 'scalar-last', 'conjugate'])
      expect(bilingual(table.misconceptions[code]), code).toBe(true);
    for (const section of ['misconceptions', 'invalid'])
      for (const [code, entry] of Object.entries(table[section])) {
        // no per-kind wording here: an exercise words a code its own way in its lesson.json ("feedback")
        expect(
          Object.keys(entry).filter((k) => !['fr', 'en', 'noField'].includes(k)),
          code,
        ).toEqual([]);
        if (entry.noField) expect(entry.noField.fr && entry.noField.en, code).toBeTruthy();
      }
  });
});

/** The misconception codes docs/exercises.md lists: the first column of its "Misconception codes" table. */
function codesInDocs() {
  const docs = read(fileURLToPath(new URL('../../docs/exercises.md', import.meta.url)));
  const section = docs.slice(docs.indexOf('### Misconception codes'));
  const table = section.slice(0, section.indexOf('\n\n', section.indexOf('| ---')));
  return [...table.matchAll(/^\| `([a-z-]+)` \|/gm)].map((m) => m[1]);
}

describe('a kind compiles without the JSON library', () => {
  it('no kind, and no header a kind sees, includes nlohmann (only the engine and the bindings do)', () => {
    const headers = fileURLToPath(new URL('../../wasm/include/rot/exercise/', import.meta.url));
    const seen = new Set();
    // the headers a file reaches through "rot/exercise/…" and the kinds' own "../kinds.hpp", transitively
    const reach = (path) => {
      if (seen.has(path)) return;
      seen.add(path);
      const text = read(path);
      expect(text, path).not.toMatch(/#include\s*[<"]nlohmann/);
      for (const m of text.matchAll(/#include "rot\/exercise\/([\w.]+)"/g)) reach(`${headers}${m[1]}`);
      for (const m of text.matchAll(/#include "(\.\.\/kinds\.hpp|list\.hpp)"/g))
        reach(`${exerciseSrc}kinds/${m[1].replace('../', '')}`);
    };
    const kindDirs = readdirSync(`${exerciseSrc}kinds`, { withFileTypes: true }).filter((d) =>
      d.isDirectory(),
    );
    expect(kindDirs.length).toBeGreaterThan(10);
    for (const { name } of kindDirs) reach(`${exerciseSrc}kinds/${name}/kind.cpp`);
    expect([...seen].some((p) => p.endsWith('kind.hpp'))).toBe(true);
    expect(read(`${headers}exercise.hpp`)).toMatch(/nlohmann/); // the engine's API does use it
  });
});

describe('the misconception codes agree everywhere', () => {
  let engine;
  beforeAll(async () => {
    engine = await loadEngine();
  });
  const sorted = (xs) => [...new Set(xs)].sort();

  it('every folder of kinds/ is a kind of the engine (the build lists the folders), and back', () => {
    const folders = readdirSync(`${exerciseSrc}kinds`, { withFileTypes: true })
      .filter((d) => d.isDirectory())
      .map((d) => d.name);
    expect(sorted(engine.kinds().map((k) => k.kind))).toEqual(sorted(folders));
    for (const name of folders)
      for (const file of ['kind.cpp', 'spec.cpp'])
        expect(readdirSync(`${exerciseSrc}kinds/${name}`), `${name}/${file}`).toContain(file);
  });

  it('the kinds declare, docs/exercises.md lists and lessons/misconceptions.json words the same codes', () => {
    const declared = sorted(engine.kinds().flatMap((k) => k.misconceptions));
    expect(declared.length).toBeGreaterThan(10);
    expect(sorted(codesInDocs())).toEqual(declared);
    expect(sorted(Object.keys(table.misconceptions))).toEqual(declared);
    // what the kinds' sources return is what they declare (the native tests check it grade by grade)
    for (const code of codesInKinds()) expect(declared, code).toContain(code);
  });

  it('the docs say which kinds emit each code, as the kinds declare it', () => {
    const docs = read(fileURLToPath(new URL('../../docs/exercises.md', import.meta.url)));
    for (const { kind, misconceptions } of engine.kinds())
      for (const code of misconceptions) {
        const row = docs.match(new RegExp(`^\\| \`${code}\` \\|.*$`, 'm'))?.[0] ?? '';
        expect(row, `${code} for ${kind}`).toContain(`\`${kind}\``);
      }
  });

  it('the docs’ lesson-data example uses codes that exist', () => {
    const docs = read(fileURLToPath(new URL('../../docs/exercises.md', import.meta.url)));
    const example = JSON.parse(docs.match(/```json\n([\s\S]*?)```/)[1]);
    const kind = engine.kinds().find((k) => k.kind === example.kind);
    expect(kind, example.kind).toBeTruthy();
    for (const code of [...Object.keys(example.partialCredit ?? {}), ...Object.keys(example.feedback ?? {})])
      expect(kind.misconceptions, code).toContain(code);
  });
});

describe('codes the core returns for constructed mistakes', () => {
  let engine;
  beforeAll(async () => {
    engine = await loadEngine();
  });

  const transpose = (f) => [0, 3, 6, 1, 4, 7, 2, 5, 8].map((i) => f[i]);
  const neg = (x) => String(-Number(x));
  /** Wrong answers any kind can get: the usual transformations of the expected answer. */
  function mistakes(answer, expected) {
    const f = expected.fields ?? [];
    const out = [];
    if (answer.type === 'matrix')
      out.push({ fields: transpose(f) }, { fields: f.map((x) => String(2 * Number(x))) });
    if (answer.type === 'vector') out.push({ fields: f.map(neg) }, { fields: [f[1], f[0], f[2]] });
    if (answer.type === 'quaternion')
      out.push({ fields: [f[0], neg(f[1]), neg(f[2]), neg(f[3])] }, { fields: [f[1], f[2], f[3], f[0]] });
    if (answer.type === 'number')
      out.push({ fields: [neg(f[0])] }, { fields: [String((Number(f[0]) * Math.PI) / 180)] });
    if (answer.type === 'principal-rotation')
      out.push(
        { choice: expected.choice, fields: [neg(f[0])] },
        { choice: expected.choice, fields: [String((Number(f[0]) * Math.PI) / 180)] },
      );
    if (answer.type === 'euler') {
      const choice = expected.choice ? { choice: expected.choice } : {};
      out.push(
        { ...choice, fields: [f[2], f[1], f[0]] },
        { ...choice, fields: f.map((x) => String((Number(x) * Math.PI) / 180)) },
      );
    }
    for (const option of answer.options ?? []) out.push({ choice: option, fields: f });
    if (answer.type === 'order') {
      const [a, b, c] = answer.items;
      for (const order of [
        [a, b, c],
        [a, c, b],
        [b, a, c],
        [b, c, a],
        [c, a, b],
        [c, b, a],
      ])
        out.push({ order });
    }
    // input that does not parse
    out.push(
      { fields: f.map(() => 'abc') },
      { fields: f.map(() => '') },
      { fields: [] },
      { fields: f.map(() => '1/0') },
    );
    return out;
  }

  it('every code returned has its words, and the words attach', () => {
    const seen = new Set();
    for (const { kind } of engine.kinds()) {
      for (let i = 0; i < 60; i++) {
        const seed = engine.deriveSeed('feedback-test', `s${i}`, kind, 0);
        const { answer, expected } = engine.generate(kind, {}, seed);
        for (const submission of mistakes(answer, expected)) {
          const result = engine.grade(kind, {}, seed, submission, {});
          const withWords = attachFeedback(table, result);
          const code = result.status === 'invalid' ? result.code : result.misconception;
          if (!code) continue;
          seen.add(`${result.status === 'invalid' ? 'invalid' : 'misconception'}:${code}`);
          expect(withWords.explanation, `${kind} ${code}`).not.toBeNull();
          expect(withWords.explanation.fr.length, code).toBeGreaterThan(0);
          expect(withWords.explanation.en.length, code).toBeGreaterThan(0);
        }
      }
    }
    // the constructed mistakes reach the codes of lessons 1 and 2 (and the quaternion kinds')
    for (const code of [
      'misconception:transposed',
      'misconception:angle-sign',
      'misconception:degrees-radians',
      'misconception:reversed-triple',
      'misconception:intrinsic-extrinsic',
      'misconception:determinant-ignored',
      'misconception:not-a-rotation',
      'misconception:missed-lock',
      'misconception:false-lock',
      'misconception:reversed-order',
      'misconception:conjugate',
      'misconception:scalar-last',
      'invalid:unknown-word',
      'invalid:empty',
      'invalid:wrong-count',
      'invalid:not-finite',
    ])
      expect(seen, code).toContain(code);
    // every kind × 60 variants (30 kinds since lesson 4: about 3 s here, more on a loaded machine)
  }, 30_000);
});

describe('web/exercises/feedback.js', () => {
  it('names the verdict', () => {
    expect(verdictOf({ status: 'invalid', code: 'empty', field: 0 })).toBe('invalid');
    expect(verdictOf({ status: 'graded', correct: true, score: 1, misconception: null })).toBe('correct');
    expect(verdictOf({ status: 'graded', correct: false, score: 0.5, misconception: 'unnormalized' })).toBe(
      'partial',
    );
    expect(verdictOf({ status: 'graded', correct: false, score: 0, misconception: null })).toBe('wrong');
  });

  it('words a code the exercise’s own way where its lesson data says so, else with the table', () => {
    const cosineEntry = lessonExercise('frames-cosine', 'cosine-entry');
    const general = wordsFor(table, 'misconceptions', 'transposed');
    const special = wordsFor(table, 'misconceptions', 'transposed', { feedback: cosineEntry.feedback });
    expect(general.en).toMatch(/rows/);
    expect(special.en).toMatch(/\(column, row\)/);
    expect(special).toEqual(cosineEntry.feedback.transposed);
    // a code the exercise does not word itself keeps the general words
    expect(wordsFor(table, 'misconceptions', 'angle-sign', { feedback: cosineEntry.feedback })).toEqual(
      wordsFor(table, 'misconceptions', 'angle-sign'),
    );
    const result = { status: 'graded', correct: false, score: 0, misconception: 'transposed' };
    expect(attachFeedback(table, result, cosineEntry).explanation).toEqual(cosineEntry.feedback.transposed);
  });

  it('words an empty choice differently from an empty box', () => {
    expect(wordsFor(table, 'invalid', 'empty', { field: 2 }).en).toMatch(/box is empty/);
    expect(wordsFor(table, 'invalid', 'empty', { field: -1 }).en).toMatch(/Choose/);
  });

  it('keeps the result as it is and adds the verdict and the words', () => {
    const result = { status: 'graded', correct: false, score: 0, misconception: 'transposed' };
    const out = attachFeedback(table, result, lessonExercise('frames-cosine', 'frame-matrix'));
    expect(out).toMatchObject(result);
    expect(out.verdict).toBe('wrong');
    expect(out.explanation.fr).toMatch(/lignes/);
    expect(attachFeedback(table, { ...result, misconception: 'no-such-code' }).explanation).toBeNull();
    expect(
      attachFeedback(table, { status: 'graded', correct: true, score: 1, misconception: null }).explanation,
    ).toBeNull();
  });

  it('lists the codes it knows (for the instructor’s report)', () => {
    const codes = knownCodes(table);
    expect(codes.misconceptions).toContain('half-angle');
    expect(codes.invalid).toContain('not-a-permutation');
  });

  it('touches no DOM and reads no file, so the grader can import it in node', () => {
    const source = read(fileURLToPath(new URL('../../web/exercises/feedback.js', import.meta.url)));
    expect(source).not.toMatch(/\bdocument\b|\bwindow\b/);
    // its one import is the reader's refusal words: plain data, itself free of DOM and imports but its table
    const imports = [...source.matchAll(/^import .* from '(.*)';$/gm)].map((m) => m[1]);
    expect(imports).toEqual(['../controls/number-reader/refusals.js']);
    const refusals = read(
      fileURLToPath(new URL('../../web/controls/number-reader/refusals.js', import.meta.url)),
    );
    expect(refusals).not.toMatch(/\bdocument\b|\bwindow\b|import\.meta/);
    // the French typography rules are plain code with no import of their own
    expect([...refusals.matchAll(/^import .* from '(.*)';$/gm)].map((m) => m[1])).toEqual([
      '../../content/french-typography.js',
      './strings.js',
    ]);
    const typography = read(
      fileURLToPath(new URL('../../web/content/french-typography.js', import.meta.url)),
    );
    expect(typography).not.toMatch(/\bdocument\.|\bwindow\.|import\.meta|^import /m);
    const strings = read(
      fileURLToPath(new URL('../../web/controls/number-reader/strings.js', import.meta.url)),
    );
    expect(strings).not.toMatch(/^import /m);
  });
});
