import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { PHONE, gotoLesson, horizontalOverflow, launchBrowser, openPage, screenshot } from './browser.js';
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

// Each ready lesson page on its own (steps, scenes, languages, 390 px): tests/e2e/lesson-smoke.test.js.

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
    // a coming lesson, while the course has one (every lesson may be ready), and an id no lesson has
    const coming = lessons.filter((l) => l.status === 'coming').slice(0, 1);
    for (const id of [...coming.map((l) => l.id), 'no-such-lesson']) {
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
