import { beforeAll, describe, expect, it } from 'vitest';
import { Object3D, Vector3 } from 'three';
import {
  coreFromQuaternion,
  matrix4FromCore,
  quaternionFromCore,
  setObjectRotation,
} from '../../web/scene/adapter.js';
import { loadRotationCore } from '../../web/core/rotation-core.js';

let core;
beforeAll(async () => {
  core = await loadRotationCore();
});

describe('the adapter from the core to three.js', () => {
  it('puts a row-major matrix in the right slots: three.js then maps vectors exactly as the core does', () => {
    const R = core.matrixFromEuler('ZYX', 'intrinsic', [0.3, -0.7, 1.1]);
    const m4 = matrix4FromCore(R);
    // three.js stores column-major: element [4*c + r] is row r, column c
    for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(m4.elements[4 * c + r]).toBe(R[3 * r + c]);
    const v = [0.2, -1.5, 0.9];
    const drawn = new Vector3(...v).applyMatrix4(m4);
    const computed = core.matApply(R, v);
    expect(drawn.x).toBeCloseTo(computed[0], 12);
    expect(drawn.y).toBeCloseTo(computed[1], 12);
    expect(drawn.z).toBeCloseTo(computed[2], 12);
  });

  it('puts a non-symmetric matrix the right way round (a transposed adapter would fail here)', () => {
    const Rz90 = core.rotationZ(Math.PI / 2); // x → y
    const x = new Vector3(1, 0, 0).applyMatrix4(matrix4FromCore(Rz90));
    expect([x.x, x.y, x.z].map((n) => Math.round(n))).toEqual([0, 1, 0]);
  });

  it('reorders [w, x, y, z] into three.js x, y, z, w, and the rotation it draws is the core one', () => {
    const q = core.quatFromAxisAngle([1, 2, 2], 1.2);
    const tq = quaternionFromCore(q);
    expect([tq.w, tq.x, tq.y, tq.z]).toEqual(q);
    const p = [0.5, -0.25, 2];
    const drawn = new Vector3(...p).applyQuaternion(tq);
    const computed = core.quatRotate(q, p);
    expect(drawn.x).toBeCloseTo(computed[0], 12);
    expect(drawn.y).toBeCloseTo(computed[1], 12);
    expect(drawn.z).toBeCloseTo(computed[2], 12);
  });

  it('reads a three.js Quaternion back as [w, x, y, z]: the inverse of quaternionFromCore', () => {
    const q = core.quatFromEuler('ZYX', 'intrinsic', [0.4, 0.2, -0.9]);
    const three = quaternionFromCore(q);
    expect([three.x, three.y, three.z, three.w]).toEqual([q[1], q[2], q[3], q[0]]);
    expect(coreFromQuaternion(three)).toEqual(q);
  });

  it('poses an object by the core matrix itself, and refuses wrong shapes', () => {
    const object = new Object3D();
    const R = core.rotationX(0.4);
    setObjectRotation(object, R, [1, 2, 3]);
    expect(object.matrixAutoUpdate).toBe(false);
    expect(object.matrix.elements.slice(12, 15)).toEqual([1, 2, 3]);
    expect(() => matrix4FromCore([1, 0, 0])).toThrow(/9 entries/);
    expect(() => quaternionFromCore([1, 0, 0])).toThrow(/4 entries/);
  });
});
