/**
 * The rotation core's JS API: the one door through which the course, the grader and outside users
 * reach the C++/GLM core compiled to WebAssembly. Values cross by value (plain arrays and numbers,
 * nothing to delete). Conventions (docs/conventions.md): vectors [x, y, z]; matrices 9 numbers,
 * row-major (m[3*row + col]); quaternions [w, x, y, z] (Hamilton, scalar first); radians; Euler
 * angles always with their sequence ('ZYZ', 'XYZ', …) and kind ('intrinsic' | 'extrinsic').
 *
 * Shapes are checked here (an array of 3, 4 or 9 numbers…); values (NaN, zero axis, non-rotation
 * matrix…) are checked by the core. Either way a bad argument throws an Error whose message says
 * what was wrong, and the module keeps working.
 *
 * Every function is an entry of core-api-table.js, the one table of the API: the checks below read it,
 * and scripts/generate-core-api.js writes rotation-core.d.ts and the reference of docs/core-api.md
 * from it.
 */
import createRotationCore from './gen/rotcore.mjs';
import { moduleOptions } from './module-options.js';

import { BATCH_API, CORE_FUNCTIONS } from './core-api-table.js';

export { EULER_SEQUENCES, PROPER_EULER_SEQUENCES, TAIT_BRYAN_SEQUENCES } from './euler-sequences.js';

const LENGTH = { v3: 3, q: 4, m: 9 };
const WHAT = {
  v3: 'a vector [x, y, z]',
  q: 'a quaternion [w, x, y, z]',
  m: 'a 3×3 matrix (9 numbers, row-major)',
};

function describe(value) {
  if (value === null) return 'null';
  if (Array.isArray(value)) return `an array of ${value.length}`;
  if (typeof value === 'string') return `the string ${JSON.stringify(value.slice(0, 40))}`;
  return typeof value === 'object' ? 'an object' : `${typeof value} ${String(value)}`;
}

function checkArray(fn, name, value, n, what) {
  const ok =
    (Array.isArray(value) || ArrayBuffer.isView(value)) &&
    value.length === n &&
    Array.prototype.every.call(value, (x) => typeof x === 'number');
  if (!ok) throw new Error(`${fn}: ${name} must be ${what}, got ${describe(value)}`);
  return Array.from(value);
}

/**
 * Checks one argument's shape against its kind in the table (core-api-table.js) and returns it in the form embind
 * takes. The values of seq, kind and method are the core's to check: its message lists the valid ones.
 * @param {string} fn
 * @param {string} name
 * @param {import('./core-api-table.js').ArgKind} kind
 * @param {unknown} value
 * @returns {any}
 */
function checkArg(fn, name, kind, value) {
  switch (kind) {
    case 'v3':
    case 'q':
    case 'm':
      return checkArray(fn, name, value, LENGTH[kind], WHAT[kind]);
    case 'num':
    case 'rad':
      if (typeof value !== 'number')
        throw new Error(`${fn}: ${name} must be a number, got ${describe(value)}`);
      return value;
    case 'int':
      if (!Number.isInteger(value))
        throw new Error(`${fn}: ${name} must be an integer, got ${describe(value)}`);
      return value;
    case 'str':
    case 'seq':
    case 'kind':
    case 'method':
      if (typeof value !== 'string')
        throw new Error(`${fn}: ${name} must be a string, got ${describe(value)}`);
      return value;
    case 'bool':
      if (typeof value !== 'boolean')
        throw new Error(`${fn}: ${name} must be true or false, got ${describe(value)}`);
      return value;
    case 'dq':
      if (value === null || typeof value !== 'object')
        throw new Error(`${fn}: ${name} must be a dual quaternion { real, dual }, got ${describe(value)}`);
      return {
        real: checkArray(fn, `${name}.real`, value.real, 4, WHAT.q),
        dual: checkArray(fn, `${name}.dual`, value.dual, 4, WHAT.q),
      };
    default:
      throw new Error(`internal: unknown argument kind ${kind}`);
  }
}

/** Re-throws whatever the module threw as an Error prefixed with the function's name. */
function rethrow(fn, err) {
  const message = err instanceof Error ? err.message : String(err);
  throw new Error(`${fn}: ${message}`);
}

/**
 * The function `fn` of the module behind the checks of its table entry: the argument count, defaults for the
 * omitted optional ones, each argument's shape.
 * @param {any} module
 * @param {string} fn
 * @param {import('./core-api-table.js').ArgSpec[]} signature
 */
function wrap(module, fn, signature) {
  const raw = module[fn];
  if (typeof raw !== 'function') throw new Error(`the WebAssembly core has no function ${fn}: rebuild it`);
  return (/** @type {unknown[]} */ ...args) => {
    if (args.length > signature.length)
      throw new Error(`${fn} takes ${signature.length} arguments, got ${args.length}`);
    const checked = signature.map(([name, kind, options], i) => {
      const value = args[i] === undefined && options ? options.default : args[i];
      if (value === undefined) throw new Error(`${fn}: missing argument ${name}`);
      return checkArg(fn, name, kind, value);
    });
    try {
      return raw(...checked);
    } catch (err) {
      return rethrow(fn, err);
    }
  };
}

/**
 * Batch entry points: one call for n operations over flat Float64Arrays (4 numbers a quaternion,
 * 9 a matrix, 3 a vector or an Euler triple, 1 a parameter t); results are fresh Float64Arrays.
 * Inputs are copied into buffers inside the module's memory, kept between calls and grown as
 * needed, and the core reads them in place.
 */
function makeBatch(module) {
  const buffers = []; // buffers[k] = { address, bytes }

  function buffer(k, bytes) {
    const b = buffers[k];
    if (b && b.bytes >= bytes) return b.address;
    if (b) module._free(b.address);
    const address = module._malloc(bytes);
    if (!address) throw new Error('the core is out of memory for this batch');
    buffers[k] = { address, bytes };
    return address;
  }

  /**
   * @param {string} fn the batch function
   * @param {[string, Float64Array, number][]} inputs name, array and numbers per item of each input
   * @param {number} outStride numbers per item of the result
   * @param {unknown[]} leading arguments that come before the addresses (sequence, kind)
   * @param {Float64Array} [into] where to write the result (a fresh array when omitted)
   */
  function run(fn, inputs, outStride, leading = [], into = undefined) {
    let n;
    for (const [name, array, stride] of inputs) {
      if (!(array instanceof Float64Array)) throw new Error(`batch.${fn}: ${name} must be a Float64Array`);
      if (array.length % stride !== 0)
        throw new Error(
          `batch.${fn}: ${name} must hold a multiple of ${stride} numbers, got ${array.length}`,
        );
      const items = array.length / stride;
      if (n !== undefined && items !== n)
        throw new Error(`batch.${fn}: the arrays hold different numbers of items (${n} and ${items})`);
      n = items;
    }
    const addresses = inputs.map(([, array], k) => buffer(k, Math.max(8, array.byteLength)));
    const out = buffer(inputs.length, Math.max(8, 8 * n * outStride));
    // Copy after every allocation: growing the memory replaces module.HEAPF64.
    inputs.forEach(([, array], k) => module.HEAPF64.set(array, addresses[k] / 8));
    try {
      module[`batch_${fn}`](...leading, ...addresses, out, n);
    } catch (err) {
      rethrow(`batch.${fn}`, err);
    }
    const result = module.HEAPF64.subarray(out / 8, out / 8 + n * outStride);
    if (into === undefined) return result.slice();
    if (!(into instanceof Float64Array) || into.length !== result.length)
      throw new Error(`batch.${fn}: out must be a Float64Array of ${result.length} numbers`);
    into.set(result);
    return into;
  }

  // One function per entry of BATCH_API: leading plain arguments, then the arrays, then an optional `out`.
  /** @type {Record<string, (...args: any[]) => Float64Array>} */
  const batch = {};
  for (const { name, leading, inputs, out } of BATCH_API) {
    batch[name] = (...args) => {
      const first = leading.map(([argName, kind], i) => checkArg(`batch.${name}`, argName, kind, args[i]));
      const arrays = inputs.map(([argName, stride], i) => [argName, args[leading.length + i], stride]);
      return run(name, arrays, out, first, args[leading.length + inputs.length]);
    };
  }
  return batch;
}

/**
 * Loads the core. In the browser no option is needed (vite serves and bundles the .wasm); in node
 * the facade reads the .wasm next to the glue itself, unless `wasmBinary` is given.
 * @param {{ wasmBinary?: ArrayBuffer | Uint8Array }} [options]
 * @returns {Promise<import('./rotation-core').RotationCore>}
 */
export async function loadRotationCore(options = {}) {
  const module = await createRotationCore(
    await moduleOptions(options, new URL('./gen/rotcore.wasm', import.meta.url)),
  );
  const core = { version: module.version(), batch: makeBatch(module) };
  for (const { name, args, custom } of CORE_FUNCTIONS) if (!custom) core[name] = wrap(module, name, args);

  /**
   * The angular speed of an interpolation path at `samples` evenly spaced t in [0, 1].
   * @param {'lerp' | 'nlerp' | 'slerp' | 'slerp-long'} method
   */
  core.angularSpeedAlong = (method, q0, q1, samples) => {
    const fn = 'angularSpeedAlong';
    checkArg(fn, 'method', 'str', method);
    const a = new Float64Array(checkArg(fn, 'q0', 'q', q0));
    const b = new Float64Array(checkArg(fn, 'q1', 'q', q1));
    checkArg(fn, 'samples', 'int', samples);
    try {
      return Array.from(module.batch_angularSpeedAlong(method, a, b, samples));
    } catch (err) {
      return rethrow(fn, err);
    }
  };

  /** Dual-quaternion linear blending of `dqs` ({ real, dual }) with `weights`, sign-aligned. */
  core.dualQuatBlend = (dqs, weights) => {
    const fn = 'dualQuatBlend';
    if (!Array.isArray(dqs)) throw new Error(`${fn}: dqs must be an array of dual quaternions`);
    if (!Array.isArray(weights)) throw new Error(`${fn}: weights must be an array of numbers`);
    const flat = new Float64Array(8 * dqs.length);
    dqs.forEach((dq, i) => {
      const { real, dual } = checkArg(fn, `dqs[${i}]`, 'dq', dq);
      flat.set(real, 8 * i);
      flat.set(dual, 8 * i + 4);
    });
    weights.forEach((w, i) => checkArg(fn, `weights[${i}]`, 'num', w));
    try {
      const r = Array.from(module.batch_dualQuatBlend(flat, new Float64Array(weights)));
      return { real: r.slice(0, 4), dual: r.slice(4, 8) };
    } catch (err) {
      return rethrow(fn, err);
    }
  };

  return Object.freeze(core);
}
