// The converter's claims about libraries (web/converter/euler-conventions.js, library-translator.js), checked against
// the libraries: three.js directly (it is in node_modules), scipy, GLM and Eigen through the table that
// scripts/library-conventions.py wrote with them (tests/site/library-conventions.json; docs/converter.md says how to
// regenerate it). Each claim is checked for every fixture of the table and, for Euler angles, all 24 conventions.
import { beforeAll, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { Euler, Matrix4, Quaternion } from 'three';
import { core as loadCore } from '../core/load.js';
import { diffUpToSign, maxDiff } from '../core/reference.js';
import { readTypedNumber, useNumberReader } from '../../web/controls/number-reader/number-reader.js';
import {
  EULER_CONVENTIONS,
  ROS_RPY,
  asIntrinsic,
  scipySequence,
  threeEuler,
} from '../../web/converter/euler-conventions.js';
import { librarySnippets, unityQuaternion } from '../../web/converter/library-translator.js';
import { parsePasted } from '../../web/converter/paste-parser.js';
import { PROPER_EULER_SEQUENCES, TAIT_BRYAN_SEQUENCES } from '../../web/core/euler-sequences.js';
import VERSIONS from '../../web/converter/library-versions.json';

const table = JSON.parse(readFileSync(new URL('./library-conventions.json', import.meta.url), 'utf8'));
const EPS = 1e-12;
let core;
beforeAll(async () => {
  core = await loadCore();
  useNumberReader(core);
});
const xyzw = (q) => [q[1], q[2], q[3], q[0]];
const fixtures = table.fixtures.map((f, index) => ({ ...f, index }));
/** The 3×3 rotation of a three.js Matrix4, row-major as the core writes it (elements are column-major). */
const rowMajor3 = (m4) => [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => m4.elements[4 * c + r]));
/** The numbers of one line of a snippet, read as the page reads a paste. */
const numbersOf = (line) => parsePasted(line, (t) => readTypedNumber(t, 'plain'));
const lineOf = (code, start) => code.split('\n').find((line) => line.includes(start));
/** The call `name(…)` of a snippet line, without what comes before it or its comment. */
const callOf = (code, name) => {
  const line = lineOf(code, name);
  return line.slice(line.indexOf(name)).split('//')[0].split('  #')[0].trim();
};

it('the table names the versions it came from, and the page shows the same ones', () => {
  expect(table.versions).toEqual(VERSIONS);
  for (const name of ['scipy', 'numpy', 'glm', 'eigen']) expect(VERSIONS[name]).toMatch(/^\d+\.\d+/);
  expect(fixtures.length).toBeGreaterThanOrEqual(4);
  expect(fixtures.some((f) => f.q[0] < 0)).toBe(true); // a w < 0 quaternion
  expect(fixtures.some((f) => f.q[0] === 0)).toBe(true); // a half turn
});

describe('scipy', () => {
  it.each(fixtures)(
    'from_quat is scalar last, scalar_first=True scalar first, as_quat scalar last (#$index)',
    (f) => {
      const m = core.matrixFromQuat(f.q);
      expect(maxDiff(table.scipy.fromQuatScalarLast[f.index], m)).toBeLessThan(EPS);
      expect(maxDiff(table.scipy.fromQuatScalarFirst[f.index], m)).toBeLessThan(EPS);
      expect(diffUpToSign(table.scipy.asQuat[f.index], xyzw(f.q))).toBeLessThan(EPS);
      expect(diffUpToSign(table.scipy.fromMatrixAsQuat[f.index], xyzw(f.q))).toBeLessThan(EPS);
    },
  );
  it.each(fixtures)('as_rotvec is the rotation vector, as_mrp the MRP of the w ≥ 0 sign (#$index)', (f) => {
    expect(diffUpToSign(table.scipy.asRotvec[f.index], core.rotationVectorFromQuat(f.q))).toBeLessThan(EPS);
    expect(diffUpToSign(table.scipy.asMrp[f.index], core.mrpFromQuat(core.quatCanonical(f.q)))).toBeLessThan(
      EPS,
    );
    if (f.q[0] !== 0) {
      expect(maxDiff(table.scipy.asRotvec[f.index], core.rotationVectorFromQuat(f.q))).toBeLessThan(EPS);
      expect(maxDiff(table.scipy.asMrp[f.index], core.mrpFromQuat(core.quatCanonical(f.q)))).toBeLessThan(
        EPS,
      );
    }
  });
  it('from_euler: upper case is intrinsic, lower case extrinsic, for all 24 conventions', () => {
    for (const { seq, kind } of EULER_CONVENTIONS) {
      const name = scipySequence(seq, kind);
      for (const f of fixtures) {
        const scipy = table.scipy.fromEuler[name][f.index];
        expect(maxDiff(scipy, core.matrixFromEuler(seq, kind, f.angles)), `${name} #${f.index}`).toBeLessThan(
          EPS,
        );
      }
    }
  });
  it('as_euler reads back in the same convention (a triple of the same rotation), for all 24', () => {
    for (const { seq, kind } of EULER_CONVENTIONS) {
      const name = scipySequence(seq, kind);
      for (const f of fixtures) {
        const back = core.matrixFromEuler(seq, kind, table.scipy.asEuler[name][f.index]);
        expect(maxDiff(back, core.matrixFromQuat(f.q)), `${name} #${f.index}`).toBeLessThan(1e-9);
      }
    }
  });
});

describe('GLM', () => {
  it.each(fixtures)(
    'dquat(w, x, y, z): the constructor takes w first, memory is x, y, z, w (#$index)',
    (f) => {
      expect(table.glm.quatMemory[f.index]).toEqual(xyzw(f.q));
      expect(maxDiff(table.glm.mat3Cast[f.index], core.matrixFromQuat(f.q))).toBeLessThan(EPS);
    },
  );
  it.each(fixtures)('angleAxis(angle, unit axis) is the core’s axis–angle quaternion (#$index)', (f) => {
    const axis = [f.q[1], f.q[2], f.q[3]];
    expect(maxDiff(table.glm.angleAxisWxyz[f.index], core.quatFromAxisAngle(axis, f.angles[0]))).toBeLessThan(
      EPS,
    );
  });
  it('eulerAngleABC(a, b, c) is intrinsic ABC, for all 12 sequences', () => {
    for (const seq of [...PROPER_EULER_SEQUENCES, ...TAIT_BRYAN_SEQUENCES])
      for (const f of fixtures)
        expect(
          maxDiff(table.glm.eulerAngle[seq][f.index], core.matrixFromEuler(seq, 'intrinsic', f.angles)),
          seq,
        ).toBeLessThan(EPS);
  });
});

describe('Eigen', () => {
  it.each(fixtures)('Quaterniond(w, x, y, z), coeffs() x, y, z, w, toRotationMatrix (#$index)', (f) => {
    expect(table.eigen.coeffs[f.index]).toEqual(xyzw(f.q));
    expect(maxDiff(table.eigen.toRotationMatrix[f.index], core.matrixFromQuat(f.q))).toBeLessThan(EPS);
  });
  it.each(fixtures)('a product of AngleAxisd is intrinsic (#$index)', (f) => {
    expect(
      maxDiff(table.eigen.angleAxisProductZYX[f.index], core.matrixFromEuler('ZYX', 'intrinsic', f.angles)),
    ).toBeLessThan(EPS);
  });
  it('eulerAngles(i, j, k) reads back intrinsic, its first angle in [0, π], for all 12 sequences', () => {
    for (const seq of [...PROPER_EULER_SEQUENCES, ...TAIT_BRYAN_SEQUENCES])
      for (const f of fixtures) {
        const e = table.eigen.eulerAngles[seq][f.index];
        expect(
          maxDiff(core.matrixFromEuler(seq, 'intrinsic', e), core.matrixFromQuat(f.q)),
          seq,
        ).toBeLessThan(1e-9);
        expect(e[0]).toBeGreaterThanOrEqual(0);
        expect(e[0]).toBeLessThanOrEqual(Math.PI + 1e-12);
      }
  });
});

describe('three.js (the site’s own copy, directly)', () => {
  it('Quaternion(x, y, z, w) and Matrix4.elements column-major', () => {
    for (const f of fixtures) {
      const m4 = new Matrix4().makeRotationFromQuaternion(new Quaternion(...xyzw(f.q)));
      expect(maxDiff(rowMajor3(m4), core.matrixFromQuat(f.q))).toBeLessThan(EPS);
    }
  });
  it('Euler(x, y, z, order): intrinsic orders, arguments about x, y, z; none for proper sequences (all 24)', () => {
    for (const { seq, kind } of EULER_CONVENTIONS) {
      for (const f of fixtures) {
        const e = threeEuler(seq, kind, f.angles);
        const intrinsicSeq = asIntrinsic(seq, kind, f.angles).seq;
        if (PROPER_EULER_SEQUENCES.includes(intrinsicSeq)) {
          expect(e).toBeNull();
          continue;
        }
        const m4 = new Matrix4().makeRotationFromEuler(new Euler(...e.xyz, e.order));
        expect(
          maxDiff(rowMajor3(m4), core.matrixFromEuler(seq, kind, f.angles)),
          `${seq} ${kind}`,
        ).toBeLessThan(EPS);
      }
    }
  });
});

describe('the snippets say what the libraries do', () => {
  it.each(fixtures)(
    'every number in each snippet builds the rotation shown, read by the library’s rules (#$index)',
    (f) => {
      const m = core.matrixFromQuat(f.q);
      for (const { seq, kind } of EULER_CONVENTIONS) {
        const [scipy, three, glm, eigen, ros, unity] = librarySnippets(core, f.q, { seq, kind }, 'rad');
        // scipy: from_quat as the parser reads a scipy call (scalar last), then the chosen convention's name
        const fromQuat = numbersOf(callOf(scipy.code, 'Rotation.from_quat(['));
        expect(fromQuat.order).toBe('xyzw');
        expect(diffUpToSign(fromQuat.numbers, xyzw(f.q))).toBeLessThan(1e-14);
        const euler = lineOf(scipy.code, 'from_euler');
        expect(euler).toContain(`'${scipySequence(seq, kind)}'`);
        const angles = numbersOf(euler.slice(euler.indexOf('['))).numbers;
        expect(maxDiff(core.matrixFromEuler(seq, kind, angles), m)).toBeLessThan(1e-12);
        // three.js: the constructor's numbers through three.js itself
        const q3 = numbersOf(callOf(three.code, 'new Quaternion(')).numbers;
        const e3 = lineOf(three.code, 'new Euler(');
        const order = e3.match(/'([XYZ]{3})'/)[1];
        const xyz = numbersOf(e3.slice(e3.indexOf('('), e3.lastIndexOf(','))).numbers;
        expect(
          maxDiff(rowMajor3(new Matrix4().makeRotationFromQuaternion(new Quaternion(...q3))), m),
        ).toBeLessThan(1e-12);
        expect(
          maxDiff(rowMajor3(new Matrix4().makeRotationFromEuler(new Euler(...xyz, order))), m),
        ).toBeLessThan(1e-12);
        const elements = numbersOf(lineOf(three.code, 'm.elements').split(':')[1]).numbers;
        expect(
          maxDiff(elements, new Matrix4().makeRotationFromQuaternion(new Quaternion(...q3)).elements),
        ).toBeLessThan(1e-12);
        // GLM: eulerAngleABC is intrinsic (checked above against GLM)
        const g = lineOf(glm.code, 'glm::eulerAngle');
        const glmSeq = g.match(/eulerAngle([XYZ]{3})/)[1];
        expect(
          maxDiff(core.matrixFromEuler(glmSeq, 'intrinsic', numbersOf(g.slice(g.indexOf('('))).numbers), m),
        ).toBeLessThan(1e-12);
        expect(
          numbersOf(lineOf(glm.code, 'glm::dquat q(').split('//')[0].replace('glm::dquat q', 'glm::quat'))
            .order,
        ).toBe('wxyz');
        // Eigen: the constructor is scalar first
        const eq = numbersOf(
          lineOf(eigen.code, 'Eigen::Quaterniond q(').split('//')[0].replace(' q(', '(').trim(),
        );
        expect(eq.order).toBe('wxyz');
        expect(diffUpToSign(eq.numbers, f.q)).toBeLessThan(1e-14);
        // ROS: setRPY is extrinsic XYZ, scipy's 'xyz' (checked above against scipy)
        const rpy = numbersOf(lineOf(ros.code, 'setRPY').split('//')[0].replace('q.setRPY', '')).numbers;
        expect(scipySequence(ROS_RPY.seq, ROS_RPY.kind)).toBe('xyz');
        expect(maxDiff(core.matrixFromEuler('XYZ', 'extrinsic', rpy), m)).toBeLessThan(1e-12);
        expect(unity.code).toContain('Quaternion.Euler(');
      }
    },
  );
  it('three.js has no proper Euler sequence: the snippet says so and falls back to intrinsic ZYX', () => {
    const [, three] = librarySnippets(core, fixtures[0].q, { seq: 'ZYZ', kind: 'intrinsic' }, 'deg');
    expect(three.noteKey).toBe('converter.lib.threeNoProper');
    expect(three.code).toContain("'ZYX'");
  });
  it('scipy in degrees says degrees=True', () => {
    const [scipy] = librarySnippets(core, fixtures[0].q, { seq: 'XYZ', kind: 'extrinsic' }, 'deg');
    const line = lineOf(scipy.code, 'from_euler');
    expect(line).toMatch(/^r = Rotation\.from_euler\('xyz', \[.*\], degrees=True\)$/);
    const degrees = numbersOf(line.slice(line.indexOf('['), line.indexOf(']') + 1)).numbers;
    const radians = degrees.map((d) => (d * Math.PI) / 180);
    expect(
      maxDiff(core.matrixFromEuler('XYZ', 'extrinsic', radians), core.matrixFromQuat(fixtures[0].q)),
    ).toBeLessThan(1e-12);
  });
});

describe('Unity (not installable here: the change of frame is checked as mathematics)', () => {
  it.each(fixtures)('[w, −x, −z, −y] is S R S with S the y ↔ z swap (#$index)', (f) => {
    const S = [1, 0, 0, 0, 0, 1, 0, 1, 0];
    const expected = core.matMul(S, core.matMul(core.matrixFromQuat(f.q), S));
    expect(maxDiff(core.matrixFromQuat(unityQuaternion(f.q)), expected)).toBeLessThan(EPS);
  });
});
