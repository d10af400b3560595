import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { readFile, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gotoLesson, launchBrowser, openPage } from './browser.js';
import { findWidget, lessonAddress, readyLessons } from './course.js';

const baseUrl = inject('baseUrl');
let browser;
beforeAll(async () => {
  // An English browser: the course must start in English, then remember French once chosen.
  browser = await launchBrowser({ locale: 'en-US' });
});
afterAll(() => browser?.close());

describe('the language', () => {
  it('defaults to the browser language, switches on every page, and is remembered after reload', async () => {
    const { page, errors } = await openPage(browser.context);
    await page.goto(baseUrl);
    await page.waitForSelector('.lesson-card');
    expect(await page.locator('#map-title').textContent()).toBe('Course map');
    expect(await page.getAttribute('html', 'lang')).toBe('en');

    await page.click('.language-switch button[data-lang="fr"]');
    await page.waitForFunction(() => document.querySelector('#map-title')?.textContent === 'Plan du cours');
    expect(await page.getAttribute('.language-switch button[data-lang="fr"]', 'aria-pressed')).toBe('true');
    await page.reload();
    await page.waitForSelector('.lesson-card');
    expect(await page.locator('#map-title').textContent()).toBe('Plan du cours');
    expect(await page.getAttribute('html', 'lang')).toBe('fr');

    const { id, lesson } = readyLessons()[0];
    await gotoLesson(page, lessonAddress(baseUrl, id));
    expect(await page.locator('h1').textContent()).toBe(lesson.title.fr);
    const frenchStep = await page.locator('section.step h2 .step-title').first().textContent();
    await page.click('.language-switch button[data-lang="en"]');
    await page.waitForFunction(
      (title) => document.querySelector('h1')?.textContent === title,
      lesson.title.en,
    );
    expect(await page.locator('section.step h2 .step-title').first().textContent()).not.toBe(frenchStep);
    expect(await page.locator('.toc summary').textContent()).toBe('Contents');
    // the widgets follow: their labels, and the decimal point of their readouts
    const place = findWidget('frame-rotation');
    expect(place, 'a ready lesson uses frame-rotation').not.toBeNull();
    {
      const widget = page.locator(`#${place.stepId} .widget[data-widget="frame-rotation"]`);
      expect(await widget.locator('.widget-title').textContent()).toBe('Turn frame 1 against frame 0');
      expect(await widget.locator('td').first().textContent()).toMatch(/^−?\d\.\d{3}$/);
    }
    await page.reload();
    await page.waitForSelector('main[data-ready="true"]');
    expect(await page.locator('h1').textContent()).toBe(lesson.title.en);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('the saved state', () => {
  const place = findWidget('frame-rotation');

  it('keeps the controls, the steps understood and the resume point across a reload', async () => {
    const { page, errors } = await openPage(browser.context);
    await page.goto(baseUrl);
    await page.evaluate(() => localStorage.clear());
    await gotoLesson(page, lessonAddress(baseUrl, place.lessonId, place.stepId));
    const widget = page.locator(`#${place.stepId} .widget[data-widget="frame-rotation"]`);
    await widget.locator('[data-angle="turn"] input[type=text]').fill('55');
    const matrix = await widget.locator('table.matrix').getAttribute('data-values');
    await page.locator(`#${place.stepId} .understood input`).check();

    await page.reload();
    await page.waitForSelector('main[data-ready="true"]');
    expect(await widget.locator('[data-angle="turn"] input[type=text]').inputValue()).toBe('55');
    expect(await widget.locator('table.matrix').getAttribute('data-values')).toBe(matrix);
    expect(await page.locator(`#${place.stepId} .understood input`).isChecked()).toBe(true);

    await page.goto(baseUrl);
    const card = page.locator(`.lesson-card[data-lesson="${place.lessonId}"]`);
    await card.locator('progress').waitFor();
    expect(await card.locator('progress').getAttribute('value')).toBe('1');
    expect(await card.locator('a.button').getAttribute('href')).toMatch(
      new RegExp(`id=${place.lessonId}#[a-z-]+$`),
    );
    expect(errors).toEqual([]);
    await page.close();
  });

  it('exports the whole state to a file and imports it back; a bad file is refused and changes nothing', async () => {
    const { page, errors } = await openPage(browser.context);
    await page.goto(baseUrl);
    await page.waitForSelector('#state-panel button[data-action="export"]');
    const saved = await page.evaluate(() => localStorage.getItem('mouvements-3d/state'));
    // what the previous test typed, written when its page was left
    const widgetKey = `${place.stepId}/${place.index}`;
    expect(JSON.stringify(JSON.parse(saved).lessons[place.lessonId].widgets[widgetKey])).toContain('55');

    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.click('#state-panel button[data-action="export"]'),
    ]);
    const exported = JSON.parse(await readFile(await download.path(), 'utf8'));
    expect(exported.format).toBe('mouvements-3d-state');
    expect(exported.lessons).toEqual(JSON.parse(saved).lessons);

    await page.evaluate(() => localStorage.clear());
    await page.reload();
    const card = page.locator(`.lesson-card[data-lesson="${place.lessonId}"]`);
    await card.locator('progress').waitFor();
    expect(await card.locator('progress').getAttribute('value')).toBe('0');

    const bad = join(tmpdir(), `m3d-bad-${process.pid}.json`);
    await writeFile(bad, JSON.stringify({ format: 'something-else', lessons: 3 }));
    await page.setInputFiles('#state-panel input[type=file]', bad);
    await page.waitForSelector('.state-message.error');
    expect(await page.locator('.state-message').textContent()).toMatch(/refused|refusé/);
    expect(await card.locator('progress').getAttribute('value')).toBe('0');

    const good = join(tmpdir(), `m3d-good-${process.pid}.json`);
    await writeFile(good, JSON.stringify(exported));
    await page.setInputFiles('#state-panel input[type=file]', good);
    await page.waitForSelector('.state-message.ok');
    await page.locator(`.lesson-card[data-lesson="${place.lessonId}"] progress[value="1"]`).waitFor();
    const restored = JSON.parse(await page.evaluate(() => localStorage.getItem('mouvements-3d/state')));
    expect(restored.lessons).toEqual(exported.lessons);

    await gotoLesson(page, lessonAddress(baseUrl, place.lessonId, place.stepId));
    const widget = page.locator(`#${place.stepId} .widget[data-widget="frame-rotation"]`);
    expect(await widget.locator('[data-angle="turn"] input[type=text]').inputValue()).toBe('55');

    // erasing asks first, then starts afresh
    await page.goto(baseUrl);
    page.once('dialog', (dialog) => dialog.accept());
    await page.click('#state-panel button[data-action="reset"]');
    await page.waitForSelector('.state-message.ok');
    await page.locator(`.lesson-card[data-lesson="${place.lessonId}"] progress[value="0"]`).waitFor();
    expect(
      JSON.parse(await page.evaluate(() => localStorage.getItem('mouvements-3d/state'))).lessons,
    ).toEqual({});
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('two tabs and a busy page', () => {
  const place = findWidget('frame-rotation');

  it('writes a burst of forty slider moves to storage once, after they stop, and loses none', async () => {
    const { page, errors } = await openPage(browser.context);
    await page.addInitScript(() => {
      window.__stateWrites = 0;
      const setItem = Storage.prototype.setItem;
      Storage.prototype.setItem = function (key, value) {
        if (key === 'mouvements-3d/state') window.__stateWrites += 1;
        return setItem.call(this, key, value);
      };
    });
    await gotoLesson(page, lessonAddress(baseUrl, place.lessonId, place.stepId));
    const selector = `#${place.stepId} .widget[data-widget="frame-rotation"] [data-angle="turn"] input[type=range]`;
    // Forty moves in one task, as a fast drag delivers them: no write may happen in between (the old store wrote
    // forty times), and they are written together once the page is quiet.
    const { before, during, value } = await page.evaluate((selector) => {
      const slider = document.querySelector(selector);
      const before = window.__stateWrites;
      for (let i = 0; i < 40; i++) {
        slider.value = String(Number(slider.value) + 1);
        slider.dispatchEvent(new Event('input', { bubbles: true }));
      }
      return { before, during: window.__stateWrites - before, value: slider.value };
    }, selector);
    expect(during).toBe(0);
    await page.waitForFunction((before) => window.__stateWrites > before, before);
    const saved = JSON.parse(await page.evaluate(() => localStorage.getItem('mouvements-3d/state')));
    expect(JSON.stringify(saved.lessons[place.lessonId].widgets[`${place.stepId}/${place.index}`])).toContain(
      value,
    );
    await page.reload();
    await page.waitForSelector('main[data-ready="true"]');
    expect(await page.locator(selector).inputValue()).toBe(value);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('loses nothing when two tabs of a lesson are open: each tab’s “understood” survives the other’s', async () => {
    const { id, lesson } = readyLessons()[0];
    const [first, second] = lesson.steps.map((s) => s.id);
    const tabs = [await openPage(browser.context), await openPage(browser.context)];
    await tabs[0].page.goto(baseUrl);
    await tabs[0].page.evaluate(() => localStorage.clear());
    for (const { page } of tabs) await gotoLesson(page, lessonAddress(baseUrl, id));
    const tick = (page, stepId) => page.locator(`#${stepId} .understood input`).check();
    await tick(tabs[0].page, first);
    await tabs[0].page.evaluate(() => document.dispatchEvent(new Event('visibilitychange'))); // visible: no write
    await tick(tabs[1].page, second);
    // both tabs are left (each writes what it holds), then the lesson is opened afresh
    for (const { page } of tabs) await page.goto(baseUrl);
    const { page, errors } = await openPage(browser.context);
    await gotoLesson(page, lessonAddress(baseUrl, id));
    expect(await page.locator(`#${first} .understood input`).isChecked()).toBe(true);
    expect(await page.locator(`#${second} .understood input`).isChecked()).toBe(true);
    const saved = JSON.parse(await page.evaluate(() => localStorage.getItem('mouvements-3d/state')));
    expect([...saved.lessons[id].understood].sort()).toEqual([first, second].sort());
    expect([...errors, ...tabs.flatMap((t) => t.errors)]).toEqual([]);
    for (const t of [...tabs, { page }]) await t.page.close();
  });
});
