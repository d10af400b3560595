import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';
import { resolve } from 'node:path';

// The site's pages live in web/ (vite's root); lessons/ sits beside it and is imported as data
// (JSON, Markdown and C++ as raw text), so the build is one static folder that needs no network.
const webRoot = fileURLToPath(new URL('./web/', import.meta.url));
// The course configuration the site is built with (README: Running a course): course.json, or the
// file COURSE_CONFIG names.
export const courseConfigPath = process.env.COURSE_CONFIG
  ? resolve(process.env.COURSE_CONFIG)
  : fileURLToPath(new URL('./course.json', import.meta.url));

export default defineConfig({
  root: webRoot,
  // Relative asset URLs: the built site works from any static server and any sub-path.
  base: './',
  publicDir: false,
  resolve: { alias: { '@course-config': courseConfigPath } },
  build: {
    outDir: fileURLToPath(new URL('./dist/', import.meta.url)),
    emptyOutDir: true,
    // three.js alone is ~200 KB minified even when imported module by module.
    chunkSizeWarningLimit: 900,
    rolldownOptions: {
      input: {
        index: fileURLToPath(new URL('./web/index.html', import.meta.url)),
        lesson: fileURLToPath(new URL('./web/lesson.html', import.meta.url)),
        report: fileURLToPath(new URL('./web/report.html', import.meta.url)),
        // one widget alone, for its end-to-end test (tests/e2e/widgets/)
        widget: fileURLToPath(new URL('./web/widget.html', import.meta.url)),
      },
      // Named vendor chunks: three.js (drawing) and the text stack (markdown-it + KaTeX) change rarely and are
      // shared by both pages, so a browser caches them across lessons.
      output: {
        codeSplitting: {
          groups: [
            { name: 'three', test: /node_modules[\\/]three[\\/]/ },
            {
              name: 'text',
              test: /node_modules[\\/](katex|markdown-it[^\\/]*|linkify-it|mdurl|uc\.micro|entities|punycode\.js)[\\/]/,
            },
          ],
        },
      },
    },
  },
  server: { fs: { allow: [fileURLToPath(new URL('./', import.meta.url))] } },
  preview: { host: '127.0.0.1' },
});
