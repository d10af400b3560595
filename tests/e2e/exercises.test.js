// The exercise panels in Chromium: a student gives their id, answers right, wrong, with a misconception and with
// input that does not parse, sees the matching feedback, the hints and the worked solution, practises on other
// variants without touching the graded record, and finds everything again after a reload. The expected answers
// are computed here, in node, with the same exercise engine for that student's seed.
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

const baseUrl = inject('baseUrl');
// The course id the site was built with (course.json: vite.config.js reads the same file, unless COURSE_CONFIG).
const COURSE_ID = JSON.parse(readFileSync(new URL('../../course.json', import.meta.url), 'utf8')).id;
const STUDENT = '21901234';
const lessons = Object.fromEntries(readyLessons().map(({ id, lesson }) => [id, lesson]));
const exerciseOf = (lessonId, id) => lessons[lessonId].exercises.find((e) => e.id === id);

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

/** The graded (attempt 0) or practice variant of an exercise for STUDENT, as the engine makes it in node. */
function variantOf(lessonId, id, attempt = 0) {
  const exercise = exerciseOf(lessonId, id);
  // the grader's seed key: "<lesson>/<exercise>" (docs/submissions.md)
  const seed = engine.deriveSeed(COURSE_ID, STUDENT, `${lessonId}/${id}`, attempt);
  return { seed, exercise, ...engine.generate(exercise.kind, exercise.params ?? {}, seed) };
}

const panel = (id) => page.locator(`#exercise-${id}`);
async function typeFields(id, fields) {
  const boxes = panel(id).locator('input.ex-box');
  expect(await boxes.count()).toBe(fields.length);
  for (let i = 0; i < fields.length; i++) await boxes.nth(i).fill(fields[i]);
}
async function check(id) {
  const before = await panel(id).locator('.ex-feedback').innerHTML();
  await panel(id).locator('.ex-check').click();
  await page.waitForFunction(
    ([selector, html]) => document.querySelector(selector)?.innerHTML !== html,
    [`#exercise-${id} .ex-feedback`, before],
  );
}
const verdict = (id) => panel(id).locator('.ex-feedback').getAttribute('data-verdict');
const feedbackText = (id) => panel(id).locator('.ex-feedback').textContent();
const attemptsText = (id) => panel(id).locator('.ex-attempts').textContent();

/** Brings the page's first exercises on screen, which opens the exercise engine, and waits for the panels. */
async function openExercises() {
  await page.locator('.step-exercises').first().scrollIntoViewIfNeeded();
  await page.waitForSelector('.step-exercises[data-engine="ready"]');
}

async function shoot(locator, name) {
  await mkdir(SCREENSHOTS, { recursive: true });
  // A panel taller than the window is shot in pieces; the sticky site header would cover part of it.
  await addStyleSheet(page, '.site-header { position: static !important; }');
  await locator.scrollIntoViewIfNeeded();
  await locator.screenshot({ path: join(SCREENSHOTS, `exercises-${name}.png`) });
}

describe('the exercise engine, loaded on demand', () => {
  it('is not fetched by a lesson page until the reader comes near an exercise', async () => {
    const wasm = [];
    const onRequest = (request) => {
      if (new URL(request.url()).pathname.endsWith('.wasm')) wasm.push(new URL(request.url()).pathname);
    };
    page.on('request', onRequest);
    try {
      await gotoLesson(page, `${baseUrl}lesson.html?id=frames-cosine`);
      // the widgets have drawn with the rotation core; give a stray fetch the time to show
      await page.waitForTimeout(300);
      expect(wasm.length).toBe(1);
      expect(wasm[0]).toMatch(/\/rotcore[^/]*\.wasm$/);
      expect(await page.locator('.step-exercises[data-engine="waiting"]').count()).toBeGreaterThan(0);
      expect(await page.locator('.exercise').count()).toBe(0);
      await openExercises();
      expect(wasm.some((path) => /\/exercise-engine[^/]*\.wasm$/.test(path))).toBe(true);
      expect(wasm.length).toBe(2);
      expect(await page.locator('.exercise[data-seed]').count()).toBeGreaterThan(0);
    } finally {
      page.off('request', onRequest);
    }
  });

  it.each(['frames-cosine', 'euler-angles'])(
    'does not push a deep-linked step of %s down when the panels above it appear',
    async (lessonId) => {
      // the fourth step: exercises above it open (a screen ahead) once the page is ready
      const step = lessons[lessonId].steps[3];
      const fresh = (await openPage(browser.context)).page;
      try {
        await gotoLesson(fresh, `${baseUrl}lesson.html?id=${lessonId}#${step.id}`);
        await fresh.waitForSelector('.step-exercises[data-engine="ready"]');
        const box = await fresh.locator(`section#${step.id}`).boundingBox();
        expect(box.y).toBeGreaterThanOrEqual(0);
        expect(box.y).toBeLessThan(fresh.viewportSize().height / 3);
      } finally {
        await fresh.close();
      }
    },
  );
});

describe('exercises in lesson 1', () => {
  it('starts anonymous, then takes the student id once', async () => {
    await gotoLesson(page, `${baseUrl}lesson.html?id=frames-cosine#two-frames`);
    const identity = page.locator('.ex-identity').first();
    await identity.waitFor();
    expect(await page.locator('.ex-identity').count()).toBe(1);
    const anonymousSeed = await panel('frame-matrix').getAttribute('data-seed');
    await shoot(identity, 'identity-form-desktop');
    // an empty id is refused with a message
    await identity.locator('input[name="studentId"]').fill('  ');
    await identity.locator('.ex-identity-save').click();
    expect(await identity.locator('.ex-identity-message').textContent()).toMatch(/student id/);
    await identity.locator('input[name="studentId"]').fill(STUDENT);
    await identity.locator('input[name="studentName"]').fill('Ada Lovelace');
    await identity.locator('.ex-identity-save').click();
    await page.waitForFunction(() =>
      document.querySelector('.ex-identity strong')?.textContent?.includes('Ada'),
    );
    expect(await identity.locator('strong').textContent()).toBe(`Ada Lovelace (${STUDENT})`);
    // the variants are now the student's
    const { seed } = variantOf('frames-cosine', 'frame-matrix');
    expect(await panel('frame-matrix').getAttribute('data-seed')).toBe(seed);
    expect(seed).not.toBe(anonymousSeed);
    expect(await panel('frame-matrix').locator('.ex-statement .katex').count()).toBeGreaterThan(0);
  });

  it('says what the core reads as the student types, and never counts a refused entry', async () => {
    // a matrix entry: the box's name, then the value read
    const grid = panel('frame-matrix');
    const line = grid.locator('.ex-reading');
    expect(await line.textContent()).toBe('');
    await grid.locator('input.ex-box').nth(1).fill('√2/2');
    await expect.poll(() => line.textContent()).toBe('row 1, column 2 — read as 0.7071');
    expect(await line.getAttribute('data-state')).toBe('read');
    await grid.locator('input.ex-box').nth(1).fill('0.70 71');
    await expect
      .poll(() => line.textContent())
      .toMatch(/^row 1, column 2 — “0.70 71”: two numbers in one box/);
    await grid.locator('input.ex-box').nth(1).fill('');

    // an angle in degrees: "2 45" is not 90, π is refused, a degree sign is read
    const id = 'cosine-entry';
    const box = panel(id).locator('input.ex-box');
    const reading = panel(id).locator('.ex-reading');
    const attempts = await attemptsText(id);
    await box.fill('2 45');
    await expect.poll(() => reading.textContent()).toMatch(/^“2 45”: two numbers in one box/);
    expect(await reading.getAttribute('data-state')).toBe('refused');
    await shoot(panel(id), 'reading-refused-desktop');
    await check(id);
    expect(await verdict(id)).toBe('invalid');
    expect(await feedbackText(id)).toMatch(/not counted as an attempt:“2 45”: two numbers in one box/);
    expect(await box.getAttribute('aria-invalid')).toBe('true');
    await box.fill('π/2');
    await expect
      .poll(() => reading.textContent())
      .toMatch(/this box asks for degrees, and π is an angle in radians/);
    await check(id);
    expect(await verdict(id)).toBe('invalid');
    expect(await attemptsText(id)).toBe(attempts);
    await box.fill('45°');
    await expect.poll(() => reading.textContent()).toBe('read as 45°');
    await box.fill('');
    await expect.poll(() => reading.textContent()).toBe('');
    expect(await attemptsText(id)).toBe(attempts);
    const saved = await page.evaluate(() => JSON.parse(localStorage.getItem('mouvements-3d/state') ?? '{}'));
    expect(saved.lessons?.['frames-cosine']?.answers?.[id]?.attempts ?? []).toEqual([]);
  });

  it('reports `abc` without counting it, names the transposed matrix, hints, then grades the right answer', async () => {
    const id = 'frame-matrix';
    const { expected } = variantOf('frames-cosine', id);
    await shoot(panel(id), 'frame-matrix-statement-desktop');

    // not a number: the message, the box highlighted, no attempt used
    await typeFields(id, ['abc', ...expected.fields.slice(1)]);
    await check(id);
    expect(await verdict(id)).toBe('invalid');
    expect(await feedbackText(id)).toMatch(
      /not counted as an attempt:Box “row 1, column 1”: “abc” is not a number: unknown word/,
    );
    expect(await panel(id).locator('input.ex-box').first().getAttribute('aria-invalid')).toBe('true');
    expect(await attemptsText(id)).toBe('Attempts: 0 of 3');
    await shoot(panel(id), 'invalid-desktop');

    // the transpose: frame 1's axes written as rows
    const transposed = [0, 3, 6, 1, 4, 7, 2, 5, 8].map((i) => expected.fields[i]);
    await typeFields(id, transposed);
    expect(await panel(id).locator('input.ex-box').first().getAttribute('aria-invalid')).toBeNull();
    await check(id);
    expect(await verdict(id)).toBe('wrong');
    expect(await feedbackText(id)).toMatch(/as rows: that is ¹R₀ = \(⁰R₁\)ᵀ/);
    expect(await attemptsText(id)).toBe('Attempts: 1 of 3');
    await shoot(panel(id), 'misconception-desktop');

    // hints one by one
    const hintButton = panel(id).locator('.ex-hint-button');
    expect(await hintButton.textContent()).toBe('Hint (1/2)');
    await hintButton.click();
    expect(await panel(id).locator('.ex-hint').count()).toBe(1);
    await hintButton.click();
    expect(await panel(id).locator('.ex-hint').count()).toBe(2);
    expect(await hintButton.isHidden()).toBe(true);

    // right, with exact forms typed as a student would
    await typeFields(id, expected.fields);
    await check(id);
    expect(await verdict(id)).toBe('correct');
    expect(await feedbackText(id)).toMatch(/Right! 2 of 2 pt/);
    expect(await attemptsText(id)).toBe('Attempts: 2 of 3');
    expect(await panel(id).locator('.ex-check').isDisabled()).toBe(true);
    const solution = panel(id).locator('.ex-solution');
    expect(await solution.isVisible()).toBe(true);
    expect(await solution.locator('.katex').count()).toBeGreaterThan(0);
    await shoot(panel(id), 'frame-matrix-solved-desktop');
    // the panel in its page, as a reader at 1280 × 720 sees it
    await panel(id).evaluate((el) => el.scrollIntoView({ block: 'start' }));
    await page.screenshot({ path: join(SCREENSHOTS, 'exercises-page-desktop.png') });
  });

  it('says wrong without a misconception, and shows the worked solution on request', async () => {
    const id = 'cosine-entry';
    const { expected } = variantOf('frames-cosine', id);
    const solutionButton = panel(id).locator('.ex-solution-button');
    expect(await solutionButton.isDisabled()).toBe(true); // not before a first attempt
    // 7° off: neither the angle nor the transposed entry's
    await typeFields(id, [String(Number(expected.fields[0]) + 7)]);
    await check(id);
    expect(await verdict(id)).toBe('wrong');
    expect(await panel(id).locator('.ex-explanation').count()).toBe(0);
    expect(await feedbackText(id)).toMatch(/Not right \(0 of 1 pt\).*2 attempt\(s\) left/);
    await solutionButton.click();
    const solution = panel(id).locator('.ex-solution');
    await solution.waitFor();
    expect(await solution.textContent()).toMatch(/arccosine/);
    expect(await panel(id).locator('.ex-check').isDisabled()).toBe(true);
    // the record says when the solution was shown: after the attempt (the grader counts none after it)
    await expect
      .poll(() =>
        page.evaluate(
          () =>
            JSON.parse(localStorage.getItem('mouvements-3d/state'))?.lessons?.['frames-cosine']?.answers?.[
              'cosine-entry'
            ],
        ),
      )
      .toMatchObject({ solutionShown: true, solutionShownAt: expect.any(Number) });
    const saved = await page.evaluate(
      () =>
        JSON.parse(localStorage.getItem('mouvements-3d/state')).lessons['frames-cosine'].answers[
          'cosine-entry'
        ],
    );
    expect(saved.solutionShownAt).toBeGreaterThanOrEqual(saved.attempts.at(-1).at);
  });

  it('gives partial credit where the lesson says so', async () => {
    const id = 'identify-elementary';
    const { expected } = variantOf('frames-cosine', id);
    await panel(id).locator(`input[type="radio"][value="${expected.choice}"]`).check();
    await typeFields(id, [String(-Number(expected.fields[0]))]);
    await check(id);
    expect(await verdict(id)).toBe('partial');
    expect(await feedbackText(id)).toMatch(/Partly right: 1 of 2 pt.*wrong sign/);
    await shoot(panel(id), 'partial-desktop');
  });

  it('practises on other variants without touching the graded record', async () => {
    const id = 'cosine-entry';
    const gradedStatement = await panel(id).locator('.ex-statement').innerHTML();
    await panel(id).locator('.ex-practice-new').click();
    const practice = variantOf('frames-cosine', id, 1);
    await page.waitForFunction(
      (s) => document.querySelector('#exercise-cosine-entry')?.dataset.seed === s,
      practice.seed,
    );
    expect(await panel(id).getAttribute('data-mode')).toBe('practice');
    expect(await panel(id).locator('.ex-mode').textContent()).toBe('Practice: variant 1, not graded');
    expect(await panel(id).locator('.ex-statement').innerHTML()).not.toBe(gradedStatement);
    expect(await attemptsText(id)).toBe('Attempts: 0 of 3');
    await typeFields(id, practice.expected.fields);
    await check(id);
    expect(await verdict(id)).toBe('correct');
    await panel(id).locator('.ex-practice-new').click();
    const second = variantOf('frames-cosine', id, 2);
    await page.waitForFunction(
      (s) => document.querySelector('#exercise-cosine-entry')?.dataset.seed === s,
      second.seed,
    );
    await panel(id).locator('.ex-practice-back').click();
    expect(await panel(id).getAttribute('data-mode')).toBe('graded');
    expect(await panel(id).locator('.ex-statement').innerHTML()).toBe(gradedStatement);
    expect(await attemptsText(id)).toBe('Attempts: 1 of 3');
    expect(await verdict(id)).toBe('wrong');
  });

  it('keeps answers, attempts and results across a reload', async () => {
    const { expected } = variantOf('frames-cosine', 'frame-matrix');
    const draft = variantOf('frames-cosine', 'inverse-rotation');
    await typeFields(
      'inverse-rotation',
      draft.expected.fields.map((x, i) => (i === 0 ? '√3/2' : x)),
    );
    await page.reload();
    await page.waitForSelector('main[data-ready="true"]');
    // A panel opens when the reader comes near it: come near each one read below, as a student scrolling would.
    for (const id of ['frame-matrix', 'cosine-entry', 'inverse-rotation']) {
      await panel(id).scrollIntoViewIfNeeded();
      await panel(id).locator('.ex-check').waitFor();
    }
    await panel('frame-matrix').locator('.ex-feedback[data-verdict="correct"]').waitFor();
    const boxes = panel('frame-matrix').locator('input.ex-box');
    expect(await boxes.evaluateAll((els) => els.map((e) => e.value))).toEqual(expected.fields);
    expect(await attemptsText('frame-matrix')).toBe('Attempts: 2 of 3');
    expect(await panel('cosine-entry').locator('.ex-solution').isVisible()).toBe(true);
    expect(await panel('inverse-rotation').locator('input.ex-box').first().inputValue()).toBe('√3/2');
    expect(await page.locator('.ex-identity strong').textContent()).toBe(`Ada Lovelace (${STUDENT})`);
    // what is saved: raw text, timestamps, results; the practice variants left no trace
    const saved = await page.evaluate(() => JSON.parse(localStorage.getItem('mouvements-3d/state')));
    expect(saved.schema).toBe(2);
    expect(saved.student).toMatchObject({ id: STUDENT, name: 'Ada Lovelace' });
    const record = saved.lessons['frames-cosine'].answers['frame-matrix'];
    expect(record.studentId).toBe(STUDENT);
    expect(record.attempts.map((a) => [a.correct, a.misconception])).toEqual([
      [false, 'transposed'],
      [true, null],
    ]);
    expect(record.attempts.every((a) => Number.isFinite(a.at) && a.at > 1.6e12)).toBe(true);
    expect(record.attempts[0].fields[0]).toBe(expected.fields[0]);
    expect(saved.lessons['frames-cosine'].answers['cosine-entry'].attempts).toHaveLength(1);
  });

  it('follows the language switch', async () => {
    await page.click('.language-switch button[data-lang="fr"]');
    await page.waitForFunction(
      () => document.querySelector('#exercise-frame-matrix .ex-check')?.textContent === 'Vérifier',
    );
    expect(await feedbackText('frame-matrix')).toMatch(/Juste\u202f! 2 pt sur 2/);
    expect(await panel('frame-matrix').locator('.ex-statement').textContent()).toMatch(/Le repère 1/);
    await shoot(panel('frame-matrix'), 'frame-matrix-fr-desktop');
    await page.click('.language-switch button[data-lang="en"]');
    await page.waitForFunction(
      () => document.querySelector('#exercise-frame-matrix .ex-check')?.textContent === 'Check',
    );
  });
});

describe('exercises in lesson 2', () => {
  it('orders a product with the keyboard and grades it', async () => {
    await gotoLesson(page, `${baseUrl}lesson.html?id=euler-angles#order-matters`);
    const id = 'euler-product-order';
    // The deep link lands near the exercise, which opens the engine; read the list only once its panel is made
    // (before, the list is not there yet, and a panel made mid-way would undo the moves already pressed).
    await page.waitForSelector('.step-exercises[data-engine="ready"]');
    await panel(id).locator('.ex-check').waitFor();
    const { expected } = variantOf('euler-angles', id);
    const list = panel(id).locator('.ex-order');
    for (let target = 0; target < expected.order.length; target++) {
      const item = expected.order[target];
      const items = await list.locator('li').evaluateAll((els) => els.map((e) => e.dataset.item));
      for (let at = items.indexOf(item); at > target; at--) {
        await list.locator(`li[data-item="${item}"]`).focus();
        await page.keyboard.press('Alt+ArrowUp');
      }
    }
    expect(await list.locator('li').evaluateAll((els) => els.map((e) => e.dataset.item))).toEqual(
      expected.order,
    );
    // the moved item keeps the focus, so a keyboard user can keep going
    expect(await page.evaluate(() => document.activeElement?.classList.contains('ex-order-item'))).toBe(true);
    await check(id);
    expect(await verdict(id)).toBe('correct');
    await shoot(panel(id), 'order-desktop');
  });

  it('takes a sequence choice and three angles, and names the kept-order mistake', async () => {
    const id = 'intrinsic-to-extrinsic';
    const { expected, values } = variantOf('euler-angles', id);
    // the intrinsic sequence kept, the angles kept: only the word changed
    await panel(id).locator('select').selectOption(values.sequence.value);
    await typeFields(id, values.euler.value.map(String));
    await check(id);
    expect(await verdict(id)).toBe('wrong');
    expect(await feedbackText(id)).toMatch(/reverse the letters AND the angles/);
    await panel(id).locator('select').selectOption(expected.choice);
    await typeFields(id, expected.fields);
    await check(id);
    expect(await verdict(id)).toBe('correct');
    await shoot(panel(id), 'euler-desktop');
  });

  it('asks for a choice before checking a choice', async () => {
    const id = 'gimbal-lock';
    await check(id);
    expect(await verdict(id)).toBe('invalid');
    expect(await feedbackText(id)).toMatch(/Choose an answer before checking/);
    expect(await attemptsText(id)).toBe('Attempts: 0 of 2');
    await shoot(panel(id), 'choice-desktop');
  });

  it('fits a phone: no horizontal overflow, and the panels read at 390 px', async () => {
    await page.setViewportSize(PHONE);
    await gotoLesson(page, `${baseUrl}lesson.html?id=euler-angles#angles-from-matrix`);
    await openExercises();
    expect(await horizontalOverflow(page)).toBeLessThanOrEqual(0);
    await shoot(panel('matrix-to-euler-lock'), 'matrix-to-euler-phone');
    // the live reading wraps under the boxes, inside the panel
    const box = panel('matrix-to-euler-lock').locator('input.ex-box').first();
    await box.fill('0,70 71');
    await expect
      .poll(() => panel('matrix-to-euler-lock').locator('.ex-reading').textContent())
      .toMatch(/two numbers/);
    expect(await horizontalOverflow(page)).toBeLessThanOrEqual(0);
    await shoot(panel('matrix-to-euler-lock'), 'reading-refused-phone');
    await box.fill('');
    await shoot(panel('euler-product-order'), 'order-phone');
    await gotoLesson(page, `${baseUrl}lesson.html?id=frames-cosine#two-frames`);
    await openExercises();
    expect(await horizontalOverflow(page)).toBeLessThanOrEqual(0);
    await shoot(panel('frame-matrix'), 'frame-matrix-phone');
    await shoot(panel('identify-elementary'), 'partial-phone');
    await shoot(page.locator('.ex-identity'), 'identity-phone');
    await page.setViewportSize(DESKTOP);
    expect(errors).toEqual([]);
  });
});
