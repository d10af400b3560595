/**
 * Lists of numbers to and from the module's memory, for the core's entries that take or return many numbers
 * (wasm/bindings/module_numbers.hpp): plain numbers cross embind, not Float64Arrays through its `val`, which cost
 * the module every page loads far more code (issue 11).
 *
 * - `pass(args)`: the arguments with each Float64Array copied into a scratch buffer of the module (kept between
 *   calls, grown as needed) and replaced by two numbers, its address and its length;
 * - `take(address)`: a copy of the result buffer the entry returned (its first number is how many follow).
 * @param {any} module the WebAssembly module
 */
export function moduleArrays(module) {
  /** @type {{ address: number, bytes: number }[]} */
  const buffers = [];

  function buffer(k, bytes) {
    const b = buffers[k];
    if (b && b.bytes >= bytes) return b.address;
    if (b) module._free(b.address);
    buffers[k] = undefined;
    const address = bytes <= 2 ** 31 ? module._malloc(bytes) : 0;
    if (!address) throw new Error('the core is out of memory for these numbers');
    buffers[k] = { address, bytes };
    return address;
  }

  return {
    /** @param {unknown[]} args @returns {unknown[]} */
    pass(args) {
      let k = 0;
      const addresses = args.map((a) =>
        a instanceof Float64Array ? buffer(k++, Math.max(8, a.byteLength)) : 0,
      );
      // Copy after every allocation: growing the memory replaces module.HEAPF64.
      const heap = module.HEAPF64;
      return args.flatMap((a, i) => {
        if (!(a instanceof Float64Array)) return [a];
        heap.set(a, addresses[i] / 8);
        return [addresses[i], a.length];
      });
    },
    /** @param {number} address @returns {Float64Array} */
    take(address) {
      const heap = module.HEAPF64;
      const from = address / 8;
      return heap.slice(from + 1, from + 1 + heap[from]);
    },
  };
}
