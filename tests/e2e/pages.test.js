import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  DESKTOP,
  PHONE,
  canvasPixels,
  gotoLesson,
  horizontalOverflow,
  launchBrowser,
  openPage,
  screenshot,
  waitForFrameAfter,
} from './browser.js';
import { lessonAddress, manifest, readyLessons } from './course.js';

const baseUrl = inject('baseUrl');
let browser;
beforeAll(async () => {
  browser = await launchBrowser({ locale: 'fr-FR' });
});
afterAll(() => browser?.close());

describe('the home page', () => {
  it('shows the course map: ready lessons linked, the others listed as coming and not linked', async () => {
    const { page, errors } = await openPage(browser.context);
    await page.goto(baseUrl);
    await page.waitForSelector('.lesson-card');
    const cards = page.locator('.lesson-card');
    expect(await cards.count()).toBe(manifest.lessons.length);
    for (const [i, entry] of manifest.lessons.entries()) {
      const card = cards.nth(i);
      expect(await card.getAttribute('data-lesson')).toBe(entry.id);
      const links = await card.locator('a').count();
      if (entry.status === 'ready') {
        expect(links).toBeGreaterThan(0);
        expect(await card.locator('h3 a').getAttribute('href')).toBe(`./lesson.html?id=${entry.id}`);
      } else {
        expect(links, `${entry.id} is coming: no link, no placeholder page`).toBe(0);
        expect(await card.textContent()).toContain('Bientôt');
      }
    }
    await screenshot(page, 'home-1280x720');
    await page.setViewportSize(PHONE);
    expect(await horizontalOverflow(page)).toBe(0);
    await screenshot(page, 'home-390x844');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe.each(readyLessons().map((l) => [l.id, l.lesson]))('the lesson page %s', (id, lesson) => {
  it('opens with no console error, its steps, contents and prose typeset, and non-blank scenes', async () => {
    const { page, errors } = await openPage(browser.context);
    await page.setViewportSize(DESKTOP);
    await gotoLesson(page, lessonAddress(baseUrl, id));
    expect(await page.locator('section.step').evaluateAll((s) => s.map((e) => e.id))).toEqual(
      lesson.steps.map((s) => s.id),
    );
    expect(await page.locator('.toc a').count()).toBe(lesson.steps.length);
    expect(await page.locator('.step .katex').count()).toBeGreaterThan(0);
    expect(await page.locator('h1').textContent()).toBe(lesson.title.fr);
    await screenshot(page, `${id}-1280x720`);

    const canvases = page.locator('canvas.scene-canvas');
    for (let i = 0; i < (await canvases.count()); i++) {
      const canvas = canvases.nth(i);
      await canvas.scrollIntoViewIfNeeded();
      await waitForFrameAfter(canvas, 0);
      const pixels = await canvasPixels(canvas);
      expect(pixels.drawn / (pixels.width * pixels.height), `canvas ${i} of ${id} is blank`).toBeGreaterThan(
        0.01,
      );
    }
    expect(errors).toEqual([]);
    await page.close();
  });

  it('has no horizontal overflow at 390 px, with scene and text stacked and scenes resized', async () => {
    const { page, errors } = await openPage(browser.context);
    await page.setViewportSize(DESKTOP);
    await gotoLesson(page, lessonAddress(baseUrl, id));
    await page.setViewportSize(PHONE);
    expect(await horizontalOverflow(page)).toBe(0);
    const withWidgets = page.locator('section.step.with-widgets').first();
    if (await withWidgets.count()) {
      const [text, aside] = await Promise.all([
        withWidgets.locator('.step-text').boundingBox(),
        withWidgets.locator('.step-aside').boundingBox(),
      ]);
      expect(aside.y, 'the widgets come below the text').toBeGreaterThanOrEqual(text.y + text.height - 1);
      expect(aside.x + aside.width).toBeLessThanOrEqual(PHONE.width);
    }
    await page.evaluate(() => window.scrollTo(0, 0));
    await screenshot(page, `${id}-390x844`);
    const canvas = page.locator('.widget[data-ready="true"] canvas').first();
    if (await canvas.count()) {
      await canvas.scrollIntoViewIfNeeded();
      await waitForFrameAfter(canvas, 0);
      const pixels = await canvasPixels(canvas);
      const cssWidth = await canvas.evaluate((c) => Math.round(c.clientWidth * window.devicePixelRatio));
      expect(pixels.width, 'the drawing buffer follows the new size').toBe(cssWidth);
      expect(pixels.drawn / (pixels.width * pixels.height)).toBeGreaterThan(0.01);
      await screenshot(page, `${id}-widget-390x844`);
    }
    expect(errors).toEqual([]);
    await page.close();
  });

  it('opens a deep link at its step', async () => {
    const { page } = await openPage(browser.context);
    await page.setViewportSize(DESKTOP);
    const step = lesson.steps[Math.min(3, lesson.steps.length - 1)];
    await gotoLesson(page, lessonAddress(baseUrl, id, step.id));
    const box = await page.locator(`section#${step.id}`).boundingBox();
    expect(box.y).toBeGreaterThanOrEqual(0);
    expect(box.y).toBeLessThan(DESKTOP.height / 3);
    await page.close();
  });
});

describe('lesson navigation', () => {
  const lessons = manifest.lessons;
  it.each(readyLessons().map((l) => l.id))(
    '%s links to the ready lessons around it, and names a coming one',
    async (id) => {
      const { page } = await openPage(browser.context);
      await gotoLesson(page, lessonAddress(baseUrl, id));
      const index = lessons.findIndex((l) => l.id === id);
      const prev = lessons.slice(0, index).findLast((l) => l.status === 'ready');
      const next = lessons[index + 1];
      const nav = page.locator('.lesson-nav');
      expect(await nav.locator('a.prev').count()).toBe(prev ? 1 : 0);
      if (prev) expect(await nav.locator('a.prev').getAttribute('href')).toBe(`./lesson.html?id=${prev.id}`);
      if (next?.status === 'ready')
        expect(await nav.locator('a.next').getAttribute('href')).toBe(`./lesson.html?id=${next.id}`);
      if (next?.status === 'coming') {
        expect(await nav.locator('a.next').count()).toBe(0);
        expect(await nav.locator('.next.coming').textContent()).toContain(next.title.fr);
      }
      await page.close();
    },
  );

  it('shows a clear message, not a placeholder page, for a coming or unknown lesson', async () => {
    const coming = lessons.find((l) => l.status === 'coming');
    for (const id of [coming.id, 'no-such-lesson']) {
      const { page, errors } = await openPage(browser.context);
      await page.goto(lessonAddress(baseUrl, id));
      await page.waitForSelector('.not-found');
      expect(await page.locator('.not-found a').getAttribute('href')).toBe('./index.html');
      expect(await page.locator('canvas').count()).toBe(0);
      expect(errors).toEqual([]);
      await page.close();
    }
  });
});
