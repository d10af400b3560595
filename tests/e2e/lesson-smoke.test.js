import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  DESKTOP,
  PHONE,
  canvasPixels,
  gotoLesson,
  horizontalOverflow,
  launchBrowser,
  openPage,
  resizeTo,
  screenshot,
  waitForFrameAfter,
} from './browser.js';
import { lessonAddress, readyLessons } from './course.js';
import { STRINGS } from '../../web/i18n/strings.js';

// The smoke test every ready lesson of lessons/manifest.json passes, so that a new lesson gets it for free: every
// step opens, no console error, every widget mounts and every scene draws, nothing overflows at 390 px, and no
// interface key shows instead of its text, in French or in English. What each widget does is its own test
// (tests/e2e/widgets/<name>.test.js); this checks that a lesson puts them together.

const baseUrl = inject('baseUrl');
let browser;
beforeAll(async () => {
  browser = await launchBrowser({ locale: 'fr-FR' });
});
afterAll(() => browser?.close());

/** The namespaces of the interface keys (`euler.`, `gimbal.`…): a word shaped like `<namespace>.<name>` is a key. */
const namespaces = [...new Set(Object.keys(STRINGS).map((key) => key.split('.')[0]))];
const keyShaped = new RegExp(`\\b(?:${namespaces.join('|')})\\.[a-z]\\w*\\b`, 'g');

/** The keys the page shows instead of their text (a key t() does not know comes back as itself). */
async function keysShown(page) {
  const text = await page.locator('main').innerText();
  return [...new Set(text.match(keyShaped) ?? [])];
}

async function everySceneDraws(page, id) {
  const canvases = page.locator('canvas.scene-canvas');
  const count = await canvases.count();
  for (let i = 0; i < count; i++) {
    const canvas = canvases.nth(i);
    await canvas.scrollIntoViewIfNeeded();
    // A scene scrolled back into view may first get a WebGL context back (the page holds a few at a time): read
    // its pixels only once it has one, or reading would create a context on the canvas before the scene does.
    await expect
      .poll(() => canvas.getAttribute('data-context'), {
        timeout: 5_000,
        message: `canvas ${i} of ${id} live`,
      })
      .toBe('live');
    await expect
      .poll(
        async () => {
          const pixels = await canvasPixels(canvas);
          return pixels.drawn / (pixels.width * pixels.height);
        },
        { timeout: 5_000, message: `canvas ${i} of ${id} is blank` },
      )
      .toBeGreaterThan(0.01);
  }
  return count;
}

describe.each(readyLessons().map((l) => [l.id, l.lesson]))('the lesson %s', (id, lesson) => {
  let page;
  let errors;
  const widgetCount = lesson.steps.reduce((n, step) => n + (step.widgets?.length ?? 0), 0);
  // The page is opened by a deep link to a step (its fourth, or its last), so that the one load checks the landing too.
  const linked = lesson.steps[Math.min(3, lesson.steps.length - 1)];

  beforeAll(async () => {
    ({ page, errors } = await openPage(browser.context));
    await page.setViewportSize(DESKTOP);
    await page.goto(baseUrl);
    await page.evaluate(() => localStorage.clear()); // the lesson as a student first sees it, in French
    await gotoLesson(page, lessonAddress(baseUrl, id, linked.id));
  });
  afterAll(() => page?.close());

  it('opens at the step its deep link names, with its steps in order, contents, prose typeset, and every widget mounted', async () => {
    const box = await page.locator(`section#${linked.id}`).boundingBox();
    expect(box.y, `#${linked.id} is scrolled to`).toBeGreaterThanOrEqual(0);
    expect(box.y, `#${linked.id} is scrolled to`).toBeLessThan(DESKTOP.height / 3);
    expect(await page.locator('section.step').evaluateAll((s) => s.map((e) => e.id))).toEqual(
      lesson.steps.map((s) => s.id),
    );
    expect(await page.locator('.toc a').count()).toBe(lesson.steps.length);
    expect(await page.locator('.step .katex').count()).toBeGreaterThan(0);
    expect(await page.locator('h1').textContent()).toBe(lesson.title.fr);
    expect(await page.locator('.widget').count()).toBe(widgetCount);
    expect(await page.locator('.widget[data-ready="true"]').count(), 'widgets mounted').toBe(widgetCount);
    expect(await page.locator('.widget-error').count(), 'widgets that failed').toBe(0);
    await page.evaluate(() => window.scrollTo(0, 0));
    await screenshot(page, `${id}-1280x720`);
  });

  it('opens every step from the contents', async () => {
    for (const step of lesson.steps) {
      await page.locator(`.toc a[href$="#${step.id}"]`).evaluate((link) => link.click());
      await page.waitForFunction((s) => window.location.hash === `#${s}`, step.id);
      const box = await page.locator(`section#${step.id}`).boundingBox();
      expect(box.height, `${step.id} is shown`).toBeGreaterThan(0);
      expect(Math.abs(box.y), `${step.id} is scrolled to`).toBeLessThan(DESKTOP.height / 3);
    }
  });

  it('draws every scene, and shows no key instead of its text, in French', async () => {
    const scenes = await everySceneDraws(page, id);
    expect(scenes).toBeGreaterThanOrEqual(widgetCount > 0 ? 1 : 0);
    expect(await keysShown(page)).toEqual([]);
  });

  it('switches to English: title, prose and every widget, with no key shown', async () => {
    await page.locator('.language-switch button[data-lang="en"]').click();
    await page.waitForFunction(() => document.documentElement.lang === 'en');
    await page.waitForFunction(
      (title) => document.querySelector('h1')?.textContent === title,
      lesson.title.en,
    );
    expect(await keysShown(page)).toEqual([]);
    await everySceneDraws(page, id);
  });

  it('fits 390 px: no horizontal overflow, task text then widgets, scenes resized and drawn', async () => {
    await resizeTo(page, PHONE);
    expect(await horizontalOverflow(page)).toBe(0);
    for (const step of await page.locator('section.step.with-widgets').all()) {
      // on a phone the widgets follow the paragraphs that say what to do with them (web/app/step-task.js)
      const [task, aside] = await Promise.all([
        step.locator('.prose > .task').last().boundingBox(),
        step.locator('.step-aside').boundingBox(),
      ]);
      expect(aside.y, 'the widgets come below the task text').toBeGreaterThanOrEqual(
        task.y + task.height - 1,
      );
      expect(aside.x + aside.width).toBeLessThanOrEqual(PHONE.width);
    }
    const canvas = page.locator('.widget[data-ready="true"] canvas').first();
    if (await canvas.count()) {
      await canvas.scrollIntoViewIfNeeded();
      await waitForFrameAfter(canvas, 0);
      // The ResizeObserver answers in a later rendering step, and the next frame redraws the resized buffer; a loaded
      // machine may delay both, so the test waits for them rather than for a fixed time. A scene that gave its context
      // back has a fresh canvas, which must not be read before its renderer exists.
      const fitAndDrawn = async () => {
        if ((await canvas.getAttribute('data-context')) !== 'live')
          return { followsWidth: false, drawn: false };
        const pixels = await canvasPixels(canvas);
        const cssWidth = await canvas.evaluate((c) => Math.round(c.clientWidth * window.devicePixelRatio));
        return {
          followsWidth: pixels.width === cssWidth,
          drawn: pixels.drawn / (pixels.width * pixels.height) > 0.01,
        };
      };
      await expect
        .poll(fitAndDrawn, {
          message: 'the drawing buffer follows the new size and is drawn',
          timeout: 5_000,
        })
        .toEqual({ followsWidth: true, drawn: true });
    }
    await page.evaluate(() => window.scrollTo(0, 0));
    await screenshot(page, `${id}-390x844`);
    await page.setViewportSize(DESKTOP);
  });

  it('logged no console error, exception or failed request', () => {
    expect(errors).toEqual([]);
  });
});
