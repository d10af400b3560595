// The class report, as an instructor uses it: open the grader's details.json, read the charts and
// the misconceptions' explanations, switch language; a wrong file gets a message.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { DESKTOP, PHONE, horizontalOverflow, launchBrowser, openPage, screenshot } from './browser.js';
import { loadExerciseEngine } from '../../web/core/exercise-engine.js';
import { detailsJson, gradeClass } from '../../web/grader/gradebook.js';
import { course, studentSubmission } from '../grader/fixtures.js';

const baseUrl = inject('baseUrl');
let browser;
let details;
beforeAll(async () => {
  browser = await launchBrowser({ locale: 'en-GB' });
  const engine = await loadExerciseEngine();
  const c = course();
  const plans = [
    { 'l1/frame': 'right', 'l1/quat': 'right', 'l2/order': 'right' },
    { 'l1/frame': ['transposed', 'transposed'], 'l2/order': 'wrong' },
    { 'l1/frame': ['transposed', 'right'], 'l1/quat': 'wrong' },
  ];
  const files = plans.map((plan, i) => ({
    name: `${i}.json`,
    content: JSON.stringify(studentSubmission(engine, c, { id: `s${i}`, name: `Student ${i}` }, plan)),
  }));
  details = detailsJson(c, gradeClass(engine, c, files, null), engine.version);
});
afterAll(() => browser?.close());

async function openReport(page, content) {
  await page.goto(`${baseUrl}report.html`);
  await page.setInputFiles('#grades-file', {
    name: 'details.json',
    mimeType: 'application/json',
    buffer: Buffer.from(content),
  });
}

describe('the class report', () => {
  it('draws the distribution, success rates and misconceptions, with explanations, in both languages', async () => {
    const { page, errors } = await openPage(browser.context);
    await openReport(page, JSON.stringify(details));
    await page.waitForSelector('#report-body table');
    const summary = await page.textContent('.report-summary');
    expect(summary).toContain('3 student(s) graded out of 4 points');
    const rows = page.locator('#succ + table tbody tr');
    expect(await rows.count()).toBe(3);
    expect(await rows.nth(0).textContent()).toContain('l1/frame');
    expect(await rows.nth(0).textContent()).toMatch(/67 %/);
    const misconceptions = await page.textContent('.misconception-list');
    expect(misconceptions).toContain('transposed');
    expect(misconceptions).toContain('3 times');
    // The explanation comes from lessons/misconceptions.json, not a bare code.
    expect(await page.textContent('.explanation')).not.toMatch(/no explanation/);
    await screenshot(page, 'report-desktop-en');
    await page.click('button[data-lang="fr"]');
    expect(await page.textContent('h1')).toBe('Rapport de classe');
    expect(await page.textContent('.report-summary')).toContain('3 étudiant(s)');
    await page.setViewportSize(PHONE);
    expect(await horizontalOverflow(page)).toBe(0);
    await screenshot(page, 'report-phone-fr');
    await page.setViewportSize(DESKTOP);
    expect(errors).toEqual([]);
  });

  it('refuses a file that is not the grader’s output, with a message', async () => {
    const { page, errors } = await openPage(browser.context);
    await openReport(page, '{"not": "grades"}');
    await page.waitForSelector('.report-message:not(:empty)');
    expect(await page.textContent('.report-message')).toMatch(
      /not a details\.json|n’est pas un details\.json/,
    );
    await page.setInputFiles('#grades-file', {
      name: 'x.json',
      mimeType: 'application/json',
      buffer: Buffer.from('{oops'),
    });
    await page.waitForFunction(() =>
      /JSON/.test(document.querySelector('.report-message')?.textContent ?? ''),
    );
    expect(await page.locator('#report-body table').count()).toBe(0);
    // a student's submission opened by mistake: named as such, in the page's language
    await page.click('button[data-lang="fr"]');
    await page.setInputFiles('#grades-file', {
      name: 'e001.json',
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify({ format: 'mouvements-3d/submission', version: 1 })),
    });
    await page.waitForFunction(() =>
      /remise d’un étudiant/.test(document.querySelector('.report-message')?.textContent ?? ''),
    );
    expect(errors).toEqual([]);
  });

  it('lists the records to look at: erased progress, missing attempts, attempts after the solution', async () => {
    const engine = await loadExerciseEngine();
    const c = course();
    const erased = studentSubmission(
      engine,
      c,
      { id: 'r1', name: 'Rose' },
      { 'l1/frame': ['wrong', 'right'] },
    );
    erased.history = { gradedAttempts: 6, resets: ['2026-12-01T08:00:00.000Z'] };
    erased.exercises[0].solutionShownAt = '2026-12-01T09:00:30Z';
    const honest = studentSubmission(engine, c, { id: 'h1' }, { 'l1/frame': 'right' });
    const files = [erased, honest].map((x, i) => ({ name: `${i}.json`, content: JSON.stringify(x) }));
    const { page, errors } = await openPage(browser.context);
    await openReport(
      page,
      JSON.stringify(detailsJson(c, gradeClass(engine, c, files, null), engine.version)),
    );
    await page.waitForSelector('#recs');
    // the page keeps the language chosen before (French in the test above): English first, then French
    await page.click('button[data-lang="en"]');
    await page.waitForFunction(() => document.querySelector('#recs')?.textContent === 'Records to look at');
    const items = page.locator('.report-records li');
    expect(await items.count()).toBe(1);
    expect(await items.first().textContent()).toBe(
      'Rose (r1) — progress erased or replaced 1 time(s); 4 graded attempt(s) made in the browser missing from the file; l1/frame: 1 attempt(s) after the solution, not counted',
    );
    await page.locator('#recs').scrollIntoViewIfNeeded();
    await screenshot(page, 'report-records-desktop');
    await page.click('button[data-lang="fr"]');
    await page.waitForFunction(() => document.querySelector('#recs')?.textContent === 'Relevés à examiner');
    expect(await items.first().textContent()).toContain('progression effacée ou remplacée 1 fois ; ');
    await page.setViewportSize(PHONE);
    expect(await horizontalOverflow(page)).toBe(0);
    await page.locator('#recs').scrollIntoViewIfNeeded();
    await screenshot(page, 'report-records-phone-fr');
    await page.setViewportSize(DESKTOP);
    expect(errors).toEqual([]);
  });
});
