// Identical results natively and through WebAssembly: the native build (build/native/rotcore_dump,
// built by `npm test` before vitest runs) and the wasm module must print the same JSON, byte for
// byte, for every exercise kind over many seeds: variant, expected answer and grade.
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, expect, test } from 'vitest';
import { core } from './load.js';

const dump = fileURLToPath(new URL('../../build/native/rotcore_dump', import.meta.url));
const SEEDS = 50;

let c;
beforeAll(async () => {
  c = await core();
});

test.skipIf(!existsSync(dump) && !process.env.CI)(
  'the native build is there (npm test builds it first)',
  () => {
    expect(existsSync(dump)).toBe(true);
  },
);

test.runIf(existsSync(dump))('exercise variants and grades are identical natively and in WebAssembly', () => {
  const lines = execFileSync(dump, [String(SEEDS)], { encoding: 'utf8', maxBuffer: 64 * 1024 * 1024 })
    .trim()
    .split('\n');
  expect(lines.length).toBe(SEEDS * c.exercises.kinds().length);
  for (const line of lines) {
    const native = JSON.parse(line);
    const variant = c.exercises.generate(native.kind, {}, native.seed);
    const grade = c.exercises.grade(native.kind, {}, native.seed, variant.expected, {});
    // Compare as text: the same numbers print the same digits only if they are the same doubles.
    expect(JSON.stringify(variant)).toBe(JSON.stringify(native.variant));
    expect(JSON.stringify(grade)).toBe(JSON.stringify(native.grade));
  }
});
