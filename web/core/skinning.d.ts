/** The skinning batches of the core (web/core/skinning.js): LBS and DLB of a whole mesh per call. */
export type SkinningMethod = 'lbs' | 'dlb';

/**
 * A mesh and its bones inside the module's memory. Views go stale when the memory grows (any call into the core
 * may grow it): read the getters again rather than keeping them.
 */
export interface SkinningWorkspace {
  readonly vertices: number;
  readonly bonesPerVertex: number;
  readonly bones: number;
  /** rest positions, 3 per vertex */
  readonly rest: Float64Array;
  /** bone indices, bonesPerVertex per vertex, each from 0 to bones − 1 */
  readonly boneIndices: Int32Array;
  /** weights, bonesPerVertex per vertex, each ≥ 0, summing to 1 per vertex */
  readonly weights: Float64Array;
  /** LBS's bones: 12 numbers each, the 3×4 matrix [R | t] row-major */
  readonly boneMatrices: Float64Array;
  /** DLB's bones: 8 numbers each, the unit dual quaternion (real w x y z, dual w x y z) */
  readonly boneDualQuats: Float64Array;
  /** the method's deformed positions, 3 per vertex */
  out(method: SkinningMethod): Float64Array;
  /** checks the bones and the first `count` vertices (default: all), deforms them and returns out(method) */
  run(method: SkinningMethod, count?: number): Float64Array;
  /** the same without the checks, for a mesh and bones the caller built itself */
  runUnchecked(method: SkinningMethod, count?: number): Float64Array;
  /** gives the buffers back to the module; the workspace is unusable after */
  free(): void;
}

export interface Skinning {
  workspace(options: { vertices: number; bonesPerVertex: number; bones: number }): SkinningWorkspace;
}
