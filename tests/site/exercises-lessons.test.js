// The exercises of every lesson against the real core: each one generates for many seeds, its expected answer
// grades correct through the JS API, its statement, hints and solution name only values the variant has and
// typeset without a KaTeX error, and its params are ones the kind accepts.
import { beforeAll, describe, expect, it } from 'vitest';
import { engine as loadEngine } from '../core/load.js';
import { lessonFileExists, lessonFolders, readLesson } from './course-files.js';
import { fillTemplate, answerMarkdown, placeholders } from '../../web/exercises/values.js';
import { renderMarkdown } from '../../web/content/markdown.js';
import misconceptions from '../../lessons/misconceptions.json';

const SEEDS = 200;
const lessons = lessonFolders()
  .filter((id) => lessonFileExists(id, 'lesson.json'))
  .map(readLesson)
  .filter((lesson) => (lesson.exercises ?? []).length > 0);
const cases = lessons.flatMap((lesson) =>
  lesson.exercises.map((exercise) => [lesson.id, exercise.id, lesson, exercise]),
);

let engine;
let kinds;
beforeAll(async () => {
  engine = await loadEngine();
  kinds = new Map(engine.kinds().map((k) => [k.kind, k]));
});

const seedOf = (exerciseId, i) => engine.deriveSeed('test-course', `student-${i}`, exerciseId, i % 3);
const texts = (exercise) => [
  ...['fr', 'en'].map((lang) => [`statement.${lang}`, exercise.statement[lang]]),
  ...exercise.hints.flatMap((hint, i) => ['fr', 'en'].map((lang) => [`hints[${i}].${lang}`, hint[lang]])),
];

it('the first two lessons have at least six exercises each', () => {
  for (const id of ['frames-cosine', 'euler-angles']) {
    const lesson = readLesson(id);
    expect(lesson.exercises.length, id).toBeGreaterThanOrEqual(6);
  }
});

it('lesson 1 and lesson 2 cover the kinds their issues ask for', () => {
  const used = (id) => new Set(readLesson(id).exercises.map((e) => e.kind));
  for (const kind of [
    'frame-matrix',
    'change-of-frame',
    'inverse-rotation',
    'identify-elementary',
    'is-rotation',
    'cosine-entry',
    'compose-frames',
  ])
    expect(used('frames-cosine').has(kind), kind).toBe(true);
  for (const kind of [
    'euler-to-matrix',
    'matrix-to-euler',
    'gimbal-lock',
    'which-sequence',
    'intrinsic-to-extrinsic',
    'axis-after-sequence',
    'euler-product-order',
  ])
    expect(used('euler-angles').has(kind), kind).toBe(true);
  // matrix-to-euler both at and away from the lock
  const locks = readLesson('euler-angles')
    .exercises.filter((e) => e.kind === 'matrix-to-euler')
    .map((e) => e.params?.lockProbability);
  expect(locks).toEqual(expect.arrayContaining([0, 1]));
});

describe.each(lessons.map((l) => [l.id, l]))('lesson %s', (_id, lesson) => {
  it('has unique exercise ids, each after a step of the lesson', () => {
    const ids = lesson.exercises.map((e) => e.id);
    expect(new Set(ids).size).toBe(ids.length);
    const steps = new Set(lesson.steps.map((s) => s.id));
    expect(lesson.exercises.filter((e) => !steps.has(e.step)).map((e) => e.id)).toEqual([]);
  });
});

describe.each(cases)('%s / %s', (_lessonId, _exerciseId, _lesson, exercise) => {
  it('names a kind of the core, with params it accepts (and a bogus one is refused)', () => {
    expect(kinds.has(exercise.kind), `unknown kind ${exercise.kind}`).toBe(true);
    const seed = seedOf(exercise.id, 0);
    expect(() => engine.generate(exercise.kind, exercise.params ?? {}, seed)).not.toThrow();
    expect(() =>
      engine.generate(exercise.kind, { ...(exercise.params ?? {}), noSuchParameter: 1 }, seed),
    ).toThrow(/noSuchParameter/);
  });

  it('gives partial credit only for misconceptions the course words', () => {
    for (const [code, credit] of Object.entries(exercise.partialCredit ?? {})) {
      expect(Object.keys(misconceptions.misconceptions), code).toContain(code);
      expect(credit).toBeGreaterThan(0);
      expect(credit).toBeLessThan(1);
    }
  });

  it('words every choice it offers (options) and only codes its kind can return (feedback)', () => {
    const declared = kinds.get(exercise.kind).misconceptions;
    for (const code of Object.keys(exercise.feedback ?? {})) expect(declared, code).toContain(code);
    const offered = new Set();
    for (let i = 0; i < SEEDS; i++) {
      const { answer } = engine.generate(exercise.kind, exercise.params ?? {}, seedOf(exercise.id, i));
      if (answer.type === 'choice' || answer.type === 'principal-rotation')
        for (const option of answer.options) offered.add(option);
    }
    // an axis (x, y, z) or a sequence (ZYX) reads as itself; any other choice needs the lesson's words
    const needsWords = [...offered].filter((o) => !/^[xyz]$|^[XYZ]{3}$/.test(o));
    for (const option of needsWords) expect(Object.keys(exercise.options ?? {}), option).toContain(option);
    for (const option of Object.keys(exercise.options ?? {})) expect([...offered], option).toContain(option);
  });

  it(`generates for ${SEEDS} seeds; the expected answer grades correct; every placeholder has its value`, () => {
    const missing = new Set();
    for (let i = 0; i < SEEDS; i++) {
      const seed = seedOf(exercise.id, i);
      const variant = engine.generate(exercise.kind, exercise.params ?? {}, seed);
      const result = engine.grade(
        exercise.kind,
        exercise.params ?? {},
        seed,
        variant.expected,
        exercise.partialCredit ?? {},
      );
      expect(result, `seed ${seed}`).toEqual({
        status: 'graded',
        correct: true,
        score: 1,
        misconception: null,
      });
      for (const [where, text] of texts(exercise))
        for (const name of placeholders(text))
          if (!(name in variant.values)) missing.add(`${where}: {{${name}}}`);
      for (const lang of ['fr', 'en'])
        for (const name of placeholders(exercise.solution[lang]))
          if (name !== 'answer' && !(name in variant.values)) missing.add(`solution.${lang}: {{${name}}}`);
    }
    expect([...missing]).toEqual([]);
  });

  it('typesets statement, hints and solution in both languages without a KaTeX error or a leftover {{…}}', () => {
    for (let i = 0; i < 12; i++) {
      const seed = seedOf(exercise.id, i);
      const variant = engine.generate(exercise.kind, exercise.params ?? {}, seed);
      for (const lang of ['fr', 'en']) {
        const answer = answerMarkdown(variant.answer, variant.expected, lang, exercise.options);
        const all = [
          ...texts(exercise)
            .filter(([where]) => where.endsWith(lang))
            .map(([, text]) => text),
          exercise.solution[lang].replaceAll('{{answer}}', answer),
        ];
        for (const text of all) {
          const markdown = fillTemplate(text, variant.values, lang);
          expect(markdown).not.toMatch(/\{\{/);
          const html = renderMarkdown(markdown, lang);
          expect(html, markdown).not.toMatch(/katex-error/);
        }
      }
    }
  });
});
