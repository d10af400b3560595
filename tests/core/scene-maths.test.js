import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore } from './load.js';
import { PI, R, apply, eulerMatrix, maxDiff, mul, qrotate, random, SEQUENCES } from './reference.js';

// The maths the widgets used to assemble in JS, now in the core (wasm/src/euler.cpp, quaternion.cpp), through
// WebAssembly against the independent reference (reference.js).

let core;
beforeAll(async () => {
  core = await loadCore();
});

const KINDS = ['intrinsic', 'extrinsic'];
const deg = (d) => (d * PI) / 180;
const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];
/** The first `steps` whole factors, on the right (intrinsic) or on the left (extrinsic). */
const partial = (seq, kind, angles, steps) =>
  [0, 1, 2]
    .slice(0, steps)
    .reduce(
      (m, i) => (kind === 'intrinsic' ? mul(m, R[seq[i]](angles[i])) : mul(R[seq[i]](angles[i]), m)),
      IDENTITY,
    );

describe('eulerPartialProduct and eulerStepAxis', () => {
  it.each(SEQUENCES)('%s: whole steps are the partial products, 3 steps the whole matrix', (seq) => {
    const angles = [0.4, -1.1, 2.3];
    for (const kind of KINDS) {
      for (let k = 0; k <= 3; k++)
        expect(
          maxDiff(core.eulerPartialProduct(seq, kind, angles, k), partial(seq, kind, angles, k)),
        ).toBeLessThan(1e-15);
      expect(
        maxDiff(core.eulerPartialProduct(seq, kind, angles, 3), eulerMatrix(seq, kind, angles)),
      ).toBeLessThan(1e-15);
    }
  });

  it('turns a step part of the way and clamps progress to [0, 3]', () => {
    expect(
      maxDiff(core.eulerPartialProduct('ZYZ', 'intrinsic', [1, 0.8, 1], 1.5), mul(R.Z(1), R.Y(0.4))),
    ).toBeLessThan(1e-15);
    expect(core.eulerPartialProduct('ZYZ', 'intrinsic', [1, 0.8, 1], -1)).toEqual(IDENTITY);
    expect(core.eulerPartialProduct('XYZ', 'extrinsic', [1, 2, 3], 9)).toEqual(
      core.eulerPartialProduct('XYZ', 'extrinsic', [1, 2, 3], 3),
    );
  });

  it.each(SEQUENCES)(
    '%s: the step axes are the moving axes (intrinsic) and the fixed ones (extrinsic)',
    (seq) => {
      const angles = [deg(70), deg(-35), deg(20)];
      for (let k = 0; k < 3; k++) {
        const unit = [0, 0, 0];
        unit['XYZ'.indexOf(seq[k])] = 1;
        expect(core.eulerStepAxis(seq, 'extrinsic', angles, k)).toEqual(unit);
        expect(
          maxDiff(
            core.eulerStepAxis(seq, 'intrinsic', angles, k),
            apply(partial(seq, 'intrinsic', angles, k), unit),
          ),
        ).toBeLessThan(1e-15);
      }
    },
  );

  it('says what is wrong with a bad step or sequence', () => {
    expect(() => core.eulerStepAxis('ZYZ', 'intrinsic', [0, 0, 0], 3)).toThrow(
      'eulerStepAxis: index must be 0, 1 or 2 (the step), got 3',
    );
    expect(() => core.eulerPartialProduct('ZZY', 'intrinsic', [0, 0, 0], 1)).toThrow(
      'eulerPartialProduct: unknown Euler sequence "ZZY": use one of XYX XYZ XZX',
    );
    expect(() => core.eulerPartialProduct('ZYZ', 'intrinsic', [0, 0, 0], NaN)).toThrow(
      'eulerPartialProduct: progress must be a finite number, got NaN',
    );
  });
});

describe('otherReading', () => {
  it.each(SEQUENCES)(
    '%s: the reversed sequence, the other kind and the reversed angles give the same matrix',
    (seq) => {
      const angles = [0.3, 0.9, -1.4];
      for (const kind of KINDS) {
        const other = core.otherReading(seq, kind, angles);
        expect(other).toEqual({
          sequence: [...seq].reverse().join(''),
          kind: kind === 'intrinsic' ? 'extrinsic' : 'intrinsic',
          angles: [-1.4, 0.9, 0.3],
        });
        expect(
          maxDiff(eulerMatrix(seq, kind, angles), eulerMatrix(other.sequence, other.kind, other.angles)),
        ).toBeLessThan(1e-15);
      }
    },
  );
});

describe('eulerLockFamilyMember', () => {
  it.each(SEQUENCES)('%s: every member of the family at the lock rebuilds the matrix, both kinds', (seq) => {
    const middles = seq[0] === seq[2] ? [0, 180] : [90, -90];
    for (const kind of KINDS)
      for (const middle of middles) {
        const M = eulerMatrix(seq, kind, [deg(30), deg(middle), deg(40)]);
        const read = core.eulerFromMatrix(seq, kind, M);
        expect(read.gimbalLock).toBe(true);
        for (const free of [-2, 0.4, 3]) {
          const member = core.eulerLockFamilyMember(seq, kind, M, read.angles, free);
          expect(member.error).toBeLessThan(1e-12);
          expect(maxDiff(eulerMatrix(seq, kind, member.angles), M)).toBeLessThan(1e-12);
          expect(member.angles[kind === 'intrinsic' ? 2 : 0]).toBeCloseTo(free, 15);
        }
      }
  });

  it('keeps φ + ψ at ZYZ θ = 0 and φ − ψ at θ = π', () => {
    const at0 = eulerMatrix('ZYZ', 'intrinsic', [deg(30), 0, deg(40)]);
    const lock0 = core.eulerFromMatrix('ZYZ', 'intrinsic', at0).angles;
    const sum = core.eulerLockFamilyMember('ZYZ', 'intrinsic', at0, lock0, deg(25));
    expect(sum.relation).toBe('sum');
    expect(maxDiff(sum.angles, [deg(45), 0, deg(25)])).toBeLessThan(1e-12);
    const atPi = eulerMatrix('ZYZ', 'intrinsic', [deg(30), PI, deg(40)]);
    const lockPi = core.eulerFromMatrix('ZYZ', 'intrinsic', atPi).angles;
    expect(core.eulerLockFamilyMember('ZYZ', 'intrinsic', atPi, lockPi, 1).relation).toBe('difference');
  });
});

describe('quatShortestArc', () => {
  it('turns a onto b by the angle between them, about an axis orthogonal to both', () => {
    const rng = random(11);
    for (let n = 0; n < 200; n++) {
      const [a, b] = [0, 1].map(() => qrotate(rng.quaternion(), [0, 0, 1]));
      const q = core.quatShortestArc(a, b, [1, 0, 0]);
      expect(maxDiff(qrotate(q, a), b)).toBeLessThan(1e-14);
      const cos = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
      expect(2 * Math.acos(Math.min(1, Math.abs(q[0])))).toBeCloseTo(Math.acos(cos), 7);
      const axis = q.slice(1);
      expect(Math.abs(axis[0] * a[0] + axis[1] * a[1] + axis[2] * a[2])).toBeLessThan(1e-15);
    }
  });

  it('is the half-turn about the fallback axis, made orthogonal, when b = −a', () => {
    expect(core.quatShortestArc([0, 0, 2], [0, 0, -1], [1, 0, 1])).toEqual([0, 1, 0, 0]);
    expect(() => core.quatShortestArc([1, 0, 0], [-1, 0, 0], [3, 0, 0])).toThrow(
      'quatShortestArc: fallbackAxis must not be parallel to a',
    );
    expect(() => core.quatShortestArc([0, 0, 0], [1, 0, 0], [0, 1, 0])).toThrow(
      'quatShortestArc: a must be a non-zero vector',
    );
  });
});
