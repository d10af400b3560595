import { afterAll, beforeAll, expect, inject, it } from 'vitest';
import { join } from 'node:path';
import {
  launchBrowser,
  DESKTOP,
  PHONE,
  SCREENSHOTS,
  canvasPixels,
  horizontalOverflow,
  openPage,
  resizeTo,
  screenshot,
  waitForFrameAfter,
} from '../browser.js';
import { STRINGS } from '../../../web/i18n/strings.js';

/**
 * What every widget's end-to-end test needs: its page (web/widget.html, the widget alone, mounted by the same host as
 * on a lesson page, with the props the test gives) and the helpers that drive it and read it.
 */

export const deg = (d) => (d * Math.PI) / 180;

/** Angles (radians) compared with angles in degrees modulo 360° (the core wraps into (−180°, 180°]). */
export const expectSameAngles = (core, actualRad, expectedDeg) =>
  actualRad.forEach((a, i) => expect(core.wrapAngle(a - deg(expectedDeg[i]))).toBeCloseTo(0, 6));

/**
 * What every widget's test file sets up: one browser for the file (a fresh French profile), and `open(options)`, the
 * widget alone on its page with the props a lesson gives it (options.props replaces them).
 * @param {string} name the widget
 * @param {object} props
 * @returns {{ open: (options?: object) => ReturnType<typeof openWidget>, readonly context: any, baseUrl: string }}
 */
export function widgetTestbed(name, props) {
  const baseUrl = inject('baseUrl');
  let browser;
  beforeAll(async () => {
    browser = await launchBrowser({ locale: 'fr-FR' });
  });
  afterAll(() => browser?.close());
  return {
    baseUrl,
    get context() {
      return browser.context;
    },
    open: (options = {}) => openWidget(browser.context, baseUrl, name, { props, ...options }),
  };
}

/**
 * Opens `widget.html` with one widget and waits until it is mounted and has drawn.
 * @param {import('playwright-core').BrowserContext} context
 * @param {string} baseUrl
 * @param {string} name the widget
 * @param {{ props?: object, saved?: object, lang?: 'fr'|'en', viewport?: { width: number, height: number } }} [options]
 */
export async function openWidget(
  context,
  baseUrl,
  name,
  { props = {}, saved, lang = 'fr', viewport = DESKTOP } = {},
) {
  const { page, errors } = await openPage(context);
  await page.setViewportSize(viewport);
  const query = new URLSearchParams({ name, props: JSON.stringify(props), lang });
  if (saved !== undefined) query.set('saved', JSON.stringify(saved));
  await page.goto(`${baseUrl}widget.html?${query}`);
  await page.waitForSelector('main[data-ready]', { timeout: 10_000 });
  expect(await page.locator('main').getAttribute('data-ready'), `${name} mounted`).toBe('true');
  const widget = page.locator(`.widget[data-widget="${name}"]`);
  const canvas = widget.locator('canvas').first();
  // a widget without a scene (a calculator and its plot) has no frame to wait for
  if (await canvas.count()) await waitForFrameAfter(canvas, 0);
  return { page, errors, widget, canvas };
}

/** What the widget saved last (the page shows every save in main[data-saved]). */
export async function lastSaved(page) {
  return JSON.parse((await page.locator('main').getAttribute('data-saved')) ?? 'null');
}

/** Switches the widget page's language, as the site's language switch does on a lesson page. */
export async function switchLanguage(page, lang) {
  await page.locator('#widget-lang').selectOption(lang);
  await page.waitForFunction((l) => document.documentElement.lang === l, lang);
}

/** The JSON of a readout's data attribute. */
export const json = async (locator, attribute = 'data-values') =>
  JSON.parse(await locator.getAttribute(attribute));

export const expectClose = (actual, expected, digits = 12) => {
  expect(actual).toHaveLength(expected.length);
  actual.forEach((value, i) => expect(value, `entry ${i}`).toBeCloseTo(expected[i], digits));
};

/** a number as the French readouts print it */
export const fr = (value, digits = 3) => {
  let text = value.toFixed(digits);
  if (/^-0\.?0*$/.test(text)) text = text.slice(1);
  return text.replace('.', ',').replace('-', '−');
};

/** A coordinate or angle field of a widget, by its data-angle name. */
export const field = (widget, name) => widget.locator(`[data-angle="${name}"] input[type=text]`).first();

/** Types degrees into the numeric field of the angle input named `name` (data-angle), French style. */
export async function setAngle(widget, name, degrees) {
  await field(widget, name).fill(String(degrees).replace('.', ','));
}

/** The three Euler angles (degrees) the widget's fields show. */
export async function anglesOf(widget, names = ['angle-1', 'angle-2', 'angle-3']) {
  const values = [];
  for (const name of names) values.push(Number((await field(widget, name).inputValue()).replace(',', '.')));
  return values;
}

/** Waits for a frame after `before` and checks that the picture changed and is not blank. */
export async function pictureChanges(canvas, before) {
  await waitForFrameAfter(canvas, before.frames);
  const after = await canvasPixels(canvas);
  expect(after.digest, 'the picture changed').not.toBe(before.digest);
  expect(after.drawn / (after.width * after.height), 'the scene is drawn').toBeGreaterThan(0.01);
  return after;
}

/** Runs `action`, then waits for a new frame and checks that the picture changed. */
export async function expectPictureChange(canvas, action, what) {
  const before = await canvasPixels(canvas);
  await action();
  await waitForFrameAfter(canvas, before.frames);
  const after = await canvasPixels(canvas);
  expect(after.digest, `the picture changes: ${what}`).not.toBe(before.digest);
  expect(after.drawn / (after.width * after.height), 'not blank').toBeGreaterThan(0.01);
}

/**
 * The widget at both sizes: nothing overflows, no interface key shows instead of its text, and screenshots of the
 * page and of the widget alone (test-output/screenshots/widget-<name>-*.png).
 */
export async function checkSizes(page, widget, name) {
  for (const [size, viewport] of [
    ['1280x720', DESKTOP],
    ['390x844', PHONE],
  ]) {
    await resizeTo(page, viewport);
    expect(await horizontalOverflow(page), `overflow at ${size}`).toBeLessThanOrEqual(0);
    const text = await widget.innerText();
    expect(
      Object.keys(STRINGS).filter((key) => text.includes(key)),
      'keys shown instead of text',
    ).toEqual([]);
    await screenshot(page, `widget-${name}-${size}`);
    await widget.screenshot({ path: join(SCREENSHOTS, `widget-${name}-alone-${size}.png`) });
  }
  await page.setViewportSize(DESKTOP);
}

/** Waits until the canvas has drawn a frame since `before` was read, then returns its pixels. */
export async function pixelsAfter(canvas, before) {
  await waitForFrameAfter(canvas, before.frames);
  return canvasPixels(canvas);
}

/**
 * The check every widget's test file runs: it mounts with no error, fits 1280 and 390 px, shows no key instead of its
 * text, follows the language switch to English (its title changes), and its scene draws in both.
 * @param {() => Promise<{ page: any, errors: string[], widget: any, canvas: any }>} open
 * @param {string} name
 */
export function itFitsBothSizesAndLanguages(open, name) {
  it('fits 1280 and 390 px and speaks French and English, no key shown; screenshots', async () => {
    const { page, errors, widget, canvas } = await open();
    const titleFr = await widget.locator('.widget-title').textContent();
    expect(titleFr.length).toBeGreaterThan(0);
    await checkSizes(page, widget, name);
    await switchLanguage(page, 'en');
    expect(await widget.locator('.widget-title').textContent(), 'the title follows the language').not.toBe(
      titleFr,
    );
    const text = await widget.innerText();
    expect(
      Object.keys(STRINGS).filter((key) => text.includes(key)),
      'keys shown instead of text',
    ).toEqual([]);
    // The last resize cleared the drawing buffer; the next frame, which a loaded machine may delay, redraws it, if
    // the scene is on screen (a tall widget may have left it above the view).
    if (await canvas.count()) await canvas.scrollIntoViewIfNeeded();
    await expect
      .poll(
        async () => {
          if (!(await canvas.count())) return 1; // no scene to draw
          const pixels = await canvasPixels(canvas);
          return pixels.drawn / (pixels.width * pixels.height);
        },
        { message: 'drawn in English too', timeout: 5_000 },
      )
      .toBeGreaterThan(0.01);
    expect(errors).toEqual([]);
    await page.close();
  });
}
