// A lesson's exercises in Chromium, as a student: the student gives an id, then each exercise is answered with a
// classic mistake (built in node from the variant's statement by the lesson's tests/site/*-mistakes.js) and then
// right, reading the feedback the page shows after each; the expected answers are the exercise engine's, in node,
// for that student's seed. Screenshots of every panel at desktop width, and of some at phone width, go to
// test-output/screenshots/. Used by one test file per lesson (tests/e2e/exercises-<lesson>.test.js).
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
import table from '../../lessons/misconceptions.json';

const COURSE_ID = JSON.parse(readFileSync(new URL('../../course.json', import.meta.url), 'utf8')).id;

/** The first words of a code's explanation (before any formula), as the page prints them. */
function wordsOf(exercise, code) {
  const words = exercise.feedback?.[code] ?? table.misconceptions[code];
  return words.en.split('$')[0].slice(0, 60);
}

/**
 * @param {{
 *   title: string, lessonId: string, landing: string, student: { id: string, name: string },
 *   plan: Record<string, (variant: object) => [string|null, object]>,
 *   rightAnswer?: (id: string, variant: object) => object, phoneShots: string[], typeset?: boolean
 * }} options landing: the step the student opens the lesson at; plan: for each exercise id, the mistake's code
 *   (null: wrong with no code) and the submission that makes it; rightAnswer: the right submission given after it
 *   (the engine's expected answer unless another one is also right); typeset: the statements and solutions hold
 *   formulas typeset by KaTeX
 */
export function describeExercisesAsStudent({
  title,
  lessonId,
  landing,
  student,
  plan,
  rightAnswer = (id, v) => v.expected,
  phoneShots,
  typeset = false,
}) {
  const baseUrl = inject('baseUrl');
  const lesson = readyLessons().find(({ id }) => id === lessonId)?.lesson;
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
    const seed = engine.deriveSeed(COURSE_ID, student.id, `${lessonId}/${id}`, 0);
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
  async function shoot(locator, name) {
    await mkdir(SCREENSHOTS, { recursive: true });
    await addStyleSheet(page, '.site-header { position: static !important; }');
    await locator.scrollIntoViewIfNeeded();
    await locator.screenshot({ path: join(SCREENSHOTS, `exercises-${lessonId}-${name}.png`) });
  }

  describe(title, () => {
    it('is ready in the manifest, with its exercises', () => {
      expect(lesson, `${lessonId} is not "ready" in lessons/manifest.json`).toBeTruthy();
      expect(Object.keys(plan).sort()).toEqual(lesson.exercises.map((e) => e.id).sort());
    });

    it('takes the student id', async () => {
      await gotoLesson(page, `${baseUrl}lesson.html?id=${lessonId}#${landing}`);
      // The engine opens when the reader comes within a screen of an exercise: a long step can put its first
      // exercise further down than that, so come to it, as a student scrolling on would.
      await page.locator('.step-exercises').first().scrollIntoViewIfNeeded();
      const identity = page.locator('.ex-identity').first();
      await identity.waitFor();
      await identity.locator('input[name="studentId"]').fill(student.id);
      await identity.locator('input[name="studentName"]').fill(student.name);
      await identity.locator('.ex-identity-save').click();
      await page.waitForFunction(
        (name) => document.querySelector('.ex-identity strong')?.textContent?.includes(name),
        student.name,
      );
    });

    it.each(Object.keys(plan))(
      '%s: a mistake is named, then the right answer is graded right',
      async (id) => {
        const v = variantOf(id);
        await panel(id).scrollIntoViewIfNeeded();
        await page.waitForFunction(
          ([sel, seed]) => document.querySelector(sel)?.dataset.seed === seed,
          [`#exercise-${id}`, v.seed],
        );
        await panel(id).locator('.ex-check').waitFor();
        if (typeset) expect(await panel(id).locator('.ex-statement .katex').count()).toBeGreaterThan(0);
        const [code, mistake] = plan[id](v);
        const wrong = await answer(id, mistake);
        expect(wrong.verdict).toBe(code && v.exercise.partialCredit?.[code] ? 'partial' : 'wrong');
        if (code) expect(wrong.text).toContain(wordsOf(v.exercise, code));
        const right = await answer(id, rightAnswer(id, v));
        expect(right.verdict, right.text).toBe('correct');
        expect(right.text).toMatch(/Right!/);
        if (typeset) expect(await panel(id).locator('.ex-solution .katex').count()).toBeGreaterThan(0);
        await shoot(panel(id), `${id}-desktop`);
      },
    );

    it(`fits a phone: no horizontal overflow, and ${phoneShots.length} panels shot at 390 px`, async () => {
      await page.setViewportSize(PHONE);
      await page.waitForFunction((w) => document.documentElement.clientWidth <= w, PHONE.width);
      for (const id of phoneShots) await shoot(panel(id), `${id}-phone`);
      expect(await horizontalOverflow(page)).toBe(0);
      await page.setViewportSize(DESKTOP);
      expect(errors).toEqual([]);
    });
  });
}
