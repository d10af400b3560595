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

import { BATCH_API, BATCH_SAMPLERS, CORE_FUNCTIONS } from './core-api-table.js';
import { interpolationFunctions } from './interpolation-functions.js';
import { moduleArrays } from './module-arrays.js';
import { rigidMotionFunctions } from './rigid-motion-functions.js';
import { makeSkinning } from './skinning.js';

export { EULER_SEQUENCES, PROPER_EULER_SEQUENCES, TAIT_BRYAN_SEQUENCES } from './euler-sequences.js';

const LENGTH = { v3: 3, q: 4, m: 9, m4: 16, dn: 2 };
const WHAT = {
  v3: 'a vector [x, y, z]',
  q: 'a quaternion [w, x, y, z]',
  m: 'a 3×3 matrix (9 numbers, row-major)',
  m4: 'a 4×4 matrix (16 numbers, row-major)',
  dn: 'a dual number [a, b] (a + εb)',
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
    case 'm4':
    case 'dn':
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
    case 'unit':
    case 'dualFunction':
    case 'rigidPathMethod':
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
    case 'motion':
      if (value === null || typeof value !== 'object')
        throw new Error(`${fn}: ${name} must be a rigid motion { q, t }, got ${describe(value)}`);
      return {
        q: checkArray(fn, `${name}.q`, value.q, 4, WHAT.q),
        t: checkArray(fn, `${name}.t`, value.t, 3, WHAT.v3),
      };
    case 'screw': {
      if (value === null || typeof value !== 'object')
        throw new Error(
          `${fn}: ${name} must be a screw { angle, slide, direction, point }, got ${describe(value)}`,
        );
      for (const field of ['angle', 'slide'])
        if (typeof value[field] !== 'number')
          throw new Error(`${fn}: ${name}.${field} must be a number, got ${describe(value[field])}`);
      // The core reads angle, slide, direction and point; the other fields of a Screw are filled in for embind.
      return {
        angle: value.angle,
        slide: value.slide,
        direction: checkArray(fn, `${name}.direction`, value.direction, 3, WHAT.v3),
        point: checkArray(fn, `${name}.point`, value.point, 3, WHAT.v3),
        moment: [0, 0, 0],
        pitch: 0,
        pureTranslation: false,
      };
    }
    default:
      throw new Error(`internal: unknown argument kind ${kind}`);
  }
}

/** Re-throws whatever the module threw as an Error prefixed with the function's name. */
/** The message of the last failed direct batch call: a NUL-terminated UTF-8 string in the module's memory. */
function lastBatchError(module) {
  const heap = module.HEAPU8;
  const start = module._rot_batch_last_error();
  let end = start;
  while (heap[end] !== 0) end++;
  return new TextDecoder().decode(heap.subarray(start, end));
}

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
 * 9 a matrix, 3 a vector or an Euler triple, 1 a parameter t).
 *
 * - `batch.<name>(...leading, ...inputs, out?)` copies the inputs into buffers inside the module's
 *   memory (kept between calls, grown as needed), runs the checked kernel and copies the result
 *   into `out`, or into a fresh array when `out` is omitted. With `out` given it allocates nothing.
 * - `batch.workspace(name, capacity, ...leading)` hands out views into the module's memory that the
 *   caller fills in place: no copy either way. `run(count)` checks and computes, `runUnchecked(count)`
 *   skips the checks, for data the core produced itself. Growing the module's memory (any call that
 *   allocates in it may) detaches every old view: the getters hand out fresh ones, so read
 *   `ws.inputs.q` and `ws.out` again after calling the core rather than keeping them.
 */
function makeBatch(module) {
  const buffers = []; // buffers[k] = { address, bytes }, the copy API's scratch buffers

  function buffer(k, bytes) {
    const b = buffers[k];
    if (b && b.bytes >= bytes) return b.address;
    if (b) module._free(b.address);
    buffers[k] = undefined;
    const address = bytes <= 2 ** 31 ? module._malloc(bytes) : 0;
    if (!address) throw new Error('the core is out of memory for this batch');
    buffers[k] = { address, bytes };
    return address;
  }

  /** The item count of `array` for `fn`'s input `name`, or an Error saying what is wrong. */
  function itemsOf(fn, name, array, stride) {
    if (!(array instanceof Float64Array)) throw new Error(`batch.${fn}: ${name} must be a Float64Array`);
    if (array.length % stride !== 0)
      throw new Error(`batch.${fn}: ${name} must hold a multiple of ${stride} numbers, got ${array.length}`);
    return array.length / stride;
  }

  // A caller of the module's batch_<name> with the leading arguments, the addresses and the count;
  // nothing is built per call (this runs per frame): no array, no string.
  function caller(entry) {
    const f = module[`batch_${entry.name}`];
    if (typeof f !== 'function')
      throw new Error(`the WebAssembly core has no function batch_${entry.name}: rebuild it`);
    const fn = `batch.${entry.name}`;
    const shape = entry.leading.length * 4 + entry.inputs.length;
    // The number-only batches also exist as plain wasm exports (wasm/bindings/batch_raw.cpp): a direct call that
    // allocates nothing, where embind's eval-free invoker would allocate on every frame.
    const direct = module[`_rot_batch_${entry.name}`];
    if (typeof direct === 'function' && shape <= 3)
      return (l0, l1, a0, a1, a2, out, n, checked) => {
        const flag = checked ? 1 : 0;
        const failed =
          shape === 1
            ? direct(a0, out, n, flag)
            : shape === 2
              ? direct(a0, a1, out, n, flag)
              : direct(a0, a1, a2, out, n, flag);
        if (failed) throw new Error(`${fn}: ${lastBatchError(module)}`);
      };
    return (l0, l1, a0, a1, a2, out, n, checked) => {
      try {
        if (shape === 1) f(a0, out, n, checked);
        else if (shape === 2) f(a0, a1, out, n, checked);
        else if (shape === 3) f(a0, a1, a2, out, n, checked);
        else if (shape === 9) f(l0, l1, a0, out, n, checked);
        else throw new Error(`internal: no call shape for ${fn}`);
      } catch (err) {
        rethrow(fn, err);
      }
    };
  }

  /** batch.<name>: copies in, checked kernel, copies out. */
  function copying(entry) {
    const { name, leading, inputs, out: outStride } = entry;
    const call = caller(entry);
    const fnName = `batch.${name}`;
    const nl = leading.length;
    const ni = inputs.length;
    const at = (i, p0, p1, p2, p3, p4, p5) =>
      i === 0 ? p0 : i === 1 ? p1 : i === 2 ? p2 : i === 3 ? p3 : i === 4 ? p4 : p5;
    return function (p0, p1, p2, p3, p4, p5) {
      const l0 = nl > 0 ? checkArg(fnName, leading[0][0], leading[0][1], p0) : undefined;
      const l1 = nl > 1 ? checkArg(fnName, leading[1][0], leading[1][1], p1) : undefined;
      const x0 = at(nl, p0, p1, p2, p3, p4, p5);
      const x1 = at(nl + 1, p0, p1, p2, p3, p4, p5);
      const x2 = at(nl + 2, p0, p1, p2, p3, p4, p5);
      let n = -1;
      for (let k = 0; k < ni; k++) {
        const items = itemsOf(name, inputs[k][0], k === 0 ? x0 : k === 1 ? x1 : x2, inputs[k][1]);
        if (n >= 0 && items !== n)
          throw new Error(`batch.${name}: the arrays hold different numbers of items (${n} and ${items})`);
        n = items;
      }
      const into = at(nl + ni, p0, p1, p2, p3, p4, p5);
      if (into !== undefined && (!(into instanceof Float64Array) || into.length !== n * outStride))
        throw new Error(`batch.${name}: out must be a Float64Array of ${n * outStride} numbers`);
      const a0 = buffer(0, Math.max(8, x0.byteLength));
      const a1 = ni > 1 ? buffer(1, Math.max(8, x1.byteLength)) : 0;
      const a2 = ni > 2 ? buffer(2, Math.max(8, x2.byteLength)) : 0;
      const out = buffer(3, Math.max(8, 8 * n * outStride));
      // Copy after every allocation: growing the memory replaces module.HEAPF64.
      const heap = module.HEAPF64;
      heap.set(x0, a0 / 8);
      if (ni > 1) heap.set(x1, a1 / 8);
      if (ni > 2) heap.set(x2, a2 / 8);
      call(l0, l1, a0, a1, a2, out, n, true);
      const count = n * outStride;
      const result = into ?? new Float64Array(count);
      const from = out / 8;
      // A few items (a frame's, a drag's) are copied number by number: a subarray would be a new
      // object per call. Many are copied in one go.
      if (count <= 64) {
        const heapAfter = module.HEAPF64;
        for (let i = 0; i < count; i++) result[i] = heapAfter[from + i];
      } else result.set(module.HEAPF64.subarray(from, from + count));
      return result;
    };
  }

  /** A Float64Array view of `length` numbers at `address`, made anew only when memory has grown. */
  function viewSlot(address, length) {
    const slot = { address, length, view: new Float64Array(module.HEAPF64.buffer, address, length) };
    return () => {
      const heap = module.HEAPF64.buffer;
      if (slot.view.buffer !== heap) slot.view = new Float64Array(heap, slot.address, slot.length);
      return slot.view;
    };
  }

  /** batch.<sampler>(n, seed, ...leading, out?): n quaternions drawn from the seed into a fresh array or `out`. */
  function sampler(entry) {
    const { name, leading, out: stride } = entry;
    const fn = `batch.${name}`;
    const f = module[`batch_${name}`];
    if (typeof f !== 'function')
      throw new Error(`the WebAssembly core has no function batch_${name}: rebuild it`);
    return (n, seed, ...rest) => {
      if (!Number.isInteger(n) || n < 0)
        throw new Error(`${fn}: n must be a whole number of items, got ${describe(n)}`);
      if (!Number.isSafeInteger(seed) || seed < 0)
        throw new Error(`${fn}: seed must be a whole number from 0 to 2^53, got ${describe(seed)}`);
      const lead = leading.map(([argName, argKind], i) => checkArg(fn, argName, argKind, rest[i]));
      const into = rest[leading.length];
      if (into !== undefined && (!(into instanceof Float64Array) || into.length !== n * stride))
        throw new Error(`${fn}: out must be a Float64Array of ${n * stride} numbers`);
      const address = buffer(3, Math.max(8, 8 * n * stride));
      try {
        f(...lead, address, n, seed);
      } catch (err) {
        rethrow(fn, err);
      }
      const result = into ?? new Float64Array(n * stride);
      result.set(module.HEAPF64.subarray(address / 8, address / 8 + n * stride));
      return result;
    };
  }

  const entries = Object.fromEntries(BATCH_API.map((entry) => [entry.name, entry]));

  /** batch.workspace(name, capacity, ...leading): buffers in the module's memory, filled in place. */
  function workspace(name, capacity, seq, kind) {
    const entry = entries[name];
    if (!entry)
      throw new Error(
        `batch.workspace: unknown batch ${JSON.stringify(name)}: use ${BATCH_API.map((e) => e.name).join(', ')}`,
      );
    if (!Number.isInteger(capacity) || capacity < 0)
      throw new Error(`batch.workspace: capacity must be a whole number of items, got ${describe(capacity)}`);
    const fn = `batch.workspace(${name})`;
    const given = [seq, kind];
    const [l0, l1] = entry.leading.map(([argName, argKind], i) => checkArg(fn, argName, argKind, given[i]));
    // The core checks seq and kind (its message lists the valid ones): a run of no items.
    const call = caller(entry);
    if (entry.leading.length > 0) call(l0, l1, 0, 0, 0, 0, 0, true);
    const addresses = [];
    const take = (numbers) => {
      // More than 2 GiB cannot be addressed by the module (a wasm32 pointer would wrap round): out of memory too.
      const bytes = Math.max(8, 8 * numbers);
      const address = bytes <= 2 ** 31 ? module._malloc(bytes) : 0;
      if (!address) {
        addresses.forEach((a) => module._free(a));
        throw new Error(`${fn}: the core is out of memory for ${capacity} items`);
      }
      addresses.push(address);
      return address;
    };
    const ins = entry.inputs.map(([, stride]) => take(stride * capacity));
    const outAddress = take(entry.out * capacity);
    // Views only after every allocation, which may grow the memory.
    const inputs = {};
    entry.inputs.forEach(([argName, stride], k) =>
      Object.defineProperty(inputs, argName, { get: viewSlot(ins[k], stride * capacity), enumerable: true }),
    );
    const outView = viewSlot(outAddress, entry.out * capacity);
    const [a0, a1 = 0, a2 = 0] = ins;
    let freed = false;
    const runWith =
      (checked) =>
      (count = capacity) => {
        if (freed) throw new Error(`${fn}: this workspace was freed`);
        if (!Number.isInteger(count) || count < 0 || count > capacity)
          throw new Error(
            `${fn}: count must be a whole number from 0 to ${capacity}, got ${describe(count)}`,
          );
        call(l0, l1, a0, a1, a2, outAddress, count, checked);
        return outView();
      };
    return Object.freeze({
      name,
      capacity,
      inputs: Object.freeze(inputs),
      get out() {
        return outView();
      },
      run: runWith(true),
      runUnchecked: runWith(false),
      free() {
        if (!freed) addresses.forEach((a) => module._free(a));
        freed = true;
      },
    });
  }

  // One function per entry of BATCH_API: leading plain arguments, then the arrays, then an optional `out`.
  /** @type {Record<string, any>} */
  const batch = {};
  for (const entry of BATCH_API) batch[entry.name] = copying(entry);
  for (const entry of BATCH_SAMPLERS) batch[entry.name] = sampler(entry);
  batch.workspace = workspace;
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
  const core = { version: module.version(), batch: makeBatch(module), skinning: makeSkinning(module) };
  const arrays = moduleArrays(module);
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
      return Array.from(arrays.take(module.batch_angularSpeedAlong(...arrays.pass([method, a, b, samples]))));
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
      const r = Array.from(
        arrays.take(module.batch_dualQuatBlend(...arrays.pass([flat, new Float64Array(weights)]))),
      );
      return { real: r.slice(0, 4), dual: r.slice(4, 8) };
    } catch (err) {
      return rethrow(fn, err);
    }
  };

  Object.assign(core, interpolationFunctions(module, { checkArg, rethrow }));
  Object.assign(core, rigidMotionFunctions(module, { checkArg, rethrow }));
  /** Lesson 5's float drift: per step |q_n| − 1 and ‖R_nᵀR_n − I‖ of `q` composed `steps` times in float. */
  core.compositionDriftFloat = (...args) => {
    const fn = 'compositionDriftFloat';
    if (args.length !== 3) throw new Error(`${fn} takes 3 arguments, got ${args.length}`);
    const [q, steps, renormaliseEvery] = args;
    const flat = new Float64Array(checkArg(fn, 'q', 'q', q));
    checkArg(fn, 'steps', 'int', steps);
    checkArg(fn, 'renormaliseEvery', 'int', renormaliseEvery);
    let r;
    try {
      r = Array.from(
        arrays.take(module.batch_compositionDriftFloat(...arrays.pass([flat, steps, renormaliseEvery]))),
      );
    } catch (err) {
      return rethrow(fn, err);
    }
    // k samples: k steps, k norm errors, k defects, then the last quaternion (4) and matrix (9).
    const k = (r.length - 13) / 3;
    return {
      steps: r.slice(0, k),
      quatNormError: r.slice(k, 2 * k),
      matrixDefect: r.slice(2 * k, 3 * k),
      quat: r.slice(3 * k, 3 * k + 4),
      matrix: r.slice(3 * k + 4),
    };
  };

  return Object.freeze(core);
}
