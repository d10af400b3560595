import { beforeAll, describe, expect, it } from 'vitest';
import { EULER_SEQUENCES, loadRotationCore } from '../../web/core/rotation-core.js';
import {
  gimbalPoses,
  isProperSequence,
  lockFamilyMember,
  orientationAt,
  otherReading,
  stepAxis,
  thirdAxis,
} from '../../web/scene/euler-steps.js';
import {
  ALL_SEQUENCES,
  degreesTex,
  formatDegrees,
  formatTriple,
  pickKind,
  pickSequence,
  productTex,
  stepAxisName,
} from '../../web/controls/euler-angle-input/euler-angle-input.js';

// The step-by-step orientations the Euler widgets draw, checked against the core's own matrixFromEuler.

let core;
beforeAll(async () => {
  core = await loadRotationCore();
});

const deg = (d) => (d * Math.PI) / 180;
const KINDS = ['intrinsic', 'extrinsic'];
const close = (a, b) => expect(core.geodesicAngleMatrices(a, b)).toBeLessThan(1e-12);

describe('orientationAt', () => {
  it.each(EULER_SEQUENCES)('%s: the whole sequence is the core’s matrixFromEuler, both kinds', (sequence) => {
    const angles = [0.4, -1.1, 2.3];
    for (const kind of KINDS)
      close(orientationAt(core, sequence, kind, angles, 3), core.matrixFromEuler(sequence, kind, angles));
  });

  it('multiplies on the right for intrinsic, on the left for extrinsic', () => {
    const [a, b] = [deg(50), deg(35)];
    close(
      orientationAt(core, 'ZYX', 'intrinsic', [a, b, 0.7], 2),
      core.matMul(core.rotationZ(a), core.rotationY(b)),
    );
    close(
      orientationAt(core, 'ZYX', 'extrinsic', [a, b, 0.7], 2),
      core.matMul(core.rotationY(b), core.rotationZ(a)),
    );
  });

  it('turns a step part of the way by that fraction of its angle, and starts at the identity', () => {
    close(orientationAt(core, 'ZYZ', 'intrinsic', [1, 1, 1], 0), core.rotationX(0));
    close(
      orientationAt(core, 'ZYZ', 'intrinsic', [1, 0.8, 1], 1.5),
      core.matMul(core.rotationZ(1), core.rotationY(0.4)),
    );
    close(
      orientationAt(core, 'XYZ', 'extrinsic', [1, 1, 1], 7),
      core.matrixFromEuler('XYZ', 'extrinsic', [1, 1, 1]),
    );
  });

  it('ends the intrinsic ABC (a, b, c) and the extrinsic CBA (c, b, a) in the same orientation (claim 8)', () => {
    for (const sequence of EULER_SEQUENCES) {
      const angles = [0.3, 0.9, -1.4];
      const other = otherReading(sequence, 'intrinsic', angles);
      expect(other.kind).toBe('extrinsic');
      close(
        orientationAt(core, sequence, 'intrinsic', angles, 3),
        orientationAt(core, other.sequence, other.kind, other.angles, 3),
      );
    }
    // The JS bookkeeping (no core needed) follows the core's rule, for every sequence and kind.
    for (const sequence of EULER_SEQUENCES)
      for (const kind of KINDS)
        expect(otherReading(sequence, kind, [0.1, 0.2, 0.3])).toEqual(
          core.otherReading(sequence, kind, [0.1, 0.2, 0.3]),
        );
    expect(otherReading('ZYX', 'intrinsic', [1, 2, 3])).toEqual({
      sequence: 'XYZ',
      kind: 'extrinsic',
      angles: [3, 2, 1],
    });
  });
});

describe('stepAxis and gimbalPoses', () => {
  it('gives the moving axis for intrinsic steps and the fixed axis for extrinsic ones', () => {
    const angles = [deg(90), deg(30), 0];
    stepAxis(core, 'ZYZ', 'intrinsic', angles, 1).forEach((c, i) => expect(c).toBeCloseTo([-1, 0, 0][i], 12));
    expect(stepAxis(core, 'ZYZ', 'extrinsic', angles, 1)).toEqual([0, 1, 0]);
  });

  it('poses ring k by the partial product, the last being the whole rotation', () => {
    const angles = [0.5, 0.6, 0.7];
    const poses = gimbalPoses(core, 'ZXZ', angles);
    close(poses[0], core.rotationZ(0.5));
    close(poses[2], core.matrixFromEuler('ZXZ', 'intrinsic', angles));
  });

  it('spans only a plane at the lock: the determinant of the three ring axes is |sin θ| or |cos θ|', () => {
    for (const [sequence, middle, expected] of [
      ['ZYZ', 40, Math.sin(deg(40))],
      ['ZYZ', 0, 0],
      ['ZYX', 90, 0],
      ['ZYX', 20, Math.cos(deg(20))],
    ]) {
      const angles = [deg(30), deg(middle), deg(40)];
      const axes = [0, 1, 2].map((k) => stepAxis(core, sequence, 'intrinsic', angles, k));
      expect(Math.abs(core.matDeterminant(core.matrixFromFrameAxes(...axes)))).toBeCloseTo(expected, 12);
    }
  });
});

describe('lockFamilyMember', () => {
  it.each(EULER_SEQUENCES)(
    '%s: every member of the family at the lock rebuilds the matrix (both kinds)',
    (sequence) => {
      const middles = isProperSequence(sequence) ? [0, 180] : [90, -90];
      for (const kind of KINDS) {
        for (const middle of middles) {
          const M = core.matrixFromEuler(sequence, kind, [deg(30), deg(middle), deg(40)]);
          const read = core.eulerFromMatrix(sequence, kind, M);
          expect(read.gimbalLock).toBe(true);
          for (const free of [-2, 0.4, 3]) {
            const member = lockFamilyMember(core, sequence, kind, M, read.angles, free);
            expect(member.error).toBeLessThan(1e-12);
            close(core.matrixFromEuler(sequence, kind, member.angles), M);
          }
        }
      }
    },
  );

  it('finds the sum at ZYZ θ = 0 and the difference at θ = π (the prose’s family)', () => {
    const at0 = core.matrixFromEuler('ZYZ', 'intrinsic', [deg(30), 0, deg(40)]);
    const member = lockFamilyMember(
      core,
      'ZYZ',
      'intrinsic',
      at0,
      core.eulerFromMatrix('ZYZ', 'intrinsic', at0).angles,
      deg(25),
    );
    expect(member.relation).toBe('sum');
    member.angles.forEach((a, i) => expect(a).toBeCloseTo(deg([45, 0, 25][i]), 12));
    const atPi = core.matrixFromEuler('ZYZ', 'intrinsic', [deg(30), Math.PI, deg(40)]);
    expect(
      lockFamilyMember(
        core,
        'ZYZ',
        'intrinsic',
        atPi,
        core.eulerFromMatrix('ZYZ', 'intrinsic', atPi).angles,
        1,
      ).relation,
    ).toBe('difference');
  });

  it('names the direction a locked rig cannot start', () => {
    expect(thirdAxis('Z', 'Y')).toBe('X');
    expect(thirdAxis('X', 'Z')).toBe('Y');
  });
});

describe('the Euler controls’ labels and formats', () => {
  it('names the axes with primes (intrinsic) or the index 0 (extrinsic)', () => {
    expect(['ZYX'].flatMap((s) => [0, 1, 2].map((i) => stepAxisName(s, 'intrinsic', i).text))).toEqual([
      'z',
      'y′',
      'x″',
    ]);
    expect([0, 1, 2].map((i) => stepAxisName('XYZ', 'extrinsic', i).text)).toEqual(['x₀', 'y₀', 'z₀']);
  });

  it('writes the product in the order of the factors', () => {
    expect(productTex('ZYZ', 'intrinsic')).toBe('R_z(\\varphi)\\,R_y(\\theta)\\,R_z(\\psi)');
    expect(productTex('XYZ', 'extrinsic')).toBe('R_z(\\psi)\\,R_y(\\theta)\\,R_x(\\varphi)');
  });

  it('formats degrees without trailing zeros, with the French decimal comma', () => {
    expect(formatDegrees(30, 'en')).toBe('30°');
    expect(formatDegrees(0.1732, 'fr')).toBe('0,17°');
    expect(formatDegrees(-150.0000001, 'en')).toBe('−150°');
    expect(formatDegrees(-0.001, 'en')).toBe('0°');
    expect(degreesTex(-0.5, 'fr')).toBe('-0{,}5^\\circ');
    expect(formatTriple([deg(-60), deg(0.1732), deg(130)], 'fr')).toBe('(−60° ; 0,17° ; 130°)');
    expect(formatTriple([deg(70), 0, 0], 'en')).toBe('(70°, 0°, 0°)');
  });

  it('accepts only known sequences and kinds', () => {
    expect(ALL_SEQUENCES).toHaveLength(12);
    expect([...ALL_SEQUENCES].sort()).toEqual([...EULER_SEQUENCES].sort());
    expect(pickSequence('ABC', undefined, 'ZYZ')).toBe('ZYZ');
    expect(pickKind('sideways')).toBe('intrinsic');
    expect(pickKind(undefined, 'extrinsic')).toBe('extrinsic');
  });
});
