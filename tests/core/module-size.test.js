import { describe, expect, it } from 'vitest';
import { statSync } from 'node:fs';

/**
 * The rotation core is what every page loads before anything else; the exercise engine only comes when the reader
 * reaches an exercise (docs/architecture.md). A byte budget, not a timing: it fails when something heavy (the
 * engine, a JSON library) creeps back into the core's module.
 */
const gen = new URL('../../web/core/gen/', import.meta.url);
const bytes = (name) => statSync(new URL(name, gen)).size;
// 160,000 B, raised twice by what was measured when it was added: by 6,229 B for rodriguesParts, rodriguesTerms,
// axisAngleByTrace and axisAngleByAtan2 (lesson 3), and by 11,000 B for the one number reader every widget field uses
// (8,900 B of reader at -O3, 2,000 B of binding; -Os, -Oz, -O2 for that file were not smaller; libc's strtod, 14,000 B
// more, is left out on purpose: wasm/src/number_reader.cpp, decimalValue); by 8,336 B for lesson 4's space of
// rotations (the stereographic projection and its inverse, the two angle readings, batch.stereographicFromQuats and
// the two seeded samplers with the exercises' PRNG, and their seven bindings), and by 1,934 B for issue 20 (770 B of
// range checks that refuse numbers past 1e100, 1,164 B of plain exports for the per-frame batches: embind's
// eval-free invoker, which the CSP needs, allocates per call). Issue 11 then compiled everything but the batch
// kernels for size (-Oz) and linked emmalloc: 147,305 B measured with all of the above. The budget is that, with
// the same 5,159 B of room the budget had before (a new function must still say what it costs). Lesson 5 (issue 16)
// raised it by 17,920 B, measured alone (147,305 → 165,225 B): the slides' two wrong formulas and the right trace
// formula, Shepperd's branch, the product's parts, the commutator angle, the operation counts taken at run time over a
// counting number type, the float drift series, batch.matMul and batch.matApply with their plain exports, and their
// eleven bindings. Lesson 6's interpolation raised it by 22,323 B, measured alone (147,305 → 169,628 B): slerpNaive,
// interpolationPath with its Euler path, the keyframes (wasm/src/keyframes.cpp), dampedSlerpFactor and turnTowards,
// and their bindings (wasm/bindings/interpolation_batch.cpp, Float64Arrays through embind's val: the larger part;
// entries over addresses in the module's memory, as batch_raw.cpp does, would be smaller).
// Both in: 185,443 B measured. Issue 11 then passed the ten list entries' numbers through the module's memory rather
// than embind's val, and made the bindings' catch blocks one call each: 171,307 B measured; the budget keeps the same
// 5,159 B of room.
// Lesson 7's skinning (issue 18) raised it by 6,711 B, measured alone (185,443 → 192,154 B): the LBS and DLB kernels
// at -O3 (k read at run time: unrolling for k = 2 and 4 cost 4 kB more), their checks at -Oz, two plain exports.
// Lesson 7 (issue 18) raised it by 19,595 B, measured alone (185,443 → 205,038 B): rigid motions and their 4×4
// matrices, dual numbers, the dual-quaternion conjugates, norm and matrix, the screw and ScLERP, the three rigid
// paths, the LBS matrix, and their 17 bindings with four value objects (wasm/bindings/rigid_motion_bindings.cpp).
// All three in (issue 11's bindings, the skinning, the rest of lesson 7): 198,521 B measured; the budget keeps the same
// 5,159 B of room.
const CORE_BUDGET = 198_521 + 5_159;

describe('the WebAssembly modules', () => {
  it(`the rotation core every page loads stays under ${CORE_BUDGET / 1000} kB`, () => {
    expect(bytes('rotcore.wasm')).toBeLessThan(CORE_BUDGET);
  });

  it('the exercise engine is a module of its own (it holds the kinds the core does not)', () => {
    expect(bytes('exercise-engine.wasm')).toBeGreaterThan(bytes('rotcore.wasm'));
  });
});
