// Types of the rotation core's JS API (web/core/rotation-core.js), written by hand: emscripten
// 3.1.6 has no --emit-tsd. Conventions: docs/conventions.md; reference: docs/core-api.md.

/** [x, y, z] */
export type Vec3 = [number, number, number];
/** [w, x, y, z], Hamilton, scalar first */
export type Quat = [number, number, number, number];
/** 3×3, row-major: m[3 * row + col] */
export type Mat3 = [number, number, number, number, number, number, number, number, number];
export type EulerSequence =
  | 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ'
  | 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX';
export type EulerKind = 'intrinsic' | 'extrinsic';
export type InterpolationMethod = 'lerp' | 'nlerp' | 'slerp' | 'slerp-long';

export interface RotationDefect { orthogonality: number; determinant: number; isRotation: boolean }
export interface AxisAngle { axis: Vec3; /** radians, in [0, π] */ angle: number }
export interface EulerAngles { angles: Vec3; alternative: Vec3; gimbalLock: boolean }
export interface DualQuat { real: Quat; dual: Quat }
export interface DriftReport {
  floatMatrixDefect: number; doubleMatrixDefect: number;
  floatQuatNormError: number; doubleQuatNormError: number;
  floatMatrixAngleError: number; doubleMatrixAngleError: number;
  floatQuatAngleError: number; doubleQuatAngleError: number;
}

export interface RotationBatch {
  quatMultiply(a: Float64Array, b: Float64Array, out?: Float64Array): Float64Array;
  matrixFromQuat(q: Float64Array, out?: Float64Array): Float64Array;
  quatFromMatrix(m: Float64Array, out?: Float64Array): Float64Array;
  matrixFromEuler(seq: EulerSequence, kind: EulerKind, angles: Float64Array, out?: Float64Array): Float64Array;
  slerp(q0: Float64Array, q1: Float64Array, t: Float64Array, out?: Float64Array): Float64Array;
  quatRotate(q: Float64Array, v: Float64Array, out?: Float64Array): Float64Array;
}

export interface RotationCore {
  readonly version: string;
  readonly batch: RotationBatch;
  // matrices
  rotationX(angle: number): Mat3;
  rotationY(angle: number): Mat3;
  rotationZ(angle: number): Mat3;
  matrixFromFrameAxes(i1: Vec3, j1: Vec3, k1: Vec3): Mat3;
  matMul(a: Mat3, b: Mat3): Mat3;
  matApply(m: Mat3, v: Vec3): Vec3;
  matTranspose(m: Mat3): Mat3;
  matDeterminant(m: Mat3): number;
  crossMatrix(u: Vec3): Mat3;
  rotationDefect(m: Mat3, tolerance?: number): RotationDefect;
  nearestRotation(m: Mat3): Mat3;
  slideNormalization(m: Mat3): Mat3;
  // Euler angles
  matrixFromEuler(seq: EulerSequence, kind: EulerKind, angles: Vec3): Mat3;
  quatFromEuler(seq: EulerSequence, kind: EulerKind, angles: Vec3): Quat;
  eulerFromMatrix(seq: EulerSequence, kind: EulerKind, m: Mat3): EulerAngles;
  eulerFromQuat(seq: EulerSequence, kind: EulerKind, q: Quat): EulerAngles;
  wrapAngle(angle: number): number;
  // axis–angle and vectors
  matrixFromAxisAngle(axis: Vec3, angle: number): Mat3;
  axisAngleFromMatrix(m: Mat3): AxisAngle;
  matrixFromRotationVector(v: Vec3): Mat3;
  rotationVectorFromMatrix(m: Mat3): Vec3;
  quatFromRotationVector(v: Vec3): Quat;
  rotationVectorFromQuat(q: Quat): Vec3;
  gibbsVectorFromQuat(q: Quat): Vec3;
  quatFromGibbsVector(g: Vec3): Quat;
  mrpFromQuat(q: Quat): Vec3;
  quatFromMrp(p: Vec3): Quat;
  // quaternions
  quatAdd(a: Quat, b: Quat): Quat;
  quatMultiply(a: Quat, b: Quat): Quat;
  quatConjugate(q: Quat): Quat;
  quatNorm(q: Quat): number;
  quatInverse(q: Quat): Quat;
  quatNormalize(q: Quat): Quat;
  quatExp(q: Quat): Quat;
  quatLog(q: Quat): Quat;
  quatPow(q: Quat, t: number): Quat;
  quatFromAxisAngle(axis: Vec3, angle: number): Quat;
  axisAngleFromQuat(q: Quat): AxisAngle;
  matrixFromQuat(q: Quat): Mat3;
  quatFromMatrix(m: Mat3): Quat;
  quatRotate(q: Quat, p: Vec3): Vec3;
  rotateAboutPoint(q: Quat, c: Vec3, p: Vec3): Vec3;
  quatCanonical(q: Quat): Quat;
  geodesicAngle(a: Quat, b: Quat): number;
  geodesicAngleMatrices(a: Mat3, b: Mat3): number;
  isUnitQuat(q: Quat, tolerance?: number): boolean;
  // interpolation
  lerp(q0: Quat, q1: Quat, t: number): Quat;
  nlerp(q0: Quat, q1: Quat, t: number): Quat;
  slerp(q0: Quat, q1: Quat, t: number, longWay?: boolean): Quat;
  slerpByPower(q0: Quat, q1: Quat, t: number): Quat;
  interpolate(method: InterpolationMethod, q0: Quat, q1: Quat, t: number): Quat;
  angularSpeedAlong(method: InterpolationMethod, q0: Quat, q1: Quat, samples: number): number[];
  // drift and rigid motions
  compositionDrift(axis: Vec3, stepAngle: number, steps: number): DriftReport;
  dualQuatFromRotationTranslation(q: Quat, t: Vec3): DualQuat;
  dualQuatTranslation(dq: DualQuat): Vec3;
  dualQuatMultiply(a: DualQuat, b: DualQuat): DualQuat;
  dualQuatTransformPoint(dq: DualQuat, p: Vec3): Vec3;
  dualQuatBlend(dqs: DualQuat[], weights: number[]): DualQuat;
}

export function loadRotationCore(options?: { wasmBinary?: ArrayBuffer | Uint8Array }): Promise<RotationCore>;
export const EULER_SEQUENCES: readonly EulerSequence[];
