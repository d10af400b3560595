// Saved state survives anything (web/state/salvage.js, storage-notice.js), in Chromium: a corrupt, truncated, older
// or newer copy in localStorage, a full quota and disabled storage. Each time the page opens, works, and says what
// it kept; a full quota never loses the last good state.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { gotoLesson, launchBrowser, openPage, screenshot, PHONE, horizontalOverflow } from './browser.js';
import { lessonAddress, readyLessons } from './course.js';
import { STATE_SCHEMA_VERSION, emptyState } from '../../web/state/schema.js';

const baseUrl = inject('baseUrl');
const KEY = 'mouvements-3d/state';
const { id: lessonId, lesson } = readyLessons()[0];
const [firstStep, secondStep] = lesson.steps.map((s) => s.id);
let browser;
beforeAll(async () => {
  browser = await launchBrowser({ locale: 'en-GB' });
});
afterAll(() => browser?.close());

/** A state with the first step understood and the second one damaged (not a step id). */
function progress({ damaged = false } = {}) {
  const state = emptyState();
  state.lessons[lessonId] = {
    lastStep: firstStep,
    understood: damaged ? [firstStep, 42] : [firstStep],
    widgets: {},
    answers: {},
    updatedAt: 1,
  };
  return state;
}

/** Opens the home page with `text` in localStorage before any script of the page runs. */
async function openWith(text, { init } = {}) {
  const opened = await openPage(browser.context);
  await opened.page.addInitScript(
    ([key, value]) => {
      if (sessionStorage.getItem('seeded')) return;
      sessionStorage.setItem('seeded', '1');
      localStorage.clear();
      if (value !== null) localStorage.setItem(key, value);
    },
    [KEY, text],
  );
  if (init) await opened.page.addInitScript(init);
  await opened.page.goto(baseUrl);
  await opened.page.waitForSelector('.lesson-card');
  return opened;
}

const notice = (page) => page.locator('.storage-notice');
const stored = (page) => page.evaluate((key) => localStorage.getItem(key), KEY);

describe('the page opens on whatever storage holds, and says what it kept', () => {
  it('a damaged copy: keeps the sound parts, sets the original aside, says so', async () => {
    const text = JSON.stringify(progress({ damaged: true }));
    const { page, errors } = await openWith(text);
    await expect.poll(() => notice(page).getAttribute('data-status')).toBe('repaired');
    expect(await notice(page).textContent()).toMatch(
      /1 lesson\(s\) and 0 exercise\(s\) were kept, 1 unreadable part/,
    );
    expect(await page.evaluate((key) => localStorage.getItem(`${key}/unreadable`), KEY)).toBe(text);
    expect(JSON.parse(await stored(page)).lessons[lessonId].understood).toEqual([firstStep]);
    const card = page.locator(`.lesson-card[data-lesson="${lessonId}"] progress`);
    expect(await card.getAttribute('value')).toBe('1');
    await screenshot(page, 'state-repaired-desktop');
    await page.setViewportSize(PHONE);
    expect(await horizontalOverflow(page)).toBe(0);
    await screenshot(page, 'state-repaired-phone');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a truncated or foreign copy: starts afresh, keeps the original aside, says so', async () => {
    const whole = JSON.stringify(progress());
    for (const text of [whole.slice(0, whole.length - 7), '{"hello":"world"}', '\u0000garbage']) {
      const { page, errors } = await openWith(text);
      await expect.poll(() => notice(page).getAttribute('data-status')).toBe('unreadable');
      expect(await page.evaluate((key) => localStorage.getItem(`${key}/unreadable`), KEY)).toBe(text);
      // the page works: ticking a step is saved
      await gotoLesson(page, lessonAddress(baseUrl, lessonId));
      await page.locator(`#${secondStep} .understood input`).check();
      await page.goto(baseUrl);
      await expect
        .poll(async () => JSON.parse(await stored(page)).lessons[lessonId].understood)
        .toEqual([secondStep]);
      expect(errors).toEqual([]);
      await page.close();
    }
  });

  it('an older schema: upgraded, nothing to say', async () => {
    const old = { ...progress(), schema: 1 };
    delete old.student;
    const { page, errors } = await openWith(JSON.stringify(old));
    expect(await page.locator(`.lesson-card[data-lesson="${lessonId}"] progress`).getAttribute('value')).toBe(
      '1',
    );
    expect(await notice(page).isHidden()).toBe(true);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a newer version’s copy: left untouched whatever the page does, and said', async () => {
    const newer = JSON.stringify({ ...progress(), schema: STATE_SCHEMA_VERSION + 1, future: true });
    const { page, errors } = await openWith(newer);
    await expect.poll(() => notice(page).getAttribute('data-status')).toBe('newer');
    await gotoLesson(page, lessonAddress(baseUrl, lessonId));
    await expect.poll(() => notice(page).getAttribute('data-status')).toBe('newer');
    await page.locator(`#${secondStep} .understood input`).check();
    await page.goto(baseUrl);
    await page.waitForSelector('.lesson-card');
    expect(await stored(page)).toBe(newer);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('storage that cannot be written', () => {
  it('a full quota: the last good state stays stored, the page says so, and writes once there is room', async () => {
    const good = JSON.stringify(progress());
    // Fill the origin's quota, leaving no room for a bigger state.
    const { page, errors } = await openWith(good);
    await page.evaluate(() => {
      const chunk = 'x'.repeat(256 * 1024);
      for (let i = 0; ; i++) {
        try {
          localStorage.setItem(`filler/${i}`, chunk);
        } catch {
          for (let size = 128 * 1024; size >= 16; size /= 2)
            try {
              localStorage.setItem(`filler/small/${size}`, 'x'.repeat(size));
            } catch {
              /* smaller next */
            }
          return;
        }
      }
    });
    await gotoLesson(page, lessonAddress(baseUrl, lessonId));
    const before = await stored(page);
    expect(JSON.parse(before).lessons[lessonId].understood).toEqual([firstStep]);
    await page.locator(`#${secondStep} .understood input`).check();
    await page.evaluate(() => window.dispatchEvent(new Event('pagehide')));
    await expect.poll(() => notice(page).getAttribute('data-status')).toBe('full');
    expect(await notice(page).textContent()).toMatch(/storage is full/);
    expect(await stored(page)).toBe(before);
    await screenshot(page, 'state-full-desktop');
    // room again: the next change writes everything, and the notice goes
    await page.evaluate(() =>
      Object.keys(localStorage)
        .filter((k) => k.startsWith('filler/'))
        .forEach((k) => localStorage.removeItem(k)),
    );
    await page.locator(`#${firstStep} .understood input`).uncheck();
    await page.evaluate(() => window.dispatchEvent(new Event('pagehide')));
    await expect.poll(() => notice(page).isHidden()).toBe(true);
    expect(JSON.parse(await stored(page)).lessons[lessonId].understood).toEqual([secondStep]);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('disabled storage (private mode): the page works from memory and says so', async () => {
    const { page, errors } = await openWith(null, {
      init: () => {
        Object.defineProperty(window, 'localStorage', {
          get() {
            throw new DOMException('The operation is insecure.', 'SecurityError');
          },
        });
      },
    });
    await expect.poll(() => notice(page).getAttribute('data-status')).toBe('unavailable');
    await gotoLesson(page, lessonAddress(baseUrl, lessonId));
    await page.locator(`#${firstStep} .understood input`).check();
    expect(await page.locator(`#${firstStep} .understood input`).isChecked()).toBe(true);
    expect(errors).toEqual([]);
    await page.close();
  });
});
