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

  for (const { id } of readyLessons()) {
    it(`lesson ${id} arrives as HTML with its formulas typeset, without markdown-it or the exercise engine`, async () => {
      const load = await measurePageLoad(browser.context, `${server.url}lesson.html?id=${id}`, {
        scene: true,
        inspect: (page) =>
          page.evaluate(() => ({
            formulas: document.querySelectorAll('.prose .katex').length,
            errors: document.querySelectorAll('.prose .katex-error').length,
            engine: [...document.querySelectorAll('.step-exercises')].map((el) => el.dataset.engine),
          })),
      });
      expect(loaded(load, chunk('markdown'))).toEqual([]);
      expect(loaded(load, /exercise-engine/)).toEqual([]);
      expect(load.inspected.engine.every((state) => state === 'waiting')).toBe(true);
      expect(load.inspected.formulas).toBeGreaterThan(10);
      expect(load.inspected.errors).toBe(0);
      expect(load.firstSceneMs).toBeGreaterThan(0);
      // The compressible files came gzipped: one file, three.js, weighs ~580 KB as it is.
      expect(load.resources.find((r) => chunk('three').test(r.url)).bytes).toBeLessThan(200 * 1024);
    });
  }
});
