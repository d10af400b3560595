/**
 * The 12 Euler sequences, for code that needs them before the WebAssembly core has loaded (pickers, schemas). The
 * list is the core's (`kEulerSequences` in wasm/include/rot/euler.hpp, read through the binding eulerSequences):
 * tests/core/api-table.test.js fails if this copy and the core's differ in content or order.
 */

/** Proper Euler sequences (ABA: the first axis again last). */
export const PROPER_EULER_SEQUENCES = Object.freeze(['XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ']);
/** Tait–Bryan sequences (ABC: three different axes). */
export const TAIT_BRYAN_SEQUENCES = Object.freeze(['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']);
/** All 12, proper Euler first, in the core's order. */
export const EULER_SEQUENCES = Object.freeze([...PROPER_EULER_SEQUENCES, ...TAIT_BRYAN_SEQUENCES]);
