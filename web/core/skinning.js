// The skinning batches of the core (wasm/include/rot/skinning.hpp) behind a workspace in the module's memory: the
// caller writes the mesh once and the bones every frame into views of that memory, and `run('lbs' | 'dlb')` deforms
// every vertex in one call, with no copy and nothing allocated per frame (web/widgets/skinned-arm draws its output).

const METHODS = { lbs: 0, dlb: 1 };

/** A fresh Float64Array or Int32Array view of `length` items at `address`, made anew only when memory has grown. */
function viewSlot(module, Type, address, length) {
  let view = new Type(module.HEAPU8.buffer, address, length);
  return () => {
    if (view.buffer !== module.HEAPU8.buffer) view = new Type(module.HEAPU8.buffer, address, length);
    return view;
  };
}

function lastError(module) {
  const heap = module.HEAPU8;
  const start = module._rot_skinning_last_error();
  let end = start;
  while (heap[end] !== 0) end++;
  return new TextDecoder().decode(heap.subarray(start, end));
}

const isCount = (x, min, max) => Number.isInteger(x) && x >= min && x <= max;
const show = (x) => (typeof x === 'string' ? JSON.stringify(x) : String(x));

/**
 * `core.skinning.workspace({ vertices, bonesPerVertex, bones })`: a mesh of `vertices` vertices, each held by
 * `bonesPerVertex` bones (1 to 4) of `bones`, laid out in the module's memory:
 * - `rest` (3 per vertex), `boneIndices` (Int32Array, k per vertex), `weights` (k per vertex): the mesh;
 * - `boneMatrices` (12 per bone, [R | t] row-major) for LBS, `boneDualQuats` (8 per bone, real then dual) for DLB;
 * - `out('lbs')`, `out('dlb')`: each method's deformed positions (3 per vertex), so both can be drawn side by side.
 * `run(method, count?)` checks the bones and the first `count` vertices (default: all) and returns that method's
 * output view; `runUnchecked(method, count?)` skips the checks, for a mesh and bones the caller built itself.
 * Growing the module's memory detaches old views: read the getters again after calling the core.
 */
export function makeSkinning(module) {
  const run = module._rot_skinning_run;
  if (typeof run !== 'function') throw new Error('the WebAssembly core has no skinning: rebuild it');

  function workspace(options) {
    const fn = 'skinning.workspace';
    if (options === null || typeof options !== 'object')
      throw new Error(`${fn}: give { vertices, bonesPerVertex, bones }`);
    const { vertices, bonesPerVertex, bones } = options;
    if (!isCount(vertices, 0, 1e7))
      throw new Error(`${fn}: vertices must be a whole number from 0 to 10000000, got ${show(vertices)}`);
    if (!isCount(bonesPerVertex, 1, 4))
      throw new Error(`${fn}: bonesPerVertex must be 1, 2, 3 or 4, got ${show(bonesPerVertex)}`);
    if (!isCount(bones, 1, 1024))
      throw new Error(`${fn}: bones must be a whole number from 1 to 1024, got ${show(bones)}`);
    const k = bonesPerVertex;
    const addresses = [];
    const take = (numbers) => {
      const address = module._malloc(Math.max(8, 8 * numbers));
      if (!address) {
        addresses.forEach((a) => module._free(a));
        throw new Error(`${fn}: the core is out of memory for ${vertices} vertices`);
      }
      addresses.push(address);
      return address;
    };
    // Bone indices take 4 bytes each; 8 are reserved for each so every block stays 8-byte aligned.
    const at = {
      rest: take(3 * vertices),
      boneIndices: take(k * vertices),
      weights: take(k * vertices),
      boneMatrices: take(12 * bones),
      boneDualQuats: take(8 * bones),
      lbs: take(3 * vertices),
      dlb: take(3 * vertices),
    };
    // Views only after every allocation, which may grow the memory.
    const views = {
      rest: viewSlot(module, Float64Array, at.rest, 3 * vertices),
      boneIndices: viewSlot(module, Int32Array, at.boneIndices, k * vertices),
      weights: viewSlot(module, Float64Array, at.weights, k * vertices),
      boneMatrices: viewSlot(module, Float64Array, at.boneMatrices, 12 * bones),
      boneDualQuats: viewSlot(module, Float64Array, at.boneDualQuats, 8 * bones),
      lbs: viewSlot(module, Float64Array, at.lbs, 3 * vertices),
      dlb: viewSlot(module, Float64Array, at.dlb, 3 * vertices),
    };
    let freed = false;

    function method(name, where) {
      if (!Object.hasOwn(METHODS, name))
        throw new Error(`${where}: method must be "lbs" or "dlb", got ${show(name)}`);
      return METHODS[name];
    }

    const runWith = (checked, where) =>
      function (name, count = vertices) {
        if (freed) throw new Error(`${where}: this workspace was freed`);
        const m = method(name, where);
        if (!isCount(count, 0, vertices))
          throw new Error(`${where}: count must be a whole number from 0 to ${vertices}, got ${show(count)}`);
        const bonesAt = m === 0 ? at.boneMatrices : at.boneDualQuats;
        const out = m === 0 ? at.lbs : at.dlb;
        if (run(m, at.rest, at.boneIndices, at.weights, k, bonesAt, bones, out, count, checked ? 1 : 0))
          throw new Error(`${where}(${name}): ${lastError(module)}`);
        return m === 0 ? views.lbs() : views.dlb();
      };

    return Object.freeze({
      vertices,
      bonesPerVertex: k,
      bones,
      get rest() {
        return views.rest();
      },
      get boneIndices() {
        return views.boneIndices();
      },
      get weights() {
        return views.weights();
      },
      get boneMatrices() {
        return views.boneMatrices();
      },
      get boneDualQuats() {
        return views.boneDualQuats();
      },
      out(name) {
        return method(name, 'skinning.out') === 0 ? views.lbs() : views.dlb();
      },
      run: runWith(true, 'skinning.run'),
      runUnchecked: runWith(false, 'skinning.runUnchecked'),
      free() {
        if (!freed) addresses.forEach((a) => module._free(a));
        freed = true;
      },
    });
  }

  return Object.freeze({ workspace });
}
