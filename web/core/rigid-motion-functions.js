/**
 * The facade of lesson 7's two entries that take or return lists (core-api-table.js marks them `custom`): a list of
 * rigid motions crosses as one Float64Array (q then t, 7 numbers each); a path comes back as one view of numbers
 * that is copied out at once (the next call reuses its buffer) and split into named arrays.
 */

/**
 * @param {any} module the WebAssembly module
 * @param {{ checkArg: Function, rethrow: Function }} helpers the facade's argument check and error re-throw
 */
export function rigidMotionFunctions(module, { checkArg, rethrow }) {
  function argCount(fn, args, count) {
    if (args.length !== count) throw new Error(`${fn} takes ${count} arguments, got ${args.length}`);
  }

  return {
    rigidInterpolationPath(...args) {
      const fn = 'rigidInterpolationPath';
      argCount(fn, args, 4);
      const [method, dq0, dq1, n] = args;
      checkArg(fn, 'method', 'str', method);
      const a = checkArg(fn, 'dq0', 'dq', dq0);
      const b = checkArg(fn, 'dq1', 'dq', dq1);
      checkArg(fn, 'n', 'int', n);
      let r;
      try {
        r = Float64Array.from(module.batch_rigidInterpolationPath(method, a, b, n));
      } catch (err) {
        return rethrow(fn, err);
      }
      return { quats: r.slice(0, 4 * n), translations: r.slice(4 * n) };
    },

    linearBlendRigid(...args) {
      const fn = 'linearBlendRigid';
      argCount(fn, args, 2);
      const [motions, weights] = args;
      if (!Array.isArray(motions))
        throw new Error(`${fn}: motions must be an array of rigid motions { q, t }`);
      if (!Array.isArray(weights)) throw new Error(`${fn}: weights must be an array of numbers`);
      const flat = new Float64Array(7 * motions.length);
      motions.forEach((m, i) => {
        const { q, t } = checkArg(fn, `motions[${i}]`, 'motion', m);
        flat.set(q, 7 * i);
        flat.set(t, 7 * i + 4);
      });
      weights.forEach((w, i) => checkArg(fn, `weights[${i}]`, 'num', w));
      try {
        return module.batch_linearBlendRigid(flat, Float64Array.from(weights));
      } catch (err) {
        return rethrow(fn, err);
      }
    },
  };
}
