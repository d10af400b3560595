import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';
import { courseConfigPath } from './vite.config.js';

// Unit suites in node: the core through its WebAssembly build, lessons data, site logic, grader.
export default defineConfig({
  resolve: { alias: { '@course-config': courseConfigPath } },
  test: {
    include: ['tests/**/*.test.js'],
    exclude: ['tests/e2e/**', 'node_modules/**'],
    environment: 'node',
    // One worker per core: vitest's default leaves one core to its main process, which mostly waits, so a 2-core CI
    // machine ran the files one at a time (measured, docs/testing.md).
    maxWorkers: availableParallelism(),
  },
});
