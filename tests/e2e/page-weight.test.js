import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { fileURLToPath } from 'node:url';
import { launchBrowser } from './browser.js';
import { readyLessons } from './course.js';
import { serveStatic } from '../../bench/static-server.mjs';
import { measurePageLoad } from '../../bench/page-load-measure.mjs';

// What a page loads when first opened (issue 11): the lessons' prose comes as HTML rendered at build time, so the
// home page loads no Markdown or TeX renderer and a lesson page no markdown-it until an exercise opens. The chunks
// are named in vite.config.js (katex, markdown, three). The built site is served by the gzipping static server of
// the page-load benchmark, so the bytes are those a reader's browser receives; timings are the benchmark's job.

// The byte budget of a lesson page as first loaded, every ready lesson of lessons/manifest.json, gzipped bytes on
// the wire. The goal is 350 KB; measured 2026-12-15 after the third page-weight session: 332–362 KB, then,
// with lesson 7's core (every page loads it), 345.8–374.1 KB (frames-cosine 374.1, euler-angles 368.6, rodrigues
// 359.4, rotation-space 349.2, quaternions 353.5, slerp 345.8, dual-quaternions 350.9; docs/benchmarks.md, "Page
// load"). The test holds what was reached, so that a heavy import creeping back (KaTeX's JS, every widget of the
// lesson, a whole font, three.js's every shader) fails it; lower it as the page gets lighter, down to the goal.
const LESSON_BUDGET_KB = 375;

const dist = process.env.E2E_DIST ?? fileURLToPath(new URL('../../dist/', import.meta.url));
const chunk = (name) => new RegExp(`/assets/${name}-[\\w-]+\\.js$`);
const loaded = (load, pattern) => load.resources.filter((r) => pattern.test(r.url)).map((r) => r.url);

let browser;
let server;
beforeAll(async () => {
  [browser, server] = await Promise.all([launchBrowser({ locale: 'fr-FR' }), serveStatic(dist)]);
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
});

describe('page weight', () => {
  it('the home page loads neither markdown-it, nor KaTeX, nor three.js, nor WebAssembly, and shows the summaries', async () => {
    const load = await measurePageLoad(browser.context, `${server.url}index.html`, {
      inspect: (page) =>
        page.$$eval('.lesson-card.ready .summary', (els) => els.map((el) => el.textContent.trim().length)),
    });
    expect(loaded(load, chunk('(markdown|katex|three)'))).toEqual([]);
    expect(loaded(load, /\.wasm$/)).toEqual([]);
    expect(load.inspected.length).toBe(readyLessons().length);
    for (const length of load.inspected) expect(length).toBeGreaterThan(20);
    // gzipped: 58 KB when measured; far below what the Markdown stack alone weighed (195 KB)
    expect(load.bytes).toBeLessThan(120 * 1024);
  });

  for (const { id, lesson } of readyLessons()) {
    it(`lesson ${id} arrives as HTML with its formulas typeset, without markdown-it, KaTeX's JS or the exercise engine, under ${LESSON_BUDGET_KB} KB`, async () => {
      const load = await measurePageLoad(browser.context, `${server.url}lesson.html?id=${id}`, {
        scene: true,
        inspect: (page) =>
          page.evaluate(() => ({
            formulas: document.querySelectorAll('.prose .katex').length,
            errors: document.querySelectorAll('.prose .katex-error').length,
            engine: [...document.querySelectorAll('.step-exercises')].map((el) => el.dataset.engine),
            captions: document.querySelectorAll('.widget math.tex').length,
            pending: document.querySelectorAll('.tex-pending').length,
          })),
      });
      expect(load.bytes / 1024, 'KB transferred').toBeLessThan(LESSON_BUDGET_KB);
      expect(loaded(load, chunk('(markdown|katex|tex-katex)'))).toEqual([]);
      // the widgets' captions are MathML made in the page (web/content/tex-mathml.js), none left for KaTeX
      if ((lesson.steps[0].widgets ?? []).length > 0) expect(load.inspected.captions).toBeGreaterThan(0);
      expect(load.inspected.pending).toBe(0);
      expect(loaded(load, /exercise-engine/)).toEqual([]);
      expect(load.inspected.engine.every((state) => state === 'waiting')).toBe(true);
      expect(load.inspected.formulas).toBeGreaterThan(10);
      expect(load.inspected.errors).toBe(0);
      expect(load.firstSceneMs).toBeGreaterThan(0);
      // The compressible files came gzipped: one file, three.js, weighs ~580 KB as it is.
      expect(load.resources.find((r) => chunk('three').test(r.url)).bytes).toBeLessThan(200 * 1024);
    });
  }

  const lastWithWidgets = (lesson) => lesson.steps.findLast((step) => (step.widgets ?? []).length > 0);
  it.each(
    readyLessons()
      .filter(({ lesson }) => lesson.steps.filter((s) => (s.widgets ?? []).length > 0).length > 1)
      .map(({ id, lesson }) => [id, lastWithWidgets(lesson).id]),
  )('lesson %s mounts a far step’s widgets (#%s) only when the reader comes near', async (id, stepId) => {
    const page = await browser.context.newPage();
    try {
      await page.goto(`${server.url}lesson.html?id=${id}`);
      await page.waitForSelector('main[data-ready="true"]');
      const aside = page.locator(`section#${stepId} .step-aside`);
      expect(await aside.getAttribute('data-widgets')).toBe('waiting');
      expect(await aside.locator('.widget').count()).toBe(0);
      await page.evaluate((s) => document.getElementById(s).scrollIntoView({ block: 'start' }), stepId);
      await page.waitForFunction((s) => {
        const el = document.querySelector(`section#${s} .step-aside`);
        return el.dataset.widgets === 'ready' && el.querySelector('.widget[data-ready="true"]');
      }, stepId);
      expect(await page.locator(`section#${stepId} .widget-error`).count()).toBe(0);
    } finally {
      await page.close();
    }
  });
});
