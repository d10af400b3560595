import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { DESKTOP, gotoLesson, launchBrowser, openPage } from './browser.js';
import { lessonAddress, readyLessons } from './course.js';

// The display formulas ($$…$$) of the lesson prose must fit the text column at the desktop size: a formula wider
// than the column scrolls sideways, which students miss. A long formula is split over lines in the .md source
// (aligned, gathered), never shrunk.

const baseUrl = inject('baseUrl');
let browser;
beforeAll(async () => {
  browser = await launchBrowser({ locale: 'fr-FR' });
});
afterAll(() => browser?.close());

/**
 * The display formulas wider than their box, as "step: width > box: text".
 * @param {import('playwright-core').Page} page
 * @returns {Promise<string[]>}
 */
async function overflowingFormulas(page) {
  await page.evaluate(() => document.fonts.ready);
  return page
    .locator('.katex-display')
    .evaluateAll((elements) =>
      elements
        .filter((e) => e.scrollWidth > e.clientWidth + 1)
        .map(
          (e) =>
            `${e.closest('section.step')?.id || '?'}: ${e.scrollWidth} px > ${e.clientWidth} px: ${
              e.querySelector('annotation')?.textContent ?? e.textContent
            }`,
        ),
    );
}

describe.each(readyLessons().map((l) => [l.id, l.lesson]))('the display formulas of %s', (id, lesson) => {
  it.each(['fr', 'en'])('fit the text column at 1280×720 in %s', async (lang) => {
    const { page, errors } = await openPage(browser.context);
    await page.setViewportSize(DESKTOP);
    await gotoLesson(page, lessonAddress(baseUrl, id));
    if ((await page.evaluate(() => document.documentElement.lang)) !== lang) {
      await page.click(`.language-switch button[data-lang="${lang}"]`);
      await page.waitForFunction((l) => document.documentElement.lang === l, lang);
    }
    await page.waitForFunction(
      (title) => document.querySelector('h1')?.textContent === title,
      lesson.title[lang],
    );
    expect(await page.locator('.step .katex-display').count()).toBeGreaterThan(0);
    const cut = await overflowingFormulas(page);
    expect(cut, `display formulas wider than the column in ${id} (${lang}):\n${cut.join('\n')}`).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });
});
