// Print, reduced motion and the favicon, in Chromium. Printed (emulateMedia print), a lesson shows its prose, its
// formulas and a still picture of each scene, and no control; with prefers-reduced-motion the step player moves
// by whole steps only; every page links the course's SVG favicon.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { gotoLesson, launchBrowser, openPage } from './browser.js';
import { lessonAddress, readyLessons } from './course.js';

const baseUrl = inject('baseUrl');
let browser;
beforeAll(async () => {
  browser = await launchBrowser({ locale: 'fr-FR' });
});
afterAll(() => browser?.close());

describe('printed', () => {
  it.each(readyLessons().map((l) => l.id))(
    '%s: prose, formulas and a still of each scene, no controls',
    async (id) => {
      const { page, errors } = await openPage(browser.context);
      await gotoLesson(page, lessonAddress(baseUrl, id));
      const scenes = await page.locator('.scene-box').count();
      expect(scenes).toBeGreaterThan(0);
      await page.emulateMedia({ media: 'print' });
      await page.waitForFunction(
        (n) => [...document.querySelectorAll('img.scene-still')].filter((img) => img.complete).length === n,
        scenes,
      );
      const printed = await page.evaluate(() => {
        const shown = (el) => el.getClientRects().length > 0 && getComputedStyle(el).visibility !== 'hidden';
        const controls = [
          ...document.querySelectorAll('input, button, select, textarea, .toc, .site-header'),
        ];
        return {
          controlsShown: controls.filter(shown).map((el) => el.outerHTML.slice(0, 80)),
          canvasesShown: [...document.querySelectorAll('canvas')].filter(shown).length,
          stillsShown: [...document.querySelectorAll('img.scene-still')].filter(
            (img) => shown(img) && img.getBoundingClientRect().height > 50,
          ).length,
          prose: [...document.querySelectorAll('.step-text .prose > p')].filter(shown).length,
          formulas: [...document.querySelectorAll('.prose .katex')].filter(shown).length,
        };
      });
      expect(printed.controlsShown).toEqual([]);
      expect(printed.canvasesShown).toBe(0);
      expect(printed.stillsShown).toBe(scenes);
      expect(printed.prose).toBeGreaterThan(5);
      expect(printed.formulas).toBeGreaterThan(5);
      // a still is a picture of the scene, not a blank: many pixels differ from its corner's colour
      const drawn = await page.$$eval('img.scene-still', (images) =>
        images.map((img) => {
          const canvas = document.createElement('canvas');
          canvas.width = img.naturalWidth;
          canvas.height = img.naturalHeight;
          const context = canvas.getContext('2d');
          context.drawImage(img, 0, 0);
          const { data } = context.getImageData(0, 0, canvas.width, canvas.height);
          let differ = 0;
          for (let i = 0; i < data.length; i += 4)
            if (
              Math.abs(data[i] - data[0]) +
                Math.abs(data[i + 1] - data[1]) +
                Math.abs(data[i + 2] - data[2]) >
              24
            )
              differ++;
          return differ / (data.length / 4);
        }),
      );
      for (const fraction of drawn) expect(fraction).toBeGreaterThan(0.01);
      await page.emulateMedia({ media: 'screen' });
      expect(await page.locator('img.scene-still').first().isVisible()).toBe(false);
      expect(errors).toEqual([]);
      await page.close();
    },
  );
});

describe('with prefers-reduced-motion', () => {
  async function playedProgress(reducedMotion) {
    const { page } = await openPage(browser.context);
    await page.emulateMedia({ reducedMotion });
    await page.goto(
      `${baseUrl}widget.html?${new URLSearchParams({ name: 'intrinsic-extrinsic', props: '{}' })}`,
    );
    await page.waitForSelector('main[data-ready="true"]');
    const player = page.locator('.step-player');
    await page.evaluate(() => {
      const el = document.querySelector('.step-player');
      window.__progress = [];
      new MutationObserver(() => window.__progress.push(el.dataset.progress)).observe(el, {
        attributes: true,
        attributeFilter: ['data-progress'],
      });
    });
    const steps = await page.evaluate(() =>
      Number(document.querySelector('.step-status').textContent.match(/\d+/g).at(-1)),
    );
    await page.locator('.step-player button[data-action=play]').click();
    await page.waitForFunction(
      ([el, n]) => el.dataset.progress === String(n) && el.dataset.playing === 'false',
      [await player.elementHandle(), steps],
      { timeout: 20_000 },
    );
    const seen = await page.evaluate(() => window.__progress);
    await page.close();
    return { seen, steps };
  }

  it('the step player moves by whole steps, one after the other, to the end', async () => {
    const { seen, steps } = await playedProgress('reduce');
    const values = [...new Set(seen.map(Number))];
    expect(values.every(Number.isInteger), seen.join(' ')).toBe(true);
    // from the start (0), each whole step in turn
    expect(values).toEqual(Array.from({ length: steps + 1 }, (_, i) => i));
  });

  it('without it, the same play moves smoothly (frames between the steps)', async () => {
    const { seen } = await playedProgress('no-preference');
    expect(seen.map(Number).some((p) => !Number.isInteger(p))).toBe(true);
  });
});

describe('the favicon', () => {
  it.each([
    'index.html',
    'lesson.html?id=' + readyLessons()[0].id,
    'report.html',
    'widget.html?name=frame-handedness',
  ])('%s links the course favicon, an SVG', async (path) => {
    const { page } = await openPage(browser.context);
    await page.goto(baseUrl + path);
    const href = await page.$eval('link[rel="icon"]', (link) => link.href);
    expect(href).toMatch(/\.svg$/);
    const response = await page.request.get(href);
    expect(response.status()).toBe(200);
    const svg = await response.text();
    expect(svg).toMatch(/^<svg[\s\S]*<\/svg>\s*$/);
    expect(svg).toContain('#1f5fd6'); // drawn for the course: its frame's axes
    await page.close();
  });
});
