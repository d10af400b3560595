// Accessibility in Chromium: axe-core (injected into the page) finds no serious or critical violation on any page
// (home, every ready lesson in both languages with its exercises open, the class report empty and loaded, every
// widget alone); every slider is named in words with its unit and speaks its value with the unit; reorder items say
// which rotation they are; after a graded answer the focus is on the feedback.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { createRequire } from 'node:module';
import { readdirSync, readFileSync, existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { gotoLesson, launchBrowser, openPage } from './browser.js';
import { findWidget, lessonAddress, readyLessons } from './course.js';
import { loadExerciseEngine } from '../../web/core/exercise-engine.js';
import { detailsJson, gradeClass } from '../../web/grader/gradebook.js';
import { course, studentSubmission } from '../grader/fixtures.js';

const baseUrl = inject('baseUrl');
const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');
const widgetsDir = fileURLToPath(new URL('../../web/widgets/', import.meta.url));
const WIDGET_NAMES = readdirSync(widgetsDir).filter((name) => existsSync(`${widgetsDir}${name}/widget.js`));

let browser;
beforeAll(async () => {
  browser = await launchBrowser({ locale: 'fr-FR' });
});
afterAll(() => browser?.close());

/**
 * axe-core's serious and critical violations on the page as it is now, one line each (rule, element, why).
 * @param {import('playwright-core').Page} page
 */
async function seriousViolations(page) {
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(readFileSync(AXE, 'utf8')); // not addScriptTag: the site's CSP refuses an inline script
  const violations = await page.evaluate(async () => {
    const result = await window.axe.run(document, { resultTypes: ['violations'] });
    return result.violations.map((v) => ({
      id: v.id,
      impact: v.impact,
      nodes: v.nodes.map(
        (n) => `${n.target.join(' ')}: ${n.failureSummary.split('\n').slice(1, 2).join('')}`,
      ),
    }));
  });
  return violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .flatMap((v) => v.nodes.slice(0, 5).map((n) => `${v.impact} ${v.id} — ${n}`));
}

/** Opens a lesson in `lang` with all its exercise panels mounted (the engine opens when they come near). */
async function openLesson(page, id, lang) {
  await gotoLesson(page, lessonAddress(baseUrl, id));
  if ((await page.evaluate(() => document.documentElement.lang)) !== lang) {
    await page.click(`.language-switch button[data-lang="${lang}"]`);
    await page.waitForFunction((l) => document.documentElement.lang === l, lang);
  }
  if ((await page.locator('.step-exercises').count()) > 0) {
    await page.locator('.step-exercises').first().scrollIntoViewIfNeeded();
    await page.waitForFunction(() =>
      [...document.querySelectorAll('.step-exercises')].every((h) => h.dataset.engine === 'ready'),
    );
  }
}

/** Every slider of the page is named in words with its unit and speaks its value with the unit. */
async function expectSlidersSpeak(page) {
  const sliders = await page.$$eval('input[type=range]', (inputs) =>
    inputs.map((input) => ({
      name: input.getAttribute('aria-label') ?? '',
      value: input.getAttribute('aria-valuetext') ?? '',
      number: input.value,
    })),
  );
  expect(sliders.length).toBeGreaterThan(0);
  for (const slider of sliders) {
    // words, not only maths: at least one word of four letters or more ("angle", "coordonnée")
    expect(slider.name, JSON.stringify(slider)).toMatch(/\p{L}{4,}/u);
    if (/, (degrés|degrees)$/.test(slider.name))
      expect(slider.value, JSON.stringify(slider)).toMatch(/^-?[\d.,]+ (degrés|degrees)$/);
    else expect(slider.value, JSON.stringify(slider)).toMatch(/^-?[\d.,]+$/);
  }
  // the angle sliders end with their unit
  expect(sliders.filter((s) => /, (degrés|degrees)$/.test(s.name)).length).toBeGreaterThan(0);
}

describe('axe-core finds no serious or critical violation', () => {
  it.each(['fr', 'en'])('on the home page (%s)', async (lang) => {
    const { page } = await openPage(browser.context);
    await page.goto(baseUrl);
    await page.waitForSelector('.lesson-card');
    if ((await page.evaluate(() => document.documentElement.lang)) !== lang) {
      await page.click(`.language-switch button[data-lang="${lang}"]`);
      await page.waitForFunction((l) => document.documentElement.lang === l, lang);
    }
    expect(await seriousViolations(page)).toEqual([]);
    await page.close();
  });

  const lessonCases = readyLessons().flatMap(({ id }) => [
    [id, 'fr'],
    [id, 'en'],
  ]);
  it.each(lessonCases)(
    // the sliders on the same page (CI time, docs/testing.md): a lesson is loaded once per language for both checks
    'on lesson %s (%s), exercises open; and every slider is named in words with its unit and speaks its value with the unit',
    async (id, lang) => {
      const { page, errors } = await openPage(browser.context);
      await openLesson(page, id, lang);
      expect(await seriousViolations(page)).toEqual([]);
      await expectSlidersSpeak(page);
      // reorder items say which rotation they are, not only their place
      const items = await page.$$eval('.ex-order-item', (els) =>
        els.map((e) => e.getAttribute('aria-label')),
      );
      const spoken =
        lang === 'fr'
          ? /^rotation autour de [xyz] d’angle \S+, facteur \d+ sur \d+/
          : /^rotation about [xyz] by \S+, factor \d+ of \d+/;
      for (const label of items) expect(label).toMatch(spoken);
      expect(errors).toEqual([]);
      await page.close();
      // axe-core over a whole lesson with its panels open is the heaviest check of the suite: room for a slow machine
    },
    120_000,
  );

  it('on the class report, empty and with a class loaded', async () => {
    const { page } = await openPage(browser.context);
    await page.goto(`${baseUrl}report.html`);
    await page.waitForSelector('#grades-file', { state: 'attached' });
    expect(await seriousViolations(page)).toEqual([]);
    const engine = await loadExerciseEngine();
    const c = course();
    const files = [{ 'l1/frame': 'right' }, { 'l1/frame': ['transposed', 'right'], 'l2/order': 'wrong' }].map(
      (plan, i) => ({
        name: `${i}.json`,
        content: JSON.stringify(studentSubmission(engine, c, { id: `s${i}`, name: `Student ${i}` }, plan)),
      }),
    );
    const details = detailsJson(c, gradeClass(engine, c, files, null), engine.version);
    await page.setInputFiles('#grades-file', {
      name: 'details.json',
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify(details)),
    });
    await page.waitForSelector('.report-section, table, svg', { timeout: 10_000 });
    expect(await seriousViolations(page)).toEqual([]);
    await page.close();
  });

  // A widget a ready lesson uses is checked on that lesson's page above, mounted with the lesson's props, in both
  // languages: its own page is checked only when no lesson has it yet (CI's time goes to checks that can differ),
  // and the widget page itself once, with the first widget.
  const widgetPages = [
    ...new Set([WIDGET_NAMES[0], ...WIDGET_NAMES.filter((name) => findWidget(name) === null)]),
  ];
  it.each(widgetPages)('on the widget page of %s', async (name) => {
    const { page } = await openPage(browser.context);
    await page.goto(`${baseUrl}widget.html?${new URLSearchParams({ name, props: '{}', lang: 'fr' })}`);
    await page.waitForSelector('main[data-ready="true"]', { timeout: 10_000 });
    expect(await seriousViolations(page)).toEqual([]);
    await page.close();
  });
});

describe('controls speak what they do', () => {
  it('an Euler angle is named by its angle and axis ("angle φ autour de z"), in the page language', async () => {
    const { page } = await openPage(browser.context);
    await page.goto(
      `${baseUrl}widget.html?${new URLSearchParams({ name: 'euler-explorer', props: '{"sequence":"ZYZ"}', lang: 'en' })}`,
    );
    await page.waitForSelector('main[data-ready="true"]');
    const names = await page.$$eval('.angles input[type=range]', (inputs) =>
      inputs.map((i) => i.getAttribute('aria-label')),
    );
    expect(names[0]).toBe('angle φ about z (angle 1 of the sequence), degrees');
    expect(names[1]).toBe('angle θ about y′ (angle 2 of the sequence), degrees');
    const value = await page.$eval('.angles input[type=range]', (i) => i.getAttribute('aria-valuetext'));
    expect(value).toMatch(/^-?[\d.]+ degrees$/);
    await page.close();
  });

  it('after a graded answer the focus is on the feedback', async () => {
    const { page } = await openPage(browser.context);
    await openLesson(page, readyLessons()[0].id, 'fr');
    // a numeric exercise answered with zeros: graded (wrong or right), never lost
    const panel = page.locator('.exercise', { has: page.locator('input.ex-box') }).first();
    const boxes = panel.locator('input.ex-box');
    for (let i = 0; i < (await boxes.count()); i++) await boxes.nth(i).fill('0');
    await panel.locator('.ex-check').click();
    await page.waitForFunction(
      (el) => ['correct', 'partial', 'wrong'].includes(el.querySelector('.ex-feedback').dataset.verdict),
      await panel.elementHandle(),
    );
    expect(await page.evaluate(() => document.activeElement?.className)).toBe('ex-feedback');
    expect(await panel.evaluate((el) => el.contains(document.activeElement))).toBe(true);
    await page.close();
  });
});
