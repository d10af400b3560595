import { chromium } from 'playwright-core';
import { onTestFinished } from 'vitest';
import { mkdtemp, mkdir, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

/** Debian's Chromium with the flags that work headless here (without the networking ones it floods a closed network). */
export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--enable-unsafe-swiftshader',
];

export const DESKTOP = { width: 1280, height: 720 };
export const PHONE = { width: 390, height: 844 };
export const SCREENSHOTS = fileURLToPath(new URL('../../test-output/screenshots/', import.meta.url));

/**
 * A fresh browser profile (its own temporary folder, so its own empty localStorage).
 * @param {{ locale?: string }} [options] locale: what navigator.languages says
 * @returns {Promise<{ context: import('playwright-core').BrowserContext, close: () => Promise<void> }>}
 */
export async function launchBrowser({ locale = 'fr-FR' } = {}) {
  const profile = await mkdtemp(join(tmpdir(), 'm3d-e2e-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: CHROMIUM_ARGS,
    viewport: DESKTOP,
    locale,
    acceptDownloads: true,
  });
  return {
    context,
    async close() {
      await context.close();
      await rm(profile, { recursive: true, force: true });
    },
  };
}

/**
 * A new page that records console errors, uncaught exceptions, failed requests and HTTP errors.
 * @param {import('playwright-core').BrowserContext} context
 * @returns {Promise<{ page: import('playwright-core').Page, errors: string[] }>}
 */
export async function openPage(context) {
  const page = await context.newPage();
  const errors = [];
  // Any Content-Security-Policy violation fails the test that opened the page (docs/security.md): the page reports
  // each one as a console error, which lands in `errors` too.
  const violations = [];
  await page.addInitScript(() =>
    document.addEventListener('securitypolicyviolation', (e) =>
      console.error(
        `CSP violation: ${e.violatedDirective} refused ${e.blockedURI || 'inline code'} (${e.sourceFile}:${e.lineNumber})`,
      ),
    ),
  );
  try {
    onTestFinished(() => {
      if (violations.length && !page.allowCspViolations)
        throw new Error(`Content-Security-Policy violated:\n${violations.join('\n')}`);
    });
  } catch {
    // opened in a beforeAll: no test to fail here, the violations are in `errors`
  }
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(`console: ${message.text()}`);
    if (/^CSP violation|Content Security Policy/.test(message.text())) violations.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(`exception: ${error.message}`));
  // A request cut short because the test navigated on (net::ERR_ABORTED) is not the page's fault; a missing file
  // is a 404 response, caught below.
  page.on('requestfailed', (request) => {
    if (request.failure()?.errorText !== 'net::ERR_ABORTED') errors.push(`request failed: ${request.url()}`);
  });
  page.on('response', (response) => {
    if (response.status() >= 400) errors.push(`HTTP ${response.status()}: ${response.url()}`);
  });
  return { page, errors };
}

/**
 * Opens a lesson page and waits until every widget is mounted (those of steps far below included).
 * @param {import('playwright-core').Page} page
 * @param {string} url
 */
export async function gotoLesson(page, url) {
  await page.goto(url);
  // generous: a loaded machine may take long to draw; a page that never gets ready still fails
  await page.waitForSelector('main[data-ready="true"]', { timeout: 30_000 });
  // A step's widgets mount when the reader nears it (issue 11); a printout mounts them all, as the tests want them.
  await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
  await page.waitForFunction(() => !document.querySelector('.step-aside:not([data-widgets="ready"])'), null, {
    timeout: 30_000,
  });
}

/**
 * What the WebGL canvas shows, read back with readPixels (the renderer keeps its drawing buffer): how many pixels
 * differ from the background, and a digest of all of them to tell two pictures apart.
 * @param {import('playwright-core').Locator} canvas
 * @returns {Promise<{ frames: number, width: number, height: number, drawn: number, digest: string }>}
 */
export async function canvasPixels(canvas) {
  return canvas.evaluate((element) => {
    const gl = element.getContext('webgl2') ?? element.getContext('webgl');
    const width = gl.drawingBufferWidth;
    const height = gl.drawingBufferHeight;
    const pixels = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    const background = [pixels[0], pixels[1], pixels[2]];
    let drawn = 0;
    let hash = 2166136261;
    for (let i = 0; i < pixels.length; i += 4) {
      const off =
        Math.abs(pixels[i] - background[0]) +
        Math.abs(pixels[i + 1] - background[1]) +
        Math.abs(pixels[i + 2] - background[2]);
      if (off > 24) drawn++;
      hash = Math.imul(hash ^ (pixels[i] + 7 * pixels[i + 1] + 31 * pixels[i + 2]), 16777619);
    }
    return {
      frames: Number(element.dataset.frames),
      width,
      height,
      drawn,
      digest: (hash >>> 0).toString(16),
    };
  });
}

/**
 * Waits until the scene has drawn more than `frames` frames.
 * @param {import('playwright-core').Locator} canvas
 * @param {number} frames
 */
export async function waitForFrameAfter(canvas, frames) {
  await canvas
    .page()
    .waitForFunction(
      ([element, n]) => Number(element.dataset.frames) > n,
      [await canvas.elementHandle(), frames],
      { timeout: 5_000 },
    );
}

/**
 * Resolves once every animation frame asked for before the call has run: a scene draws in the animation frame after
 * its request (web/scene/scene-view.js), so a frame count read after this is not about to change by itself. Tests that
 * check that nothing is drawn while idle read their starting count after this, never after a fixed wait.
 * @param {import('playwright-core').Page} page
 */
export function afterPendingFrames(page) {
  return page.evaluate(
    () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
  );
}

/**
 * Resizes the window and resolves once the page has laid itself out at the new size: the window reports the width,
 * and two animation frames have passed, so the resize observers of the first (the scenes', the widgets') have run.
 * @param {import('playwright-core').Page} page @param {{ width: number, height: number }} viewport
 */
export async function resizeTo(page, viewport) {
  await page.setViewportSize(viewport);
  await page.waitForFunction((width) => window.innerWidth === width, viewport.width);
  await afterPendingFrames(page);
}

/**
 * Resolves once the page's IntersectionObservers have seen `element` leave the window (the scenes' observers were made
 * before this one, so they have been told first): the condition to wait for after scrolling a scene away.
 * @param {import('playwright-core').Locator} element
 */
export async function whenOffScreen(element) {
  await element.evaluate(
    (target) =>
      new Promise((resolve) => {
        const observer = new IntersectionObserver(([entry]) => {
          if (entry.isIntersecting) return;
          observer.disconnect();
          resolve();
        });
        observer.observe(target);
      }),
  );
}

/** @param {import('playwright-core').Page} page @param {string} name file name without extension */
export async function screenshot(page, name) {
  await mkdir(SCREENSHOTS, { recursive: true });
  await page.screenshot({ path: join(SCREENSHOTS, `${name}.png`), fullPage: false });
}

/**
 * How many px the page is wider than the window, once layout has settled. Right after a resize, a loaded machine may
 * not yet have run the layout and resize observers that fit the page to the new width, so the count is read again
 * until it is 0 or `timeout` ms have passed; a real overflow still comes back, with the elements that stick out
 * written to the test's output so that a failure names its cause.
 * @param {import('playwright-core').Page} page @param {{ timeout?: number }} [options]
 * @returns {Promise<number>}
 */
export async function horizontalOverflow(page, { timeout = 3_000 } = {}) {
  const read = () =>
    page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
  const until = Date.now() + timeout;
  let overflow = await read();
  while (overflow > 0 && Date.now() < until) {
    await page.waitForTimeout(100);
    overflow = await read();
  }
  if (overflow > 0) console.error(`overflow of ${overflow} px by`, await elementsStickingOut(page));
  return overflow;
}

/** The outermost elements whose right edge passes the window's, as `tag.class` with that edge, for a failure report. */
function elementsStickingOut(page) {
  return page.evaluate(() => {
    const width = document.documentElement.clientWidth;
    const out = [...document.body.querySelectorAll('*')].filter(
      (element) => element.getBoundingClientRect().right > width + 1,
    );
    return out
      .filter((element) => !out.includes(element.parentElement))
      .slice(0, 10)
      .map(
        (e) =>
          `${e.tagName.toLowerCase()}.${[...e.classList].join('.')} → ${Math.round(e.getBoundingClientRect().right)}`,
      );
  });
}

/**
 * Adds a style sheet to the page as a constructed sheet (CSSOM), which the site's Content-Security-Policy allows,
 * where playwright's addStyleTag adds an inline <style> that the policy refuses.
 * @param {import('playwright-core').Page} page @param {string} css
 */
export function addStyleSheet(page, css) {
  return page.evaluate((text) => {
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(text);
    document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
  }, css);
}
