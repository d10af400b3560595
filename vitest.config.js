import { defineConfig } from 'vitest/config';
import { courseConfigPath } from './vite.config.js';

// Unit suites in node: the core through its WebAssembly build, lessons data, site logic, grader.
export default defineConfig({
  resolve: { alias: { '@course-config': courseConfigPath } },
  test: {
    include: ['tests/**/*.test.js'],
    exclude: ['tests/e2e/**', 'node_modules/**'],
    environment: 'node',
  },
});
