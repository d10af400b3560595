import { describe, expect, it } from 'vitest';
import { statSync } from 'node:fs';

/**
 * The rotation core is what every page loads before anything else; the exercise engine only comes when the reader
 * reaches an exercise (docs/architecture.md). A byte budget, not a timing: it fails when something heavy (the
 * engine, a JSON library) creeps back into the core's module.
 */
const gen = new URL('../../web/core/gen/', import.meta.url);
const bytes = (name) => statSync(new URL(name, gen)).size;
// 160,000 B, raised by 6,229 B: what rodriguesParts, rodriguesTerms, axisAngleByTrace and axisAngleByAtan2 (lesson 3)
// measured when they were added (rotcore.wasm 154,894 → 161,123 B).
const CORE_BUDGET = 166_229;

describe('the WebAssembly modules', () => {
  it(`the rotation core every page loads stays under ${CORE_BUDGET / 1000} kB`, () => {
    expect(bytes('rotcore.wasm')).toBeLessThan(CORE_BUDGET);
  });

  it('the exercise engine is a module of its own (it holds the kinds the core does not)', () => {
    expect(bytes('exercise-engine.wasm')).toBeGreaterThan(bytes('rotcore.wasm'));
  });
});
