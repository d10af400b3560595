import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

// The site's pages live in web/ (vite's root); lessons/ sits beside it and is imported as data
// (JSON, Markdown and C++ as raw text), so the build is one static folder that needs no network.
const webRoot = fileURLToPath(new URL('./web/', import.meta.url));

export default defineConfig({
  root: webRoot,
  // Relative asset URLs: the built site works from any static server and any sub-path.
  base: './',
  publicDir: false,
  build: {
    outDir: fileURLToPath(new URL('./dist/', import.meta.url)),
    emptyOutDir: true,
    // three.js alone is ~200 KB minified even when imported module by module.
    chunkSizeWarningLimit: 900,
    rolldownOptions: {
      input: {
        index: fileURLToPath(new URL('./web/index.html', import.meta.url)),
        lesson: fileURLToPath(new URL('./web/lesson.html', import.meta.url)),
      },
    },
  },
  server: { fs: { allow: [fileURLToPath(new URL('./', import.meta.url))] } },
  preview: { host: '127.0.0.1' },
});
