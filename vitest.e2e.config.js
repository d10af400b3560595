import { defineConfig } from 'vitest/config';

// End-to-end tests: the built site (dist/, from `vite build`) served by `vite preview`, driven in Debian's
// headless Chromium through playwright-core. The server starts once for all files (tests/e2e/global-setup.js).
// Each file launches its own browser with a fresh profile, so files are independent: two run at once (one per
// core; a browser mostly waits on SwiftShader or on the page, so the pair overlaps well).
export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.test.js'],
    environment: 'node',
    globalSetup: ['tests/e2e/global-setup.js'],
    fileParallelism: true,
    maxWorkers: 2,
    // generous: a slow machine must not fail a test that only waits (a hang still fails)
    testTimeout: 45_000,
    hookTimeout: 30_000,
  },
});
