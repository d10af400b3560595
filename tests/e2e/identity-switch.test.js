// In Chromium: a student (or two sharing a browser) switches between two real student ids in the identity panel.
// The first id's graded attempts stay under that id while the second works, come back when the first id is entered
// again, and each id's exported submission holds its own attempts.
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage, screenshot } from './browser.js';

const baseUrl = inject('baseUrl');
const dir = mkdtempSync(join(tmpdir(), 'identity-switch-'));
const LESSON = `${baseUrl}lesson.html?id=frames-cosine#two-frames`;
const EXERCISE = '#exercise-frame-matrix';
// a loaded 2-core machine opens the exercise engine slowly: wait for conditions, with room
const WAIT = 30_000;

let browser;
let page;
let errors;
beforeAll(async () => {
  browser = await launchBrowser({ locale: 'en-GB' });
  ({ page, errors } = await openPage(browser.context));
});
afterAll(() => browser?.close());

async function openExercises() {
  await page.goto(LESSON);
  await page.waitForSelector('main[data-ready="true"]', { timeout: WAIT });
  await page.locator('.step-exercises').first().scrollIntoViewIfNeeded();
  await page.waitForSelector('.step-exercises[data-engine="ready"]', { timeout: WAIT });
  await page.waitForSelector(`${EXERCISE} .ex-check`, { timeout: WAIT });
}

async function enterId(id) {
  const identity = page.locator('.ex-identity').first();
  const change = identity.locator('.ex-identity-change');
  if (await change.count()) await change.click();
  await identity.locator('input[name="studentId"]').fill(id);
  await identity.locator('.ex-identity-save').click();
  await page.waitForFunction(
    (who) => document.querySelector('.ex-identity strong')?.textContent === who,
    id,
    {
      timeout: WAIT,
    },
  );
  await page.waitForSelector(`${EXERCISE} .ex-check`, { timeout: WAIT });
}

/** A wrong answer (zeros): one graded attempt used. */
async function answerWrong() {
  const panel = page.locator(EXERCISE);
  const before = await panel.locator('.ex-attempts').textContent();
  const boxes = panel.locator('input.ex-box');
  for (let i = 0; i < (await boxes.count()); i++) await boxes.nth(i).fill('0');
  await panel.locator('.ex-check').click();
  await page.waitForFunction(
    ([selector, text]) => document.querySelector(selector)?.textContent !== text,
    [`${EXERCISE} .ex-attempts`, before],
    { timeout: WAIT },
  );
}

const attemptsShown = () => page.locator(`${EXERCISE} .ex-attempts`).textContent();

async function exportSubmission() {
  await page.goto(baseUrl);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-action=submit]')]);
  const path = join(dir, download.suggestedFilename());
  await download.saveAs(path);
  return JSON.parse(readFileSync(path, 'utf8'));
}

describe('switching student ids in the identity panel', () => {
  it('keeps the first id’s attempts under that id and gives them back', async () => {
    await openExercises();
    expect(await page.locator('.ex-identity-id-label').first().textContent()).toBe('Student id');
    await enterId('e1000001');
    await answerWrong();
    expect(await attemptsShown()).toMatch(/^Attempts: 1 of/);

    await enterId('e2000002');
    expect(await attemptsShown()).toMatch(/^Attempts: 0 of/);
    await answerWrong();
    await answerWrong();
    expect(await attemptsShown()).toMatch(/^Attempts: 2 of/);

    await enterId('e1000001');
    expect(await attemptsShown()).toMatch(/^Attempts: 1 of/);
    await screenshot(page, 'identity-switch-back');

    const first = await exportSubmission();
    expect(first.student.id).toBe('e1000001');
    expect(first.exercises.find((e) => e.exerciseId === 'frame-matrix').attempts).toHaveLength(1);

    await openExercises();
    await enterId('e2000002');
    expect(await attemptsShown()).toMatch(/^Attempts: 2 of/);
    const second = await exportSubmission();
    expect(second.student.id).toBe('e2000002');
    expect(second.exercises.find((e) => e.exerciseId === 'frame-matrix').attempts).toHaveLength(2);
    expect(errors).toEqual([]);
  }, 120_000);
});
