// A page that holds still (issue 12), on every ready lesson, at 1280 × 720 and 390 × 844: the layout shift score
// (a PerformanceObserver of 'layout-shift', over the load and a read through the whole lesson, the exercises
// opening on the way) stays at most 0.05; a language switch keeps the reader on the same paragraph; a deep link
// lands on its step; on a phone a step's scenes come right after the text that says what to do with them, and
// display formulas fit the screen.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  DESKTOP,
  PHONE,
  gotoLesson,
  horizontalOverflow,
  launchBrowser,
  openPage,
  screenshot,
} from './browser.js';
import { lessonAddress, readyLessons } from './course.js';

const baseUrl = inject('baseUrl');
const LESSONS = readyLessons();
const VIEWPORTS = [
  ['desktop', DESKTOP],
  ['phone', PHONE],
];

let browser;
beforeAll(async () => {
  browser = await launchBrowser({ locale: 'fr-FR' });
});
afterAll(() => browser?.close());

/** Every layout shift the page records from its first byte, without those that follow the reader's input. */
function recordShifts() {
  window.__shifts = [];
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) {
      if (entry.hadRecentInput) continue;
      window.__shifts.push({
        at: Math.round(entry.startTime),
        value: entry.value,
        sources: entry.sources.map(
          (s) => `${s.node?.className ?? s.node?.nodeName} ${s.previousRect.y}→${s.currentRect.y}`,
        ),
      });
    }
  }).observe({ type: 'layout-shift', buffered: true });
}

/** Waits for two frames to be drawn (what the page did has been laid out and painted). */
const twoFrames = (page) =>
  page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));

/** The paragraphs of the lessons' text (not the exercises' statements). */
const PARAGRAPHS = '.step-text .prose > p';

/** Scrolls so that paragraph `index` starts `below` px under the sticky header; @returns its top (px). */
function scrollParagraphTo(page, index, below) {
  return page.evaluate(
    ([selector, i, offset]) => {
      const p = document.querySelectorAll(selector)[i];
      const header = document.querySelector('.site-header').getBoundingClientRect().bottom;
      window.scrollBy({ top: p.getBoundingClientRect().top - header - offset, behavior: 'instant' });
      return p.getBoundingClientRect().top;
    },
    [PARAGRAPHS, index, below],
  );
}
const paragraphTop = (page, index) =>
  page.evaluate(
    ([sel, i]) => document.querySelectorAll(sel)[i].getBoundingClientRect().top,
    [PARAGRAPHS, index],
  );
const paragraphText = (page, index) =>
  page.evaluate(([sel, i]) => document.querySelectorAll(sel)[i].textContent, [PARAGRAPHS, index]);

/**
 * Waits until every exercise panel of the page is mounted (the engine opens when they come near); bringNear: by
 * scrolling to the first of them if none has opened.
 */
async function openAllExercises(page, { bringNear = true } = {}) {
  if ((await page.locator('.step-exercises').count()) === 0) return;
  await page.waitForFunction((near) => {
    const hosts = [...document.querySelectorAll('.step-exercises')];
    if (hosts.every((h) => h.dataset.engine === 'ready')) return true;
    if (near && hosts.every((h) => h.dataset.engine === 'waiting'))
      hosts[0].scrollIntoView({ block: 'center' });
    return false;
  }, bringNear);
}

/** Waits until the page has stopped moving: the scroll position unchanged over 15 frames. */
const settle = (page) =>
  page.evaluate(
    () =>
      new Promise((resolve) => {
        let last = window.scrollY;
        let still = 0;
        const tick = () => {
          still = window.scrollY === last ? still + 1 : 0;
          last = window.scrollY;
          if (still >= 15) resolve();
          else requestAnimationFrame(tick);
        };
        requestAnimationFrame(tick);
      }),
  );

/**
 * Opens a lesson in French with a fresh setting, at `viewport`, with every widget mounted (gotoLesson), or, with
 * `asReader`, as a reader's browser does: the page ready, the widgets near the landing mounted, the others not yet.
 */
async function openLesson(viewport, id, hash = '', { asReader = false } = {}) {
  const { page, errors } = await openPage(browser.context);
  await page.setViewportSize(viewport);
  await page.addInitScript(recordShifts);
  await page.addInitScript(() => localStorage.clear());
  if (asReader) {
    await page.goto(`${lessonAddress(baseUrl, id)}${hash}`);
    await page.waitForSelector('main[data-ready="true"]', { timeout: 30_000 });
  } else await gotoLesson(page, `${lessonAddress(baseUrl, id)}${hash}`);
  return { page, errors };
}

/** On a phone: a step's scenes come right after the text that says what to do with them (all steps checked). */
async function expectScenesAfterTheirTask(page) {
  const steps = await page.$$eval('.step.with-widgets', (sections) =>
    sections.map((section) => {
      const task = [...section.querySelectorAll('.prose > .task')];
      const rest = [...section.querySelectorAll('.prose > :not(.task)')];
      const aside = section.querySelector('.step-aside').getBoundingClientRect();
      const lastTask = task.at(-1)?.getBoundingClientRect();
      return {
        id: section.id,
        tasks: task.length,
        gap: lastTask ? aside.top - lastTask.bottom : null,
        restBelow: rest.every((el) => el.getBoundingClientRect().top >= aside.bottom - 1),
      };
    }),
  );
  expect(steps.length).toBeGreaterThan(0);
  for (const step of steps) {
    expect(step.tasks, step.id).toBeGreaterThan(0);
    expect(step.gap, step.id).toBeGreaterThanOrEqual(0);
    expect(step.gap, step.id).toBeLessThanOrEqual(40);
    expect(step.restBelow, step.id).toBe(true);
  }
}

/** At desktop size: a step's scenes stand beside its text (all steps checked). */
async function expectScenesBesideTheText(page) {
  const beside = await page.$$eval('.step.with-widgets', (sections) =>
    sections.map((s) => {
      const text = s.querySelector('.step-text').getBoundingClientRect();
      const aside = s.querySelector('.step-aside').getBoundingClientRect();
      return aside.left >= text.right && aside.top < text.bottom;
    }),
  );
  expect(beside.length).toBeGreaterThan(0);
  expect(beside.every(Boolean)).toBe(true);
}

/** On a phone, in the page's current language: every display formula fits the screen, none is cut or made small. */
async function expectFormulasFit(page, lang) {
  const cut = await page.$$eval('.prose .katex-display', (displays) =>
    displays
      .filter((d) => d.scrollWidth > d.clientWidth + 1 || d.getBoundingClientRect().right > window.innerWidth)
      .map(
        (d) =>
          `${d.querySelector('annotation')?.textContent.slice(0, 60)} (${d.scrollWidth} > ${d.clientWidth})`,
      ),
  );
  expect(cut, `formulas cut in ${lang}`).toEqual([]);
  // and the text of a formula is not made small: KaTeX's display size stays above the body text's
  const sizes = await page.$eval('.prose .katex-display > .katex', (k) => [
    parseFloat(getComputedStyle(k).fontSize),
    parseFloat(getComputedStyle(document.body).fontSize),
  ]);
  expect(sizes[0], `formula size in ${lang}`).toBeGreaterThan(sizes[1]);
  expect(await horizontalOverflow(page), `overflow in ${lang}`).toBe(0);
}

/**
 * Reads down the lesson a screen at a time, the exercises opening a screen ahead of the reader (in place before the
 * reader gets there: a reader who reads; a fling to the end may arrive first, and see them come), then checks the
 * layout shift score of the load and the read.
 */
async function expectStillOverARead(page, viewport) {
  const height = await page.evaluate(() => document.documentElement.scrollHeight);
  for (let y = 0; y < height; y += Math.round(viewport.height * 0.8)) {
    await page.evaluate((top) => window.scrollTo(0, top), y);
    // a reader reads the screen: what it started loading (the exercises, a screen ahead) arrives meanwhile
    await twoFrames(page);
    await page.waitForFunction(() => !document.querySelector('.step-exercises[data-engine="loading"]'));
    await twoFrames(page);
  }
  if ((await page.locator('.step-exercises').count()) > 0)
    await page.waitForFunction(() =>
      [...document.querySelectorAll('.step-exercises')].every((h) => h.dataset.engine === 'ready'),
    );
  await twoFrames(page);
  const shifts = await page.evaluate(() => window.__shifts);
  const score = shifts.reduce((sum, s) => sum + s.value, 0);
  expect(score, JSON.stringify(shifts.filter((s) => s.value > 0.001))).toBeLessThanOrEqual(0.05);
}

/**
 * A language switch (to English, then back to French) keeps the reader on the paragraph in the middle of the lesson
 * they were reading at the top of the screen; `inEnglish(page)` runs while the page is in English.
 */
async function expectLanguageSwitchKeepsTheParagraph(page, inEnglish = async () => {}) {
  await openAllExercises(page);
  const index = await page.evaluate(
    (sel) => Math.floor(document.querySelectorAll(sel).length / 2),
    PARAGRAPHS,
  );
  const target = await scrollParagraphTo(page, index, 10);
  const frenchText = await paragraphText(page, index);
  for (const lang of ['en', 'fr']) {
    // clicked as a reader clicks it (playwright's click would first scroll the sticky header "into view")
    await page.$eval(`.language-switch button[data-lang="${lang}"]`, (button) => button.click());
    await page.waitForFunction((l) => document.documentElement.lang === l, lang);
    await settle(page);
    const moved = Math.abs((await paragraphTop(page, index)) - target);
    expect(moved, `after switching to ${lang}`).toBeLessThanOrEqual(4);
    if (lang === 'en') await inEnglish(page);
  }
  // back in French, it is the same paragraph (the text was rewritten twice, in place)
  expect(await paragraphText(page, index)).toBe(frenchText);
}

// One page per lesson and size does the read and what can be checked on the same page after it (CI time,
// docs/testing.md): where the scenes stand (on the page as loaded), the layout shift of the load and the read, on a
// phone the formulas in French, then the language switch (on a phone with the formulas checked in English).
describe('at the desktop size', () => {
  it.each(LESSONS.map((l) => l.id))(
    "%s: a step's scenes stand beside its text; layout shift ≤ 0.05 over the load and a read to the end; a language switch keeps the reader on the same paragraph",
    async (id) => {
      const { page, errors } = await openLesson(DESKTOP, id);
      await screenshot(page, `layout-${id}-desktop`);
      await expectScenesBesideTheText(page);
      await expectStillOverARead(page, DESKTOP);
      await expectLanguageSwitchKeepsTheParagraph(page);
      expect(errors).toEqual([]);
      await page.close();
    },
  );
});

describe('on a phone (390 px)', () => {
  it.each(LESSONS.map((l) => l.id))(
    "%s: a step's scenes sit right after the text that says what to do with them; layout shift ≤ 0.05 over the load and a read to the end; every display formula fits the screen, none is cut, in French and English; a language switch keeps the reader on the same paragraph",
    async (id) => {
      const { page, errors } = await openLesson(PHONE, id);
      await screenshot(page, `layout-${id}-phone`);
      await expectScenesAfterTheirTask(page);
      await expectStillOverARead(page, PHONE);
      await expectFormulasFit(page, 'fr');
      await expectLanguageSwitchKeepsTheParagraph(page, (p) => expectFormulasFit(p, 'en'));
      expect(errors).toEqual([]);
      await page.close();
    },
  );
});

describe.each(VIEWPORTS)('at the %s size', (size, viewport) => {
  it.each(LESSONS.map((l) => l.id))(
    '%s: the exercises opening above the reader do not move the text',
    async (id) => {
      const { page } = await openLesson(viewport, id);
      // just after the last exercises, before any has opened: those above open as the reader arrives (a lesson's
      // last steps may have no exercise, and the panels open only when one comes within a screen)
      const index = await page.evaluate((sel) => {
        const paragraphs = [...document.querySelectorAll(sel)];
        const last = [...document.querySelectorAll('.step-exercises')].at(-1);
        const after = paragraphs.findIndex(
          (p) => last && last.compareDocumentPosition(p) & Node.DOCUMENT_POSITION_FOLLOWING,
        );
        return after >= 0 ? after : paragraphs.length - 2;
      }, PARAGRAPHS);
      const target = await scrollParagraphTo(page, index, 10);
      await openAllExercises(page, { bringNear: false });
      await settle(page);
      expect(Math.abs((await paragraphTop(page, index)) - target)).toBeLessThanOrEqual(4);
      await page.close();
    },
  );

  it.each(LESSONS.map((l) => [l.id, l.lesson.steps.at(-1).id]))(
    '%s: a deep link (#%s) lands on its step',
    async (id, stepId) => {
      // as a reader follows the link: mounting every widget at once (as a printout does) is not what a reader's
      // landing meets, and its burst of growth above the step is what scroll anchoring may follow a few px late
      const { page } = await openLesson(viewport, id, `#${stepId}`, { asReader: true });
      // Panels near the step may be opening (the engine arrives when it arrives, later on a loaded machine): the
      // landing is judged once they have, and the page has stopped moving (their own test is the one above).
      await page.waitForFunction(() =>
        [...document.querySelectorAll('.step-exercises')].every((h) => h.dataset.engine !== 'loading'),
      );
      await settle(page);
      await twoFrames(page);
      const { top, header } = await page.evaluate((s) => {
        const step = document.getElementById(s);
        return {
          top: step.getBoundingClientRect().top,
          header: document.querySelector('.site-header').getBoundingClientRect().bottom,
        };
      }, stepId);
      // just below the sticky header (scroll-padding-top), not pushed away by the scenes mounted above it
      expect(top).toBeGreaterThanOrEqual(header - 1);
      expect(top).toBeLessThanOrEqual(header + 30);
      await page.close();
    },
  );
});
