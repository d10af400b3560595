import { defineConfig } from 'vitest/config';

// Unit suites in node: the core through its WebAssembly build, lessons data, site logic, grader.
export default defineConfig({
  test: {
    include: ['tests/**/*.test.js'],
    exclude: ['tests/e2e/**', 'node_modules/**'],
    environment: 'node',
  },
});
