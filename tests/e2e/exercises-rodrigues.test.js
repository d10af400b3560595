// Lesson 3's exercises in Chromium, as a student: one exercise of each kind answered with a classic mistake
// (built in node from the variant's statement, tests/site/rodrigues-mistakes.js) and then right, reading the
// feedback the page shows after each. The half turn is answered with the opposite axis, which is right too.
// Screenshots of every panel at desktop width, and of two at phone width, go to test-output/screenshots/.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';
import {
  addStyleSheet,
  DESKTOP,
  PHONE,
  SCREENSHOTS,
  gotoLesson,
  horizontalOverflow,
  launchBrowser,
  openPage,
} from './browser.js';
import { readyLessons } from './course.js';
import { loadExerciseEngine } from '../../web/core/exercise-engine.js';
import { MISTAKES } from '../site/rodrigues-mistakes.js';
import table from '../../lessons/misconceptions.json';

const baseUrl = inject('baseUrl');
const COURSE_ID = JSON.parse(readFileSync(new URL('../../course.json', import.meta.url), 'utf8')).id;
const STUDENT = '21905678';
const LESSON = 'rodrigues';
const lesson = readyLessons().find(({ id }) => id === LESSON)?.lesson;

let browser;
let engine;
let page;
let errors;
beforeAll(async () => {
  engine = await loadExerciseEngine();
  browser = await launchBrowser({ locale: 'en-US' });
  ({ page, errors } = await openPage(browser.context));
});
afterAll(() => browser?.close());

function variantOf(id) {
  const exercise = lesson.exercises.find((e) => e.id === id);
  const seed = engine.deriveSeed(COURSE_ID, STUDENT, `${LESSON}/${id}`, 0);
  return { seed, exercise, ...engine.generate(exercise.kind, exercise.params ?? {}, seed) };
}

const panel = (id) => page.locator(`#exercise-${id}`);
async function answer(id, submission) {
  if (submission.choice !== undefined)
    await panel(id).locator(`input[type="radio"][value="${submission.choice}"]`).check();
  const fields = submission.fields ?? [];
  const boxes = panel(id).locator('input.ex-box');
  expect(await boxes.count()).toBe(fields.length);
  for (let i = 0; i < fields.length; i++) await boxes.nth(i).fill(fields[i]);
  const before = await panel(id).locator('.ex-feedback').innerHTML();
  await panel(id).locator('.ex-check').click();
  await page.waitForFunction(
    ([selector, html]) => document.querySelector(selector)?.innerHTML !== html,
    [`#exercise-${id} .ex-feedback`, before],
  );
  return {
    verdict: await panel(id).locator('.ex-feedback').getAttribute('data-verdict'),
    text: await panel(id).locator('.ex-feedback').textContent(),
  };
}
/** The first words of a code's explanation (before any formula), as the page prints them. */
function wordsOf(exercise, code) {
  const words = exercise.feedback?.[code] ?? table.misconceptions[code];
  return words.en.split('$')[0].slice(0, 60);
}

/** The mistake each exercise is answered with first, and the right answer to give after it. */
const PLAN = {
  'same-rotation': (v) => Object.entries(MISTAKES['same-rotation'](v.values, v.expected))[0],
  'rotate-by-rodrigues': (v) => [
    'sin-cos-swapped',
    MISTAKES['rotate-by-rodrigues'](v.values)['sin-cos-swapped'],
  ],
  'cross-matrix': (v) => ['cross-term-sign', MISTAKES['cross-matrix'](v.values)['cross-term-sign']],
  'matrix-from-axis-angle': (v) => [
    'degrees-radians',
    MISTAKES['matrix-from-axis-angle'](v.values)['degrees-radians'],
  ],
  'angle-from-trace': (v) => ['degrees-radians', MISTAKES['angle-from-trace'](v.values)['degrees-radians']],
  'axis-angle-from-matrix': (v) => [
    'acos-axis-sign',
    MISTAKES['axis-angle-from-matrix'](v.values, v.expected)['acos-axis-sign'],
  ],
  'half-turn-axis': (v) => [
    'unnormalized',
    MISTAKES['axis-angle-from-matrix'](v.values, v.expected).unnormalized,
  ],
};
const rightAnswer = (id, v) => {
  if (id !== 'half-turn-axis') return v.expected;
  // the other axis of the half turn: (180°, −u) is the same rotation
  const [x, y, z, deg] = v.expected.fields;
  return { fields: [x, y, z].map((c) => String(-Number(c))).concat(deg) };
};

async function shoot(locator, name) {
  await mkdir(SCREENSHOTS, { recursive: true });
  await addStyleSheet(page, '.site-header { position: static !important; }');
  await locator.scrollIntoViewIfNeeded();
  await locator.screenshot({ path: join(SCREENSHOTS, `exercises-rodrigues-${name}.png`) });
}

describe('lesson 3 exercises, as a student', () => {
  it('is ready in the manifest, with its exercises', () => {
    expect(lesson, 'rodrigues is not "ready" in lessons/manifest.json').toBeTruthy();
    expect(Object.keys(PLAN).sort()).toEqual(lesson.exercises.map((e) => e.id).sort());
  });

  it('takes the student id', async () => {
    await gotoLesson(page, `${baseUrl}lesson.html?id=${LESSON}#non-uniqueness`);
    const identity = page.locator('.ex-identity').first();
    await identity.waitFor();
    await identity.locator('input[name="studentId"]').fill(STUDENT);
    await identity.locator('input[name="studentName"]').fill('Olinde Rodrigues');
    await identity.locator('.ex-identity-save').click();
    await page.waitForFunction(() =>
      document.querySelector('.ex-identity strong')?.textContent?.includes('Olinde'),
    );
  });

  it.each(Object.keys(PLAN))('%s: a mistake is named, then the right answer is graded right', async (id) => {
    const v = variantOf(id);
    await panel(id).scrollIntoViewIfNeeded();
    await page.waitForFunction(
      ([sel, seed]) => document.querySelector(sel)?.dataset.seed === seed,
      [`#exercise-${id}`, v.seed],
    );
    expect(await panel(id).locator('.ex-statement .katex').count()).toBeGreaterThan(0);
    const [code, mistake] = PLAN[id](v);
    const wrong = await answer(id, mistake);
    expect(wrong.verdict).toBe(v.exercise.partialCredit?.[code] ? 'partial' : 'wrong');
    expect(wrong.text).toContain(wordsOf(v.exercise, code));
    const right = await answer(id, rightAnswer(id, v));
    expect(right.verdict, right.text).toBe('correct');
    expect(right.text).toMatch(/Right!/);
    expect(await panel(id).locator('.ex-solution .katex').count()).toBeGreaterThan(0);
    await shoot(panel(id), `${id}-desktop`);
  });

  it('fits a phone: no horizontal overflow, and the panels shot at 390 px', async () => {
    await page.setViewportSize(PHONE);
    await page.waitForFunction((w) => document.documentElement.clientWidth <= w, PHONE.width);
    for (const id of ['matrix-from-axis-angle', 'half-turn-axis']) await shoot(panel(id), `${id}-phone`);
    expect(await horizontalOverflow(page)).toBe(0);
    await page.setViewportSize(DESKTOP);
    expect(errors).toEqual([]);
  });
});
