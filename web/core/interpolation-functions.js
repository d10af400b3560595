/**
 * The facade of lesson 6's interpolation entries that take or return many quaternions (core-api-table.js marks
 * them `custom`): lists of quaternions cross as one Float64Array (4 numbers each) copied into the module's memory,
 * and the module returns one buffer of numbers that is copied out here at once (the next call reuses it) and split
 * into named arrays (module-arrays.js).
 */
import { moduleArrays } from './module-arrays.js';

/**
 * @param {any} module the WebAssembly module
 * @param {{ checkArg: Function, rethrow: Function }} helpers the facade's argument check and error re-throw
 */
export function interpolationFunctions(module, { checkArg, rethrow }) {
  const arrays = moduleArrays(module);
  /** `fn`'s quaternion list `name` as one Float64Array, or an Error naming the bad item. */
  function quatList(fn, name, list) {
    if (!Array.isArray(list)) throw new Error(`${fn}: ${name} must be an array of quaternions [w, x, y, z]`);
    const flat = new Float64Array(4 * list.length);
    list.forEach((q, i) => flat.set(checkArg(fn, `${name}[${i}]`, 'q', q), 4 * i));
    return flat;
  }

  function argCount(fn, args, max) {
    if (args.length > max) throw new Error(`${fn} takes ${max} arguments, got ${args.length}`);
  }

  /** Runs the module's batch_<fn> and returns a copy of the numbers it wrote. */
  function call(fn, ...args) {
    try {
      return arrays.take(module[`batch_${fn}`](...arrays.pass(args)));
    } catch (err) {
      return rethrow(fn, err);
    }
  }

  const toQuats = (flat) =>
    Array.from({ length: flat.length / 4 }, (_, i) => Array.from(flat.subarray(4 * i, 4 * i + 4)));

  return {
    interpolationPath(method, q0, q1, n, options = {}, ...rest) {
      const fn = 'interpolationPath';
      argCount(fn, [method, q0, q1, n, options, ...rest], 5);
      checkArg(fn, 'method', 'str', method);
      const a = new Float64Array(checkArg(fn, 'q0', 'q', q0));
      const b = new Float64Array(checkArg(fn, 'q1', 'q', q1));
      checkArg(fn, 'n', 'int', n);
      if (options === null || typeof options !== 'object')
        throw new Error(`${fn}: options must be an object { seq, kind }`);
      const { seq = '', kind = '' } = options;
      if (method === 'euler' && (!seq || !kind))
        throw new Error(`${fn}: the 'euler' path needs options { seq, kind } (an Euler reading has both)`);
      checkArg(fn, 'options.seq', 'str', seq);
      checkArg(fn, 'options.kind', 'str', kind);
      const r = call(fn, method, seq, kind, a, b, n);
      return { quats: r.slice(0, 4 * n), norms: r.slice(4 * n, 5 * n), angularSpeed: r.slice(5 * n, 6 * n) };
    },

    alignKeySigns(keys, ...rest) {
      argCount('alignKeySigns', [keys, ...rest], 1);
      return toQuats(call('alignKeySigns', quatList('alignKeySigns', 'keys', keys)));
    },

    squadControlPoints(keys, ...rest) {
      argCount('squadControlPoints', [keys, ...rest], 1);
      return toQuats(call('squadControlPoints', quatList('squadControlPoints', 'keys', keys)));
    },

    squad(keys, controls, t, ...rest) {
      const fn = 'squad';
      argCount(fn, [keys, controls, t, ...rest], 3);
      const k = quatList(fn, 'keys', keys);
      const c = quatList(fn, 'controls', controls);
      checkArg(fn, 't', 'num', t);
      return Array.from(call(fn, k, c, t));
    },

    piecewiseSlerp(keys, t, ...rest) {
      const fn = 'piecewiseSlerp';
      argCount(fn, [keys, t, ...rest], 2);
      const k = quatList(fn, 'keys', keys);
      checkArg(fn, 't', 'num', t);
      return Array.from(call(fn, k, t));
    },

    keyframePath(method, keys, n, ...rest) {
      const fn = 'keyframePath';
      argCount(fn, [method, keys, n, ...rest], 3);
      checkArg(fn, 'method', 'str', method);
      const k = quatList(fn, 'keys', keys);
      checkArg(fn, 'n', 'int', n);
      const r = call(fn, method, k, n);
      return {
        quats: r.slice(0, 4 * n),
        angularVelocity: r.slice(4 * n, 7 * n),
        angularSpeed: r.slice(7 * n),
      };
    },

    keyframeAngularVelocity(method, keys, t, fromLeft = false, ...rest) {
      const fn = 'keyframeAngularVelocity';
      argCount(fn, [method, keys, t, fromLeft, ...rest], 4);
      checkArg(fn, 'method', 'str', method);
      const k = quatList(fn, 'keys', keys);
      checkArg(fn, 't', 'num', t);
      checkArg(fn, 'fromLeft', 'bool', fromLeft);
      return Array.from(call(fn, method, k, t, fromLeft));
    },

    turnTowards(q, target, k, dt, frames, naive = false, ...rest) {
      const fn = 'turnTowards';
      argCount(fn, [q, target, k, dt, frames, naive, ...rest], 6);
      const a = new Float64Array(checkArg(fn, 'q', 'q', q));
      const b = new Float64Array(checkArg(fn, 'target', 'q', target));
      checkArg(fn, 'k', 'num', k);
      checkArg(fn, 'dt', 'num', dt);
      checkArg(fn, 'frames', 'int', frames);
      checkArg(fn, 'naive', 'bool', naive);
      const r = call(fn, a, b, k, dt, frames, naive);
      return { quats: r.slice(0, 4 * frames), angleToTarget: r.slice(4 * frames) };
    },
  };
}
