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
 * The reference of every function is docs/core-api.md; the types are in rotation-core.d.ts.
 */
import createRotationCore from './gen/rotcore.mjs';

/** @typedef {'v3' | 'q' | 'm' | 'num' | 'int' | 'str' | 'bool' | 'dq'} ArgKind */

const LENGTH = { v3: 3, q: 4, m: 9 };
const WHAT = {
  v3: 'a vector [x, y, z]',
  q: 'a quaternion [w, x, y, z]',
  m: 'a 3×3 matrix (9 numbers, row-major)',
};

/**
 * Each function of the core with the kinds of its arguments, by name: the facade checks shapes
 * against this table, and nothing else knows the binding's signatures.
 * @type {Record<string, [string, ArgKind][]>}
 */
const SIGNATURES = {
  rotationX: [['angle', 'num']],
  rotationY: [['angle', 'num']],
  rotationZ: [['angle', 'num']],
  matrixFromFrameAxes: [
    ['i1', 'v3'],
    ['j1', 'v3'],
    ['k1', 'v3'],
  ],
  matMul: [
    ['a', 'm'],
    ['b', 'm'],
  ],
  matApply: [
    ['m', 'm'],
    ['v', 'v3'],
  ],
  matTranspose: [['m', 'm']],
  matDeterminant: [['m', 'm']],
  rotationDefect: [
    ['m', 'm'],
    ['tolerance', 'num'],
  ],
  nearestRotation: [['m', 'm']],
  slideNormalization: [['m', 'm']],
  crossMatrix: [['u', 'v3']],
  matrixFromEuler: [
    ['seq', 'str'],
    ['kind', 'str'],
    ['angles', 'v3'],
  ],
  eulerFromMatrix: [
    ['seq', 'str'],
    ['kind', 'str'],
    ['m', 'm'],
  ],
  quatFromEuler: [
    ['seq', 'str'],
    ['kind', 'str'],
    ['angles', 'v3'],
  ],
  eulerFromQuat: [
    ['seq', 'str'],
    ['kind', 'str'],
    ['q', 'q'],
  ],
  wrapAngle: [['angle', 'num']],
  matrixFromAxisAngle: [
    ['axis', 'v3'],
    ['angle', 'num'],
  ],
  axisAngleFromMatrix: [['m', 'm']],
  matrixFromRotationVector: [['v', 'v3']],
  rotationVectorFromMatrix: [['m', 'm']],
  quatFromRotationVector: [['v', 'v3']],
  rotationVectorFromQuat: [['q', 'q']],
  gibbsVectorFromQuat: [['q', 'q']],
  quatFromGibbsVector: [['g', 'v3']],
  mrpFromQuat: [['q', 'q']],
  quatFromMrp: [['p', 'v3']],
  quatAdd: [
    ['a', 'q'],
    ['b', 'q'],
  ],
  quatMultiply: [
    ['a', 'q'],
    ['b', 'q'],
  ],
  quatConjugate: [['q', 'q']],
  quatNorm: [['q', 'q']],
  quatInverse: [['q', 'q']],
  quatNormalize: [['q', 'q']],
  quatExp: [['q', 'q']],
  quatLog: [['q', 'q']],
  quatPow: [
    ['q', 'q'],
    ['t', 'num'],
  ],
  quatFromAxisAngle: [
    ['axis', 'v3'],
    ['angle', 'num'],
  ],
  axisAngleFromQuat: [['q', 'q']],
  matrixFromQuat: [['q', 'q']],
  quatFromMatrix: [['m', 'm']],
  quatRotate: [
    ['q', 'q'],
    ['p', 'v3'],
  ],
  rotateAboutPoint: [
    ['q', 'q'],
    ['c', 'v3'],
    ['p', 'v3'],
  ],
  quatCanonical: [['q', 'q']],
  geodesicAngle: [
    ['a', 'q'],
    ['b', 'q'],
  ],
  geodesicAngleMatrices: [
    ['a', 'm'],
    ['b', 'm'],
  ],
  isUnitQuat: [
    ['q', 'q'],
    ['tolerance', 'num'],
  ],
  lerp: [
    ['q0', 'q'],
    ['q1', 'q'],
    ['t', 'num'],
  ],
  nlerp: [
    ['q0', 'q'],
    ['q1', 'q'],
    ['t', 'num'],
  ],
  slerp: [
    ['q0', 'q'],
    ['q1', 'q'],
    ['t', 'num'],
    ['longWay', 'bool'],
  ],
  slerpByPower: [
    ['q0', 'q'],
    ['q1', 'q'],
    ['t', 'num'],
  ],
  interpolate: [
    ['method', 'str'],
    ['q0', 'q'],
    ['q1', 'q'],
    ['t', 'num'],
  ],
  compositionDrift: [
    ['axis', 'v3'],
    ['stepAngle', 'num'],
    ['steps', 'int'],
  ],
  dualQuatFromRotationTranslation: [
    ['q', 'q'],
    ['t', 'v3'],
  ],
  dualQuatTranslation: [['dq', 'dq']],
  dualQuatMultiply: [
    ['a', 'dq'],
    ['b', 'dq'],
  ],
  dualQuatTransformPoint: [
    ['dq', 'dq'],
    ['p', 'v3'],
  ],
};

/** Optional arguments and their defaults, applied before the shape check. */
const DEFAULTS = {
  rotationDefect: { 1: 1e-6 },
  isUnitQuat: { 1: 1e-6 },
  slerp: { 3: false },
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

/** Checks one argument's shape and returns it in the form embind takes. */
function checkArg(fn, name, kind, value) {
  switch (kind) {
    case 'v3':
    case 'q':
    case 'm':
      return checkArray(fn, name, value, LENGTH[kind], WHAT[kind]);
    case 'num':
      if (typeof value !== 'number')
        throw new Error(`${fn}: ${name} must be a number, got ${describe(value)}`);
      return value;
    case 'int':
      if (!Number.isInteger(value))
        throw new Error(`${fn}: ${name} must be an integer, got ${describe(value)}`);
      return value;
    case 'str':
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

function wrap(module, fn, signature) {
  const raw = module[fn];
  if (typeof raw !== 'function') throw new Error(`the WebAssembly core has no function ${fn}: rebuild it`);
  const defaults = DEFAULTS[fn] ?? {};
  return (...args) => {
    if (args.length > signature.length)
      throw new Error(`${fn} takes ${signature.length} arguments, got ${args.length}`);
    const checked = signature.map(([name, kind], i) => {
      const value = args[i] === undefined && i in defaults ? defaults[i] : args[i];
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

  return {
    quatMultiply: (a, b, out) =>
      run(
        'quatMultiply',
        [
          ['a', a, 4],
          ['b', b, 4],
        ],
        4,
        [],
        out,
      ),
    matrixFromQuat: (q, out) => run('matrixFromQuat', [['q', q, 4]], 9, [], out),
    quatFromMatrix: (m, out) => run('quatFromMatrix', [['m', m, 9]], 4, [], out),
    matrixFromEuler: (seq, kind, angles, out) =>
      run(
        'matrixFromEuler',
        [['angles', angles, 3]],
        9,
        [
          checkArg('batch.matrixFromEuler', 'seq', 'str', seq),
          checkArg('batch.matrixFromEuler', 'kind', 'str', kind),
        ],
        out,
      ),
    slerp: (q0, q1, t, out) =>
      run(
        'slerp',
        [
          ['q0', q0, 4],
          ['q1', q1, 4],
          ['t', t, 1],
        ],
        4,
        [],
        out,
      ),
    quatRotate: (q, v, out) =>
      run(
        'quatRotate',
        [
          ['q', q, 4],
          ['v', v, 3],
        ],
        3,
        [],
        out,
      ),
  };
}

/**
 * Loads the core. In the browser no option is needed (vite serves and bundles the .wasm); in node
 * the facade reads the .wasm next to the glue itself, unless `wasmBinary` is given.
 * @param {{ wasmBinary?: ArrayBuffer | Uint8Array }} [options]
 * @returns {Promise<import('./rotation-core').RotationCore>}
 */
export async function loadRotationCore(options = {}) {
  let { wasmBinary } = options;
  if (
    !wasmBinary &&
    typeof process !== 'undefined' &&
    process.versions?.node &&
    typeof window === 'undefined'
  ) {
    // Hidden from the bundler: the browser build never reads files.
    const fsName = 'node:fs/promises';
    const { readFile } = await import(/* @vite-ignore */ fsName);
    wasmBinary = await readFile(new URL('./gen/rotcore.wasm', import.meta.url));
  }
  const module = await createRotationCore(wasmBinary ? { wasmBinary } : {});
  const core = { version: module.version(), batch: makeBatch(module) };
  for (const [fn, signature] of Object.entries(SIGNATURES)) core[fn] = wrap(module, fn, signature);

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

/** The 12 Euler sequences, proper Euler (ABA) first. */
export const EULER_SEQUENCES = Object.freeze([
  'XYX',
  'XZX',
  'YXY',
  'YZY',
  'ZXZ',
  'ZYZ',
  'XYZ',
  'XZY',
  'YXZ',
  'YZX',
  'ZXY',
  'ZYX',
]);
