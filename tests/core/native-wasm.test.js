// Identical results natively and through WebAssembly: the native build (build/native/rotcore_dump,
// built by `npm test` before vitest runs) and the exercise engine's wasm module must print the same
// JSON, byte for byte, for every exercise kind over many seeds: variant, expected answer and grade.
// Without the native build this test FAILS (saying how to build it): parity is never skipped.
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, expect, test } from 'vitest';
import { engine } from './load.js';

const dump = fileURLToPath(new URL('../../build/native/rotcore_dump', import.meta.url));
const SEEDS = 50;

let e;
beforeAll(async () => {
  e = await engine();
});

test('exercise variants and grades are identical natively and in WebAssembly, for every kind', () => {
  expect(
    existsSync(dump),
    `${dump} is missing: build it with \`npm run build:native\` (npm test builds it first)`,
  ).toBe(true);
  const lines = execFileSync(dump, [String(SEEDS)], { encoding: 'utf8', maxBuffer: 64 * 1024 * 1024 })
    .trim()
    .split('\n');
  const kinds = e.kinds().map((k) => k.kind);
  expect(lines.length).toBe(SEEDS * kinds.length);
  const seen = new Set();
  for (const line of lines) {
    const native = JSON.parse(line);
    seen.add(native.kind);
    const variant = e.generate(native.kind, {}, native.seed);
    const grade = e.grade(native.kind, {}, native.seed, variant.expected, {});
    // Compare as text: the same numbers print the same digits only if they are the same doubles.
    expect(JSON.stringify(variant)).toBe(JSON.stringify(native.variant));
    expect(JSON.stringify(grade)).toBe(JSON.stringify(native.grade));
  }
  expect([...seen]).toEqual(kinds);
});
