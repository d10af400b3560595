// Lesson 4's exercises in Chromium, as a student: one exercise of each kind answered with a classic mistake
// (built in node from the variant's statement, tests/site/rotation-space-mistakes.js) and then right, reading
// the feedback the page shows after each. The point of S³ is answered as −q, which is right too. Screenshots of
// every panel at desktop width, and of two at phone width, go to test-output/screenshots/.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';
import {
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
import { MISTAKES } from '../site/rotation-space-mistakes.js';
import table from '../../lessons/misconceptions.json';

const baseUrl = inject('baseUrl');
const COURSE_ID = JSON.parse(readFileSync(new URL('../../course.json', import.meta.url), 'utf8')).id;
const STUDENT = '21907777';
const LESSON = 'rotation-space';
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

/** The mistake each exercise is answered with first: the first its variant allows, or the named one. */
const first = (kind, preferred) => (v) => {
  const all = MISTAKES[kind](v.values);
  const code = preferred in all ? preferred : Object.keys(all)[0];
  if (code) return [code, all[code]];
  // a variant no named mistake fits (a pair of uniform samplings…): another choice, wrong with no code
  return [null, { choice: v.answer.options.find((o) => o !== v.expected.choice) }];
};
const PLAN = {
  'rotation-vector': first('rotation-vector', 'half-angle'),
  'same-point': first('same-point'),
  'point-on-s3': first('point-on-s3', 'half-angle'),
  'double-cover-turn': first('double-cover-turn', 'double-cover'),
  'angle-at-point': first('angle-at-point', 'half-angle'),
  'rotation-distance': first('rotation-distance', 'euler-distance'),
  'uniform-sampling': first('uniform-sampling', 'uniform-parameters'),
};
const rightAnswer = (id, v) =>
  // −q is the same point of the rotation: accepted
  id === 'point-on-s3' ? { fields: v.expected.fields.map((c) => String(-Number(c))) } : v.expected;

async function shoot(locator, name) {
  await mkdir(SCREENSHOTS, { recursive: true });
  await page.addStyleTag({ content: '.site-header { position: static !important; }' });
  await locator.scrollIntoViewIfNeeded();
  await locator.screenshot({ path: join(SCREENSHOTS, `exercises-rotation-space-${name}.png`) });
}

describe('lesson 4 exercises, as a student', () => {
  it('is ready in the manifest, with its exercises', () => {
    expect(lesson, 'rotation-space is not "ready" in lessons/manifest.json').toBeTruthy();
    expect(Object.keys(PLAN).sort()).toEqual(lesson.exercises.map((e) => e.id).sort());
  });

  it('takes the student id', async () => {
    await gotoLesson(page, `${baseUrl}lesson.html?id=${LESSON}#rotation-ball`);
    const identity = page.locator('.ex-identity').first();
    await identity.waitFor();
    await identity.locator('input[name="studentId"]').fill(STUDENT);
    await identity.locator('input[name="studentName"]').fill('Sophus Lie');
    await identity.locator('.ex-identity-save').click();
    await page.waitForFunction(() =>
      document.querySelector('.ex-identity strong')?.textContent?.includes('Lie'),
    );
  });

  it.each(Object.keys(PLAN))('%s: a mistake is named, then the right answer is graded right', async (id) => {
    const v = variantOf(id);
    await panel(id).scrollIntoViewIfNeeded();
    await page.waitForFunction(
      ([sel, seed]) => document.querySelector(sel)?.dataset.seed === seed,
      [`#exercise-${id}`, v.seed],
    );
    await panel(id).locator('.ex-check').waitFor();
    const [code, mistake] = PLAN[id](v);
    const wrong = await answer(id, mistake);
    expect(wrong.verdict).toBe(v.exercise.partialCredit?.[code] ? 'partial' : 'wrong');
    if (code) expect(wrong.text).toContain(wordsOf(v.exercise, code));
    const right = await answer(id, rightAnswer(id, v));
    expect(right.verdict, right.text).toBe('correct');
    expect(right.text).toMatch(/Right!/);
    await shoot(panel(id), `${id}-desktop`);
  });

  it('fits a phone: no horizontal overflow, and the panels shot at 390 px', async () => {
    await page.setViewportSize(PHONE);
    await page.waitForFunction((w) => document.documentElement.clientWidth <= w, PHONE.width);
    for (const id of ['rotation-distance', 'uniform-sampling']) await shoot(panel(id), `${id}-phone`);
    expect(await horizontalOverflow(page)).toBe(0);
    await page.setViewportSize(DESKTOP);
    expect(errors).toEqual([]);
  });
});
