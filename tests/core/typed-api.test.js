import { beforeAll, describe, expect, it } from 'vitest';
import { CORE_FUNCTIONS } from '../../web/core/core-api-table.js';
import { loadRotationCore } from '../../web/core/rotation-core.js';

// One typed call of every function of the facade. `npm run lint` type-checks this file against the generated
// rotation-core.d.ts (tsconfig.core.json), so a signature that drifts in the table breaks the lint; vitest runs the
// same calls on the WebAssembly build, so a type that does not match what the module does breaks the test.

/** @typedef {import('../../web/core/rotation-core.js').RotationCore} RotationCore */
/** @typedef {import('../../web/core/rotation-core.js').Vec3} Vec3 */
/** @typedef {import('../../web/core/rotation-core.js').Quat} Quat */
/** @typedef {import('../../web/core/rotation-core.js').Mat3} Mat3 */
/** @typedef {import('../../web/core/rotation-core.js').DualQuat} DualQuat */

/** @type {RotationCore} */
let core;
beforeAll(async () => {
  core = await loadRotationCore();
});

/** @type {Vec3} */
const v = [0, 0.6, 0.8];
/** @type {Quat} */
const q = [0.5, 0.5, 0.5, 0.5];
/** @type {Mat3} */
const m = [0, -1, 0, 1, 0, 0, 0, 0, 1];
/** @type {DualQuat} */
const dq = { real: [1, 0, 0, 0], dual: [0, 0.5, 0, 0] };

/**
 * Every function, called as the d.ts says, with the property the result must have.
 * @type {Record<string, () => boolean>}
 */
const CALLS = {
  rotationX: () => core.rotationX(Math.PI / 2)[7] === 1,
  rotationY: () => core.rotationY(Math.PI / 2)[2] === 1,
  rotationZ: () => core.rotationZ(Math.PI / 2)[3] === 1,
  matrixFromFrameAxes: () => core.matrixFromFrameAxes([0, 1, 0], [-1, 0, 0], [0, 0, 1]).join() === m.join(),
  matMul: () => core.matMul(m, core.matTranspose(m)).join() === '1,0,0,0,1,0,0,0,1',
  matApply: () => core.matApply(m, [1, 0, 0]).join() === '0,1,0',
  matTranspose: () => core.matTranspose(m)[1] === 1,
  matDeterminant: () => core.matDeterminant(m) === 1,
  rotationDefect: () =>
    core.rotationDefect(m).isRotation && !core.rotationDefect([2, 0, 0, 0, 1, 0, 0, 0, 1], 1e-6).isRotation,
  nearestRotation: () => core.nearestRotation(m).join() === m.join(),
  slideNormalization: () => core.slideNormalization(m).length === 9,
  crossMatrix: () => core.crossMatrix([0, 0, 1])[1] === -1,
  eulerSequences: () => core.eulerSequences().length === 12,
  matrixFromEuler: () =>
    core.matrixFromEuler('ZYZ', 'intrinsic', [Math.PI / 2, 0, 0]).join() ===
    core.rotationZ(Math.PI / 2).join(),
  quatFromEuler: () => core.quatFromEuler('XYZ', 'extrinsic', [0, 0, 0])[0] === 1,
  eulerFromMatrix: () => core.eulerFromMatrix('ZYX', 'intrinsic', m).angles[0] === Math.PI / 2,
  eulerFromQuat: () => core.eulerFromQuat('ZYZ', 'intrinsic', [1, 0, 0, 0]).gimbalLock,
  wrapAngle: () => core.wrapAngle(3 * Math.PI) === Math.PI,
  otherReading: () => core.otherReading('ZYX', 'intrinsic', [1, 2, 3]).sequence === 'XYZ',
  eulerPartialProduct: () =>
    core.eulerPartialProduct('ZYX', 'extrinsic', [Math.PI / 2, 0, 0], 1).join() ===
    core.rotationZ(Math.PI / 2).join(),
  eulerStepAxis: () => core.eulerStepAxis('ZYX', 'extrinsic', [1, 2, 3], 2).join() === '1,0,0',
  eulerLockFamilyMember: () => {
    const locked = core.matrixFromEuler('ZYZ', 'intrinsic', [0.5, 0, 0.25]);
    const lock = core.eulerFromMatrix('ZYZ', 'intrinsic', locked).angles;
    return core.eulerLockFamilyMember('ZYZ', 'intrinsic', locked, lock, 0.5).relation === 'sum';
  },
  matrixFromAxisAngle: () => core.matrixFromAxisAngle([0, 0, 2], Math.PI / 2)[3] > 0.999,
  axisAngleFromMatrix: () => core.axisAngleFromMatrix(m).axis[2] === 1,
  rodriguesParts: () => core.rodriguesParts([0, 0, 2], Math.PI / 2, [1, 0, 1]).image[1] > 0.999,
  rodriguesTerms: () => core.rodriguesTerms([0, 0, 2], Math.PI / 2).matrix[3] > 0.999,
  axisAngleByTrace: () => {
    const r = core.axisAngleByTrace(m);
    return r.axisDefined && r.axis[2] === 1 && r.angle === Math.PI / 2;
  },
  axisAngleByAtan2: () => core.axisAngleByAtan2(m).axis[2] === 1,
  matrixFromRotationVector: () => core.matrixFromRotationVector([0, 0, 0])[0] === 1,
  rotationVectorFromMatrix: () => core.rotationVectorFromMatrix(m)[2] > 1.57,
  quatFromRotationVector: () => core.quatFromRotationVector([0, 0, 0])[0] === 1,
  rotationVectorFromQuat: () => core.rotationVectorFromQuat(q).length === 3,
  gibbsVectorFromQuat: () => core.gibbsVectorFromQuat(q).join() === '1,1,1',
  quatFromGibbsVector: () => core.quatFromGibbsVector([0, 0, 0])[0] === 1,
  mrpFromQuat: () => core.mrpFromQuat([1, 0, 0, 0]).join() === '0,0,0',
  quatFromMrp: () => core.quatFromMrp([0, 0, 0])[0] === 1,
  stereographicFromQuat: () => core.stereographicFromQuat([0, 0, 0, 1]).join() === '0,0,1',
  quatFromStereographic: () => core.quatFromStereographic([0, 0, 0])[0] === 1,
  angleFromQuatByAcos: () => core.angleFromQuatByAcos([0, 1, 0, 0]) === Math.PI,
  angleFromQuatByAtan2: () => core.angleFromQuatByAtan2([0, 1, 0, 0]) === Math.PI,
  quatAdd: () => core.quatAdd(q, q)[0] === 1,
  quatMultiply: () => core.quatMultiply([1, 0, 0, 0], q).join() === q.join(),
  quatConjugate: () => core.quatConjugate(q)[1] === -0.5,
  quatNorm: () => core.quatNorm(q) === 1,
  quatInverse: () => core.quatInverse([2, 0, 0, 0])[0] === 0.5,
  quatNormalize: () => core.quatNormalize([2, 0, 0, 0])[0] === 1,
  quatExp: () => core.quatExp([0, 0, 0, 0])[0] === 1,
  quatLog: () => core.quatLog([1, 0, 0, 0])[0] === 0,
  quatPow: () => core.quatPow([1, 0, 0, 0], 0.5)[0] === 1,
  quatFromAxisAngle: () => core.quatFromAxisAngle(v, 0)[0] === 1,
  axisAngleFromQuat: () => core.axisAngleFromQuat([1, 0, 0, 0]).angle === 0,
  matrixFromQuat: () => core.matrixFromQuat([1, 0, 0, 0])[4] === 1,
  quatFromMatrix: () => core.quatFromMatrix([1, 0, 0, 0, 1, 0, 0, 0, 1])[0] === 1,
  quatRotate: () => core.quatRotate([1, 0, 0, 0], v).join() === v.join(),
  rotateAboutPoint: () =>
    core.rotateAboutPoint([1, 0, 0, 0], [1, 2, 3], v).every((x, i) => Math.abs(x - v[i]) < 1e-15),
  quatCanonical: () => core.quatCanonical([-1, 0, 0, 0])[0] === 1,
  geodesicAngle: () => core.geodesicAngle(q, q) === 0,
  geodesicAngleMatrices: () => core.geodesicAngleMatrices(m, m) === 0,
  quatShortestArc: () => core.quatShortestArc([1, 0, 0], [-1, 0, 0], [0, 0, 1]).join() === '0,0,0,1',
  isUnitQuat: () => core.isUnitQuat(q) && !core.isUnitQuat([2, 0, 0, 0], 0.5),
  quatFromMatrixBySlide: () => Math.abs(core.quatFromMatrixBySlide(m)[0] - Math.SQRT1_2) < 1e-15,
  quatFromMatrixByTrace: () => Math.abs(core.quatFromMatrixByTrace(m)[3] - Math.SQRT1_2) < 1e-15,
  quatFromMatrixBranch: () => core.quatFromMatrixBranch(m) === 'w',
  angleFromQuatBySlide: () => core.angleFromQuatBySlide([-Math.SQRT1_2, 0, 0, Math.SQRT1_2]) > 1.57,
  quatProductParts: () => core.quatProductParts([0, 1, 0, 0], [0, 0, 1, 0]).cross[2] === 1,
  quatCommutatorAngle: () => core.quatCommutatorAngle(q, q) === 0,
  operationCounts: () => core.operationCounts()[1].multiplications === 16,
  compositionDriftFloat: () => core.compositionDriftFloat(q, 3, 0).steps.join() === '1,2,3',
  lerp: () => core.lerp([1, 0, 0, 0], [0, 1, 0, 0], 0.5).join() === '0.5,0.5,0,0',
  nlerp: () => core.nlerp([1, 0, 0, 0], [0, 1, 0, 0], 0)[0] === 1,
  slerp: () => core.slerp([1, 0, 0, 0], q, 1, false).join() === q.join(),
  slerpByPower: () => core.slerpByPower([1, 0, 0, 0], q, 0)[0] === 1,
  interpolate: () => core.interpolate('nlerp', [1, 0, 0, 0], q, 1).length === 4,
  angularSpeedAlong: () => core.angularSpeedAlong('slerp', [1, 0, 0, 0], q, 3).length === 3,
  slerpNaive: () => Math.abs(core.slerpNaive([1, 0, 0, 0], [0, 1, 0, 0], 0.5)[1] - Math.SQRT1_2) < 1e-15,
  interpolationPath: () =>
    core.interpolationPath('euler', [1, 0, 0, 0], q, 3, { seq: 'ZYX', kind: 'intrinsic' }).quats.length ===
    12,
  alignKeySigns: () =>
    core.alignKeySigns([
      [1, 0, 0, 0],
      [-1, 0, 0, 0],
    ])[1][0] === 1,
  squadControlPoints: () => core.squadControlPoints([[1, 0, 0, 0], q]).length === 2,
  squad: () => core.squad([[1, 0, 0, 0], q], [[1, 0, 0, 0], q], 0)[0] === 1,
  piecewiseSlerp: () => core.piecewiseSlerp([[1, 0, 0, 0], q], 1).length === 4,
  keyframePath: () => core.keyframePath('squad', [[1, 0, 0, 0], q], 3).angularSpeed.length === 3,
  keyframeAngularVelocity: () =>
    core.keyframeAngularVelocity('piecewise-slerp', [[1, 0, 0, 0], q], 0.5).length === 3,
  dampedSlerpFactor: () => core.dampedSlerpFactor(0, 1) === 0,
  turnTowards: () => core.turnTowards([1, 0, 0, 0], q, 1, 0.1, 2).angleToTarget.length === 2,
  compositionDrift: () => core.compositionDrift([0, 0, 1], 0.01, 10).doubleQuatNormError < 1e-12,
  dualQuatFromRotationTranslation: () =>
    core.dualQuatFromRotationTranslation([1, 0, 0, 0], [1, 0, 0]).dual[1] === 0.5,
  dualQuatTranslation: () => core.dualQuatTranslation(dq).join() === '1,0,0',
  dualQuatMultiply: () => core.dualQuatMultiply(dq, dq).dual[1] === 1,
  dualQuatTransformPoint: () => core.dualQuatTransformPoint(dq, [0, 0, 0]).join() === '1,0,0',
  dualQuatBlend: () => core.dualQuatBlend([dq], [1]).real[0] === 1,
  // Lesson 7: dq is the translation by (1, 0, 0).
  rigidMotionMatrix: () => core.rigidMotionMatrix([1, 0, 0, 0], [1, 2, 3])[7] === 2,
  rigidMotionFromMatrix: () => core.rigidMotionFromMatrix(core.dualQuatToMatrix(dq)).t.join() === '1,0,0',
  rigidMotionCompose: () =>
    core.rigidMotionCompose({ q, t: [0, 0, 0] }, { q: [1, 0, 0, 0], t: [1, 0, 0] }).t.join() === '0,1,0',
  rotationAboutPoint: () => core.rotationAboutPoint([0, 0, 0, 1], [1, 0, 0]).t.join() === '2,0,0',
  dualNumberProduct: () => core.dualNumberProduct([0, 1], [0, 1]).join() === '0,0',
  dualNumberApply: () => core.dualNumberApply('square', [3, 1]).join() === '9,6',
  dualQuatConjugate: () => core.dualQuatConjugate(dq).dual[1] === -0.5,
  dualQuatConjugateCombined: () => core.dualQuatConjugateCombined(dq).dual[1] === 0.5,
  dualQuatNorm: () => core.dualQuatNorm(dq).real === 1,
  dualQuatNormalize: () => core.dualQuatNormalize(dq).dual[1] === 0.5,
  dualQuatToMatrix: () => core.dualQuatToMatrix(dq)[3] === 1,
  dualQuatFromMatrix: () => core.dualQuatFromMatrix(core.dualQuatToMatrix(dq)).dual[1] === 0.5,
  dualQuatScrew: () => core.dualQuatScrew(dq).pureTranslation,
  dualQuatFromScrew: () =>
    core.dualQuatFromScrew({ angle: 0, slide: 1, direction: [1, 0, 0], point: [0, 0, 0] }).dual[1] === 0.5,
  sclerp: () => core.sclerp({ real: [1, 0, 0, 0], dual: [0, 0, 0, 0] }, dq, 0.5).dual[1] === 0.25,
  rigidInterpolationPath: () => core.rigidInterpolationPath('separate', dq, dq, 2).translations[3] === 1,
  linearBlendRigid: () => core.linearBlendRigid([{ q, t: [0, 0, 0] }], [1]).determinant > 0.999,
  readNumber: () =>
    core.readNumber('90°', 'degrees').value === 90 &&
    core.readNumber('90°').code === 'degree-sign-not-allowed',
};

describe('one typed call of every facade function', () => {
  it('covers the whole table', () => {
    expect(Object.keys(CALLS).sort()).toEqual(CORE_FUNCTIONS.map((f) => f.name).sort());
  });

  it.each(Object.entries(CALLS))('%s', (_name, call) => {
    expect(call()).toBe(true);
  });

  it('types the batch too', () => {
    const out = new Float64Array(4);
    expect(core.batch.quatMultiply(new Float64Array(q), new Float64Array([1, 0, 0, 0]), out)).toBe(out);
    expect(core.batch.matrixFromEuler('ZYZ', 'intrinsic', new Float64Array(3))[0]).toBe(1);
    expect(core.batch.stereographicFromQuats(new Float64Array([1, 0, 0, 0]))[0]).toBe(0);
    expect(core.batch.randomQuatsUniform(2, 1, new Float64Array(8))).toHaveLength(8);
    expect(core.batch.randomQuatsEulerUniform(2, 1, 'ZYZ')).toHaveLength(8);
  });
});
