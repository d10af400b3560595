import { defineConfig } from 'vitest/config';

// End-to-end tests: the built site (dist/, from `vite build`) served by `vite preview`, driven in Debian's
// headless Chromium through playwright-core. The server starts once for all files (tests/e2e/global-setup.js);
// files run one after the other (the machine has 2 cores and one browser at a time is enough).
export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.test.js'],
    environment: 'node',
    globalSetup: ['tests/e2e/global-setup.js'],
    fileParallelism: false,
    testTimeout: 20_000,
    hookTimeout: 30_000,
  },
});
