// The exercise engine's facade (web/core/exercise-engine.js), on its own WebAssembly module: what it answers, and
// how it refuses bad lesson data with a message while whatever a student hands in is graded or reported invalid.
import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore, engine as loadEngine } from '../core/load.js';

let engine;
let core;
beforeAll(async () => {
  [engine, core] = await Promise.all([loadEngine(), loadCore()]);
});

describe('the exercise engine', () => {
  it('is built from the same core C++ as the rotation core, which no longer carries it', () => {
    expect(engine.version).toBe(core.version);
    expect(core.exercises).toBeUndefined();
  });

  it('lists its kinds with their answer type, parameters and misconception codes', () => {
    const kinds = engine.kinds();
    expect(kinds.length).toBeGreaterThan(10);
    for (const k of kinds) {
      expect(typeof k.answer.type, k.kind).toBe('string');
      expect(typeof k.params, k.kind).toBe('object');
      expect(Array.isArray(k.misconceptions), k.kind).toBe(true);
    }
    expect(kinds.find((k) => k.kind === 'quat-from-axis-angle').misconceptions).toContain('half-angle');
  });

  it('derives the frozen seed and makes the same variant twice', () => {
    expect(engine.deriveSeed('mouvements-3d', 'alice', 'frame-matrix', 0)).toBe('5447a619030fb642');
    const seed = engine.deriveSeed('c', 's', 'e', 2);
    expect(engine.generate('frame-matrix', {}, seed)).toEqual(
      engine.generate('frame-matrix', undefined, seed),
    );
  });

  it('refuses bad lesson data with a message naming the function, and keeps working', () => {
    const seed = engine.deriveSeed('c', 's', 'e');
    expect(() => engine.generate('no-such-kind', {}, seed)).toThrow(
      /^exercises\.generate: unknown exercise kind "no-such-kind"/,
    );
    expect(() => engine.generate('frame-matrix', { angleStep: 30 }, seed)).toThrow(
      /no parameter "angleStep"/,
    );
    expect(() => engine.generate('frame-matrix', 'x', seed)).toThrow(/params must be an object/);
    expect(() => engine.generate('frame-matrix', {}, 42)).toThrow(/seed must be a string, got number 42/);
    expect(() => engine.deriveSeed('c', 's', 'e', -1)).toThrow(/attempt must be a whole number/);
    const { expected } = engine.generate('frame-matrix', {}, seed);
    const transposed = { fields: [0, 3, 6, 1, 4, 7, 2, 5, 8].map((i) => expected.fields[i]) };
    expect(engine.grade('frame-matrix', {}, seed, transposed, {}).misconception).toBe('transposed');
    expect(() => engine.grade('frame-matrix', {}, seed, transposed, { transposed: 2 })).toThrow(
      /^exercises\.grade: partialCredit\.transposed must be a number in \[0, 1\]/,
    );
    expect(engine.grade('frame-matrix', {}, seed, expected, {})).toMatchObject({
      status: 'graded',
      correct: true,
    });
  });

  it('reports what a student hands in as invalid, never throws on it', () => {
    const seed = engine.deriveSeed('c', 's', 'e');
    const circular = {};
    circular.self = circular;
    expect(engine.grade('frame-matrix', {}, seed, circular, {})).toEqual({
      status: 'invalid',
      code: 'malformed',
      field: -1,
    });
    expect(engine.grade('frame-matrix', {}, seed, null, {})).toMatchObject({
      status: 'invalid',
      code: 'malformed',
    });
    expect(engine.grade('is-rotation', {}, seed, { choice: 'maybe' }, {})).toMatchObject({
      status: 'invalid',
      code: 'unknown-choice',
    });
  });
});
