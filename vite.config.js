import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';
import { resolve } from 'node:path';
import { lessonProsePlugin } from './web/content/prose-build.js';
import { contentSecurityPolicyPlugin } from './web/security/content-security-policy.js';
import { coreTableWithoutDocsPlugin } from './web/site-build/core-table-docs.js';
import { threeShaderChunksPlugin } from './web/site-build/three-shader-chunks.js';
import { fontFacesWoff2Only } from './web/site-build/font-faces-woff2.js';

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
  // The lessons' prose is rendered to HTML here, at build time (web/content/prose-build.js).
  // The Content-Security-Policy <meta> of every built page (web/security/content-security-policy.js).
  plugins: [
    lessonProsePlugin({ alias: { '@course-config': courseConfigPath } }),
    contentSecurityPolicyPlugin(),
    // What the built pages do not need (issue 11, page weight): the core table's docs, the GLSL of materials the
    // site never draws with (web/site-build/).
    coreTableWithoutDocsPlugin(),
    threeShaderChunksPlugin(),
  ],
  // KaTeX's fonts as WOFF2 only (web/site-build/font-faces-woff2.js).
  css: { postcss: { plugins: [fontFacesWoff2Only()] } },
  resolve: {
    alias: [
      { find: '@course-config', replacement: courseConfigPath },
      // One KaTeX: markdown-it-texmath's fallback `require('katex')` (never run: markdown.js passes KaTeX as its
      // engine) would otherwise bundle KaTeX's CommonJS build beside the ES one that the site imports (+75 KB gzip).
      {
        find: /^katex$/,
        replacement: fileURLToPath(new URL('./node_modules/katex/dist/katex.mjs', import.meta.url)),
      },
    ],
  },
  build: {
    outDir: fileURLToPath(new URL('./dist/', import.meta.url)),
    emptyOutDir: true,
    // three.js alone is ~200 KB minified even when imported module by module.
    chunkSizeWarningLimit: 900,
    // Fonts stay files, however small (the KaTeX subsets are 3–15 KB): inlined in the CSS, every page would carry
    // them all, used or not.
    assetsInlineLimit: (file) => (file.endsWith('.woff2') ? false : undefined),
    rolldownOptions: {
      input: {
        index: fileURLToPath(new URL('./web/index.html', import.meta.url)),
        lesson: fileURLToPath(new URL('./web/lesson.html', import.meta.url)),
        report: fileURLToPath(new URL('./web/report.html', import.meta.url)),
        grade: fileURLToPath(new URL('./web/grade.html', import.meta.url)),
        converter: fileURLToPath(new URL('./web/converter.html', import.meta.url)),
        // one widget alone, for its end-to-end test (tests/e2e/widgets/)
        widget: fileURLToPath(new URL('./web/widget.html', import.meta.url)),
      },
      // Named vendor chunks, which change rarely and which a browser caches across lessons: three.js (drawing),
      // KaTeX (the widgets' live formulas) and markdown-it (the exercises' text, loaded with the exercise engine).
      // KaTeX and markdown-it apart: a lesson page first loads KaTeX only, the home page neither.
      output: {
        codeSplitting: {
          groups: [
            { name: 'three', test: /node_modules[\\/]three[\\/]/ },
            { name: 'katex', test: /node_modules[\\/]katex[\\/]/ },
            {
              name: 'markdown',
              test: /node_modules[\\/](markdown-it[^\\/]*|linkify-it|mdurl|uc\.micro|entities|punycode\.js)[\\/]/,
            },
          ],
        },
      },
    },
  },
  server: { fs: { allow: [fileURLToPath(new URL('./', import.meta.url))] } },
  preview: { host: '127.0.0.1' },
});
