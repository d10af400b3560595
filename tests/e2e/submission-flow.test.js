// Issue 5 end to end: in Chromium a student gives their id, answers exercises (right, with a
// misconception, wrong), exports their submission from the home page; the instructor's grader, run on
// that very file with a roster, gives the expected scores and misconception codes, and a gradebook
// CSV with the expected rows.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { DESKTOP, PHONE, SCREENSHOTS, gotoLesson, launchBrowser, openPage, screenshot } from './browser.js';
import { readyLessons } from './course.js';
import { loadExerciseEngine } from '../../web/core/exercise-engine.js';

const baseUrl = inject('baseUrl');
const COURSE = JSON.parse(readFileSync(new URL('../../course.json', import.meta.url), 'utf8'));
const bin = fileURLToPath(new URL('../../bin/grade-submissions.js', import.meta.url));
const STUDENT = 'e7654321';
const lessons = Object.fromEntries(readyLessons().map(({ id, lesson }) => [id, lesson]));

let browser;
let engine;
let page;
let errors;
const dir = mkdtempSync(join(tmpdir(), 'submission-flow-'));
beforeAll(async () => {
  engine = await loadExerciseEngine();
  browser = await launchBrowser({ locale: 'en-GB' });
  ({ page, errors } = await openPage(browser.context));
});
afterAll(() => browser?.close());

function expectedOf(lessonId, exerciseId) {
  const ex = lessons[lessonId].exercises.find((e) => e.id === exerciseId);
  const seed = engine.deriveSeed(COURSE.id, STUDENT, `${lessonId}/${exerciseId}`, 0);
  return engine.generate(ex.kind, ex.params ?? {}, seed).expected;
}
const panel = (id) => page.locator(`#exercise-${id}`);
async function answer(id, fields) {
  const boxes = panel(id).locator('input.ex-box');
  for (let i = 0; i < fields.length; i++) await boxes.nth(i).fill(fields[i]);
  const before = await panel(id).locator('.ex-feedback').innerHTML();
  await panel(id).locator('.ex-check').click();
  await page.waitForFunction(
    ([selector, html]) => document.querySelector(selector)?.innerHTML !== html,
    [`#exercise-${id} .ex-feedback`, before],
  );
  return panel(id).locator('.ex-feedback').getAttribute('data-verdict');
}

describe('from the student’s browser to the instructor’s gradebook', () => {
  // Three steps of one story on one page, each with room for a loaded machine (a test that times out keeps running
  // and would drive the page under the next one).
  const STEP_TIMEOUT = 120_000;
  // the anonymous file, kept for the grader's run below
  let anonymous;
  let anonymousFile;

  it(
    'exports anonymous work at any time, and keeps it as practice once the student gives their id',
    async () => {
      // Before an id is given: the student answers their anonymous variant right...
      await gotoLesson(page, `${baseUrl}lesson.html?id=frames-cosine#two-frames`);
      await page.locator('.step-exercises').first().scrollIntoViewIfNeeded();
      await page.waitForSelector('.step-exercises[data-engine="ready"]');
      const frameExercise = lessons['frames-cosine'].exercises.find((e) => e.id === 'frame-matrix');
      const anonymousSeed = await panel('frame-matrix').getAttribute('data-seed');
      const anonymousAnswer = engine.generate(
        frameExercise.kind,
        frameExercise.params ?? {},
        anonymousSeed,
      ).expected;
      expect(await answer('frame-matrix', anonymousAnswer.fields)).toBe('correct');

      // ...and can export at any time: the file says it is anonymous, and so does the message
      await page.goto(baseUrl);
      const [anonymousDownload] = await Promise.all([
        page.waitForEvent('download'),
        page.click('[data-action=submit]'),
      ]);
      expect(anonymousDownload.suggestedFilename()).toMatch(
        new RegExp(`^${COURSE.id}-anonymous-[0-9a-f]{12}\\.json$`),
      );
      anonymousFile = join(dir, anonymousDownload.suggestedFilename());
      await anonymousDownload.saveAs(anonymousFile);
      await page.waitForSelector('.state-message.error');
      expect(await page.textContent('.state-message')).toMatch(
        /without a student id: this file is anonymous/,
      );
      anonymous = JSON.parse(readFileSync(anonymousFile, 'utf8'));
      expect(anonymous.student).toEqual({ id: expect.stringMatching(/^anonymous-/), anonymous: true });
      expect(anonymous.exercises.map((e) => e.exerciseId)).toEqual(['frame-matrix']);

      await gotoLesson(page, `${baseUrl}lesson.html?id=frames-cosine#two-frames`);
      const identity = page.locator('.ex-identity').first();
      await identity.locator('input[name="studentId"]').fill(STUDENT);
      await identity.locator('input[name="studentName"]').fill('Grace Hopper');
      await identity.locator('.ex-identity-save').click();
      await page.waitForFunction(() =>
        document.querySelector('.ex-identity strong')?.textContent?.includes('Grace'),
      );
      // The anonymous answer was to another variant: kept as practice, and the panel says so; no attempt used.
      expect(await panel('frame-matrix').getAttribute('data-seed')).not.toBe(anonymousSeed);
      const earlier = panel('frame-matrix').locator('.ex-earlier');
      await earlier.waitFor();
      expect(await earlier.textContent()).toMatch(
        /another variant of this exercise \(1 attempt\(s\)\): those answers are kept as practice/,
      );
      expect(await panel('frame-matrix').locator('.ex-attempts').textContent()).toMatch(/^Attempts: 0 of/);
      await earlier.scrollIntoViewIfNeeded();
      await panel('frame-matrix').screenshot({
        path: join(SCREENSHOTS, 'exercise-kept-as-practice-desktop.png'),
      });
      await page.setViewportSize(PHONE);
      await earlier.scrollIntoViewIfNeeded();
      await panel('frame-matrix').screenshot({
        path: join(SCREENSHOTS, 'exercise-kept-as-practice-phone.png'),
      });
      await page.setViewportSize(DESKTOP);
    },
    STEP_TIMEOUT,
  );

  it(
    'exports what the student answered, and the grader regrades it to the same scores and codes',
    async () => {
      const frame = expectedOf('frames-cosine', 'frame-matrix');
      const transposed = [0, 3, 6, 1, 4, 7, 2, 5, 8].map((i) => frame.fields[i]);
      expect(await answer('frame-matrix', transposed)).toBe('wrong'); // the misconception first
      expect(await answer('frame-matrix', frame.fields)).toBe('correct');
      const inverse = expectedOf('frames-cosine', 'inverse-rotation');
      expect(
        await answer(
          'inverse-rotation',
          inverse.fields.map(() => '7'),
        ),
      ).toBe('wrong');

      await page.goto(baseUrl);
      const [download] = await Promise.all([
        page.waitForEvent('download'),
        page.click('[data-action=submit]'),
      ]);
      expect(download.suggestedFilename()).toBe(`${COURSE.id}-${STUDENT}.json`);
      const file = join(dir, download.suggestedFilename());
      await download.saveAs(file);
      await page.waitForSelector('.state-message.ok');
      expect(await page.textContent('.state-message')).toMatch(/2 exercise\(s\)/);
      await screenshot(page, 'home-after-submission');

      const handedIn = JSON.parse(readFileSync(file, 'utf8'));
      expect(handedIn).toMatchObject({
        format: 'mouvements-3d/submission',
        courseId: COURSE.id,
        student: { id: STUDENT, name: 'Grace Hopper' },
        history: { gradedAttempts: 3, resets: [] },
      });
      // the anonymous answer travels as practice, answered under the anonymous id, never graded
      expect(handedIn.practice).toEqual([
        expect.objectContaining({ exerciseId: 'frame-matrix', answeredAs: anonymous.student.id }),
      ]);
      // Answers, not scores: nothing the browser computed is trusted.
      expect(JSON.stringify(handedIn)).not.toMatch(/"score"|"correct"/);

      writeFileSync(
        join(dir, 'roster.csv'),
        `ID number,Full name,Email address\n${STUDENT},Grace Hopper,grace@example.org\ne0000001,Absent Student,absent@example.org\n`,
      );
      const out = join(dir, 'grades');
      const r = spawnSync(
        process.execPath,
        [bin, '--roster', join(dir, 'roster.csv'), '--out', out, '--quiet', file, anonymousFile],
        { encoding: 'utf8' },
      );
      expect(r.status, r.stderr).toBe(0);
      expect(r.stdout).toMatch(/Graded: 1 student\(s\)/);
      // the anonymous file: not graded, and the grader says why
      expect(r.stdout).toMatch(
        /anonymous-[0-9a-f]{12}\.json: anonymous \(exported before the student entered their id/,
      );

      const frameEx = lessons['frames-cosine'].exercises.find((e) => e.id === 'frame-matrix');
      const details = JSON.parse(readFileSync(join(out, 'details.json'), 'utf8'));
      const results = Object.fromEntries(details.students[0].results.map((x) => [x.key, x]));
      expect(results['frames-cosine/frame-matrix']).toMatchObject({
        earned: frameEx.points,
        correct: true,
        attemptsGraded: 2,
        misconceptions: ['transposed'],
      });
      expect(results['frames-cosine/inverse-rotation']).toMatchObject({
        earned: 0,
        correct: false,
        attemptsGraded: 1,
      });
      const gradebook = readFileSync(join(out, 'gradebook.csv'), 'utf8').split('\r\n');
      expect(gradebook[0]).toMatch(/^ID number,Full name,/);
      expect(gradebook[1]).toBe(`${STUDENT},Grace Hopper,${frameEx.points}`);
      expect(gradebook[2]).toBe('e0000001,Absent Student,0');
      expect(errors).toEqual([]);
    },
    STEP_TIMEOUT,
  );

  it(
    'erasing everything and handing in again cannot hide the graded attempts from the grader',
    async () => {
      await page.goto(baseUrl);
      page.once('dialog', (dialog) => dialog.accept());
      await page.click('#state-panel button[data-action="reset"]');
      await page.waitForSelector('.state-message.ok');
      // the same student gives their id again, with nothing left to show
      await gotoLesson(page, `${baseUrl}lesson.html?id=frames-cosine#two-frames`);
      await page.locator('.step-exercises').first().scrollIntoViewIfNeeded();
      await page.waitForSelector('.step-exercises[data-engine="ready"]');
      const identity = page.locator('.ex-identity').first();
      await identity.locator('input[name="studentId"]').waitFor();
      await identity.locator('input[name="studentId"]').fill(STUDENT);
      await identity.locator('.ex-identity-save').click();
      await page.waitForFunction(() => document.querySelector('.ex-identity strong'));
      expect(await panel('frame-matrix').locator('.ex-attempts').textContent()).toMatch(/^Attempts: 0 of/);

      await page.goto(baseUrl);
      const [download] = await Promise.all([
        page.waitForEvent('download'),
        page.click('[data-action=submit]'),
      ]);
      const file = join(dir, `after-erase-${download.suggestedFilename()}`);
      await download.saveAs(file);
      const handedIn = JSON.parse(readFileSync(file, 'utf8'));
      expect(handedIn.exercises).toEqual([]);
      expect(handedIn.history).toEqual({ gradedAttempts: 3, resets: [expect.any(String)] });

      const r = spawnSync(process.execPath, [bin, '--out', join(dir, 'after-erase'), '--quiet', file], {
        encoding: 'utf8',
      });
      expect(r.status, r.stderr).toBe(0);
      expect(r.stdout).toMatch(
        new RegExp(
          `${STUDENT} \\(.*\\): progress erased 1× \\([^)]+\\); 3 graded attempt\\(s\\) made in the browser are not in the file`,
        ),
      );
      expect(errors).toEqual([]);
    },
    STEP_TIMEOUT,
  );
});
