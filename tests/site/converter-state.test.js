// The converter's state in the address (web/converter/url-state.js): a link reproduces the exact rotation and
// conventions, and a damaged or hostile link falls back to defaults and says which part. Then the readings the fields
// show (readings.js): exact round trips through the field text, the half turn and the gimbal lock stated.
import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore } from '../core/load.js';
import { diffUpToSign, maxDiff, random } from '../core/reference.js';
import { readTypedNumber, useNumberReader } from '../../web/controls/number-reader/number-reader.js';
import { DEFAULT_STATE, decodeState, encodeState } from '../../web/converter/url-state.js';
import { EULER_CONVENTIONS, conventionFromId } from '../../web/converter/euler-conventions.js';
import { allEulerReadings, readingsOf } from '../../web/converter/readings.js';
import { parsePasted } from '../../web/converter/paste-parser.js';
import { rotationFromEuler, rotationFromNumbers } from '../../web/converter/rotation-input.js';

let core;
beforeAll(async () => {
  core = await loadCore();
  useNumberReader(core);
});

describe('the URL state', () => {
  it('round-trips exactly, for random rotations and every convention and switch', () => {
    const rand = random(19);
    for (const [i, convention] of EULER_CONVENTIONS.entries()) {
      const q = core.quatNormalize(rand.quaternion());
      const state = {
        q,
        order: i % 2 ? 'xyzw' : 'wxyz',
        matrix: i % 3 ? 'row' : 'column',
        unit: i % 4 ? 'deg' : 'rad',
        euler: { seq: convention.seq, kind: convention.kind },
      };
      const { state: back, problems } = decodeState(encodeState(state));
      expect(problems).toEqual([]);
      expect(back).toEqual(state); // the same doubles, not merely close
    }
  });
  it('reads as a person expects', () => {
    expect(encodeState(DEFAULT_STATE)).toBe('?q=1,0,0,0&order=wxyz&matrix=row&unit=deg&euler=ZYX-i');
    expect(conventionFromId('xyz-e')).toBeNull(); // sequences are written in capitals, the kind after
    expect(conventionFromId('XYZ-e')).toMatchObject({ seq: 'XYZ', kind: 'extrinsic' });
  });
  it('an empty link gives the defaults, with nothing to report', () => {
    expect(decodeState('')).toEqual({
      state: { ...DEFAULT_STATE, q: [1, 0, 0, 0], euler: { seq: 'ZYX', kind: 'intrinsic' } },
      problems: [],
    });
  });
  it.each([
    ['?q=1,0,0', 'q'],
    ['?q=2,0,0,0', 'q'], // not unit
    ['?q=NaN,0,0,0', 'q'],
    ['?q=1e400,0,0,0', 'q'],
    ['?q=0x1,0,0,0', 'q'],
    ['?q=<script>,0,0,0', 'q'],
    ['?order=yxzw', 'order'],
    ['?matrix=diagonal', 'matrix'],
    ['?unit=grad', 'unit'],
    ['?euler=ABC-i', 'euler'],
  ])('%s is refused, the rest kept', (search, problem) => {
    const { state, problems } = decodeState(`${search}&unit=rad`);
    expect(problems).toEqual([problem]);
    if (problem !== 'unit') expect(state.unit).toBe('rad');
    expect(state.q).toEqual(problem === 'q' ? [1, 0, 0, 0] : DEFAULT_STATE.q);
  });
});

describe('the readings the fields show', () => {
  const options = { order: 'wxyz', matrix: 'row', unit: 'deg', euler: { seq: 'ZYX', kind: 'intrinsic' } };
  const plain = (t) => readTypedNumber(t, 'plain');
  it('every field’s text, read back, is the same rotation (within its 9 decimals)', () => {
    const rand = random(7);
    for (let i = 0; i < 20; i++) {
      const q = core.quatCanonical(core.quatNormalize(rand.quaternion()));
      for (const order of ['wxyz', 'xyzw'])
        for (const matrix of ['row', 'column']) {
          const r = readingsOf(core, q, { ...options, order, matrix });
          const opts = { quaternionOrder: order, matrixOrder: matrix };
          for (const [field, text] of [
            ['quaternion', r.quaternionText],
            ['matrix', r.matrixText],
            ['rotationVector', r.rotationVectorText],
            ['gibbs', r.gibbsText],
            ['mrp', r.mrpText],
          ]) {
            const back = rotationFromNumbers(core, field, parsePasted(text, plain), opts);
            expect(back.ok, field).toBe(true);
            expect(diffUpToSign(back.q, q), field).toBeLessThan(1e-8);
          }
          const euler = parsePasted(r.eulerText, (t) => readTypedNumber(t, 'degrees')).numbers;
          expect(diffUpToSign(rotationFromEuler(core, 'ZYX', 'intrinsic', euler, 'deg').q, q)).toBeLessThan(
            1e-8,
          );
        }
    }
  });
  it('a half turn: the axis has two signs and the Gibbs vector is infinite', () => {
    const r = readingsOf(core, [0, 0, 0.6, 0.8], options);
    expect(r.halfTurn).toBe(true);
    expect(r.gibbsText).toBe('');
    expect(readingsOf(core, [Math.cos(0.1), Math.sin(0.1), 0, 0], options).halfTurn).toBe(false);
  });
  it('a gimbal lock: said, with two more triples of its family that give the same matrix', () => {
    // ZYX with the middle angle at 90°: only a − c is fixed
    const q = rotationFromEuler(core, 'ZYX', 'intrinsic', [30, 90, 10], 'deg').q;
    const r = readingsOf(core, q, options);
    expect(r.euler.locked).toBe(true);
    expect(r.euler.family.relation).toBe('difference');
    for (const member of r.euler.family.members) {
      const angles = parsePasted(member, (t) => readTypedNumber(t, 'degrees')).numbers;
      const m = rotationFromEuler(core, 'ZYX', 'intrinsic', angles, 'deg').q;
      expect(diffUpToSign(m, q)).toBeLessThan(1e-8);
    }
    expect(r.euler.family.members[0]).not.toBe(r.euler.family.members[1]);
  });
  it('the table of all 24 conventions: each triple rebuilds the rotation in its own convention', () => {
    const q = core.quatNormalize([0.3, -0.5, 0.7, 0.2]);
    const m = core.matrixFromQuat(q);
    const rows = allEulerReadings(core, m, 'rad');
    expect(rows).toHaveLength(24);
    expect(new Set(rows.map((row) => row.id)).size).toBe(24);
    for (const row of rows) {
      const angles = parsePasted(row.text, (t) => readTypedNumber(t, 'radians')).numbers;
      expect(maxDiff(core.matrixFromEuler(row.seq, row.kind, angles), m), row.id).toBeLessThan(1e-8);
    }
  });
});
