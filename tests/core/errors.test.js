// Bad input through the JS API: every case throws an Error whose message says what was wrong,
// and the module keeps working afterwards.
import { beforeAll, describe, expect, test } from 'vitest';
import { core } from './load.js';

let c;
beforeAll(async () => {
  c = await core();
});

const CASES = [
  ['NaN angle', () => c.rotationX(NaN), /rotationX: angle must be a finite number, got NaN/],
  [
    'Infinity in a vector',
    () => c.quatRotate([1, 0, 0, 0], [Infinity, 0, 0]),
    /p\[0\] must be a finite number, got Infinity/,
  ],
  [
    'NaN in a matrix',
    () => c.rotationDefect([1, 0, 0, 0, NaN, 0, 0, 0, 1]),
    /row 2, column 2\) must be a finite number/,
  ],
  ['zero quaternion', () => c.quatNormalize([0, 0, 0, 0]), /quatNormalize: q must be a non-zero quaternion/],
  ['zero quaternion inverse', () => c.quatInverse([0, 0, 0, 0]), /non-zero quaternion/],
  [
    'non-unit quaternion',
    () => c.matrixFromQuat([2, 0, 0, 0]),
    /must be a unit quaternion \(its norm is 2\)/,
  ],
  ['zero axis', () => c.quatFromAxisAngle([0, 0, 0], 1), /axis must be a non-zero vector/],
  ['zero axis (Rodrigues)', () => c.matrixFromAxisAngle([0, 0, 0], 1), /axis must be a non-zero vector/],
  ['non-orthogonal matrix', () => c.quatFromMatrix([1, 0.5, 0, 0, 1, 0, 0, 0, 1]), /is not a rotation/],
  [
    'reflection',
    () => c.eulerFromMatrix('ZYZ', 'intrinsic', [1, 0, 0, 0, 1, 0, 0, 0, -1]),
    /is not a rotation/,
  ],
  [
    'unknown sequence',
    () => c.matrixFromEuler('XXZ', 'intrinsic', [0, 0, 0]),
    /unknown Euler sequence "XXZ"/,
  ],
  ['unknown kind', () => c.matrixFromEuler('ZYZ', 'moving', [0, 0, 0]), /"intrinsic" or "extrinsic"/],
  [
    'wrong length',
    () => c.quatFromMatrix([1, 0, 0]),
    /m must be a 3×3 matrix \(9 numbers, row-major\), got an array of 3/,
  ],
  [
    'string for a vector',
    () => c.quatRotate([1, 0, 0, 0], 'abc'),
    /p must be a vector \[x, y, z\], got the string "abc"/,
  ],
  ['string in an array', () => c.quatRotate([1, 0, 0, 0], [1, 'a', 0]), /p must be a vector/],
  ['missing argument', () => c.matMul([1, 0, 0, 0, 1, 0, 0, 0, 1]), /matMul: missing argument b/],
  ['too many arguments', () => c.rotationX(1, 2), /rotationX takes 1 arguments, got 2/],
  ['string for a number', () => c.rotationZ('1'), /angle must be a number, got the string "1"/],
  ['singular matrix', () => c.nearestRotation([0, 0, 0, 0, 0, 0, 0, 0, 0]), /singular/],
  ['Gibbs vector at 180°', () => c.gibbsVectorFromQuat([0, 1, 0, 0]), /infinite/],
  ['antipodal long slerp', () => c.slerp([1, 0, 0, 0], [1, 0, 0, 0], 0.5, true), /no unique path/],
  [
    'unknown interpolation',
    () => c.interpolate('cubic', [1, 0, 0, 0], [1, 0, 0, 0], 0.5),
    /unknown interpolation method/,
  ],
  ['non-integer steps', () => c.compositionDrift([1, 0, 0], 0.1, 1.5), /steps must be an integer/],
  ['zero steps', () => c.compositionDrift([1, 0, 0], 0.1, 0), /steps must be between 1/],
  ['bad dual quaternion', () => c.dualQuatTranslation({ real: [1, 0, 0] }), /dq.real must be a quaternion/],
  ['empty blend', () => c.dualQuatBlend([], []), /at least one/],
  [
    'blend weight count',
    () => c.dualQuatBlend([{ real: [1, 0, 0, 0], dual: [0, 0, 0, 0] }], [1, 2]),
    /one weight per/,
  ],
  [
    'batch: not a Float64Array',
    () => c.batch.quatMultiply([1, 0, 0, 0], new Float64Array(4)),
    /a must be a Float64Array/,
  ],
  ['batch: ragged', () => c.batch.matrixFromQuat(new Float64Array(6)), /multiple of 4 numbers, got 6/],
  [
    'batch: mismatched',
    () => c.batch.quatMultiply(new Float64Array(4), new Float64Array(8)),
    /different numbers of items/,
  ],
  [
    'batch: bad item',
    () => c.batch.matrixFromQuat(new Float64Array([1, 0, 0, 0, 0, 0, 0, 0])),
    /batch.matrixFromQuat: q, item 1: must be a unit quaternion \(its norm is 0\)/,
  ],
];

describe('bad input', () => {
  test.each(CASES)('%s gives a clear Error', (_name, call, message) => {
    let error;
    try {
      call();
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(Error);
    expect(error.message).toMatch(message);
  });

  test('the module keeps working after every error', () => {
    for (const [, call] of CASES) {
      try {
        call();
      } catch {
        // expected
      }
    }
    expect(c.quatNormalize([3, 0, 4, 0])).toEqual([0.6, 0, 0.8, 0]);
    const big = new Float64Array(4 * 100000).map((_, i) => (i % 4 === 0 ? 1 : 0));
    expect(c.batch.quatMultiply(big, big)).toHaveLength(400000);
  });
});
