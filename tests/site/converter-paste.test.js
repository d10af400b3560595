// The converter's paste parser (web/converter/paste-parser.js) and what the page makes of the numbers
// (rotation-input.js, quaternion-order.js): each format people paste, hostile input with a clear message, and the
// "order in doubt" rule. Numbers are read by the core's reader, as in the page.
import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore } from '../core/load.js';
import { readTypedNumber, useNumberReader } from '../../web/controls/number-reader/number-reader.js';
import { MAX_PASTE_LENGTH, parsePasted } from '../../web/converter/paste-parser.js';
import {
  rotationFromAxisAngle,
  rotationFromEuler,
  rotationFromNumbers,
} from '../../web/converter/rotation-input.js';
import { orderInDoubt, quaternionInOrder } from '../../web/converter/quaternion-order.js';
import { STRINGS, loadPageStrings } from '../../web/i18n/strings.js';
import { diffUpToSign } from '../core/reference.js';

const quatClose = (a, b, tolerance) => diffUpToSign(a, b) < tolerance;

let core;
beforeAll(async () => {
  core = await loadCore();
  useNumberReader(core);
});
const plain = (token) => readTypedNumber(token, 'plain');
const parse = (text) => parsePasted(text, plain);
const S = Math.SQRT1_2;

describe('formats people paste', () => {
  it.each([
    ['[0.7071, 0, 0.7071, 0]', [0.7071, 0, 0.7071, 0]],
    ['0.7071 0 0.7071 0', [0.7071, 0, 0.7071, 0]],
    ['0.7071,0,0.7071,0', [0.7071, 0, 0.7071, 0]],
    ['(0.5; -0.5; 0.5; -0.5)', [0.5, -0.5, 0.5, -0.5]],
    ['0,5 -0,5 0,5 -0,5', [0.5, -0.5, 0.5, -0.5]], // a decimal comma where spaces separate
    ['[1, 0, 0, 0];', [1, 0, 0, 0]],
    ['  −0.5 0.5 0.5 0.5 ', [-0.5, 0.5, 0.5, 0.5]],
  ])('%s', (text, numbers) => {
    const parsed = parse(text);
    expect(parsed.ok).toBe(true);
    expect(parsed.numbers).toEqual(numbers);
    expect(parsed.order).toBeNull();
  });

  it('a numpy printout with e-01 forms and its rows', () => {
    const text = `array([[ 1.00000000e+00,  0.00000000e+00,  0.00000000e+00],
       [ 0.00000000e+00,  6.12323400e-17, -1.00000000e+00],
       [ 0.00000000e+00,  1.00000000e+00,  6.12323400e-17]])`;
    const parsed = parse(text);
    expect(parsed).toMatchObject({ ok: true, source: 'numpy-array' });
    expect(parsed.rows).toEqual([
      [1, 0, 0],
      [0, 6.123234e-17, -1],
      [0, 1, 6.123234e-17],
    ]);
    expect(parse('array([7.071e-01, 0., 7.071e-01, 0.], dtype=float32)').numbers).toEqual([
      0.7071, 0, 0.7071, 0,
    ]);
    expect(parse('np.array([[1, 0], [0, 1]])').rows).toEqual([
      [1, 0],
      [0, 1],
    ]);
  });

  it.each([
    ['glm::quat(0.7071, 0, 0.7071, 0)', 'glm-quat', 'wxyz'],
    ['glm::dquat(0.7071, 0, 0.7071, 0);', 'glm-quat', 'wxyz'],
    ['THREE.Quaternion(0, 0.7071, 0, 0.7071)', 'three-quaternion', 'xyzw'],
    ['new THREE.Quaternion(0, 0.7071, 0, 0.7071)', 'three-quaternion', 'xyzw'],
    ['new Quaternion(0, 0.7071, 0, 0.7071)', 'three-quaternion', 'xyzw'],
    ['Eigen::Quaterniond(0.7071, 0, 0.7071, 0)', 'eigen-quaternion', 'wxyz'],
    ['tf2::Quaternion(0, 0.7071, 0, 0.7071)', 'tf2-quaternion', 'xyzw'],
    ['Rotation.from_quat([0, 0.7071, 0, 0.7071])', 'scipy-from-quat', 'xyzw'],
  ])('%s says its order', (text, source, order) => {
    const parsed = parse(text);
    expect(parsed).toMatchObject({ ok: true, source, order });
    // the same rotation, 90° about y, whichever way the call writes it
    const rotation = rotationFromNumbers(core, 'paste', parsed, {
      quaternionOrder: 'wxyz',
      matrixOrder: 'row',
    });
    expect(rotation.ok).toBe(true);
    expect(quatClose(rotation.q, [S, 0, S, 0], 1e-4)).toBe(true);
  });

  it('matrices on lines or in nested brackets, row- or column-major', () => {
    const rows = '0 -1 0\n1 0 0\n0 0 1'; // 90° about z, row by row
    const parsed = parse(rows);
    expect(parsed.rows).toHaveLength(3);
    const byRow = rotationFromNumbers(core, 'matrix', parsed, {
      quaternionOrder: 'wxyz',
      matrixOrder: 'row',
    });
    expect(quatClose(byRow.q, [S, 0, 0, S], 1e-12)).toBe(true);
    const byColumn = rotationFromNumbers(core, 'matrix', parsed, {
      quaternionOrder: 'wxyz',
      matrixOrder: 'column',
    });
    expect(quatClose(byColumn.q, [S, 0, 0, -S], 1e-12)).toBe(true); // the transpose: −90°
    expect(parse('[[0, -1, 0], [1, 0, 0], [0, 0, 1]]').numbers).toEqual([0, -1, 0, 1, 0, 0, 0, 0, 1]);
    expect(parse('[1,0,0],[0,1,0],[0,0,1]').numbers).toHaveLength(9);
  });

  it('a 4×4 (three.js Matrix4.elements, column-major) keeps its translation apart', () => {
    // makeRotationZ(π/2) then setPosition(1, 2, 3): elements are column by column
    const elements = '[0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]';
    const rotation = rotationFromNumbers(core, 'paste', parse(elements), {
      quaternionOrder: 'wxyz',
      matrixOrder: 'column',
    });
    expect(rotation.ok).toBe(true);
    expect(quatClose(rotation.q, [S, 0, 0, S], 1e-12)).toBe(true);
    expect(rotation.translation).toEqual([1, 2, 3]);
    const wrongOrder = rotationFromNumbers(core, 'paste', parse(elements), {
      quaternionOrder: 'wxyz',
      matrixOrder: 'row',
    });
    expect(wrongOrder).toMatchObject({ ok: false, key: 'notRigid' });
  });
});

describe('hostile input gets a message, never a number', () => {
  const refusal = (text) => parse(text);
  it.each([
    ['', 'empty'],
    ['   ', 'empty'],
    ['[ ]', 'noNumber'],
    ['glm::quat(1, 0, 0, 0', 'unclosedCall'],
  ])('%j → %s', (text, code) => {
    expect(refusal(text)).toMatchObject({ ok: false, code });
  });
  it.each([
    ['abc', 'unknown-word', 1],
    ['1 0 NaN 0', 'unknown-word', 3],
    ['1e400 0 0 0', 'not-finite', 1],
    ['1 0 0 Infinity', 'unknown-word', 4],
    ['0.5 0.5 0.5 0.5%', 'unexpected-character', 4],
  ])('%j → the core reader refuses number %i', (text, code, index) => {
    const parsed = refusal(text);
    expect(parsed).toMatchObject({ ok: false, code: 'badNumber', params: { index } });
    expect(parsed.refusal.code).toBe(code);
  });
  it('ragged rows, too much text, non-strings', () => {
    expect(refusal('1 0 0\n0 1\n0 0 1')).toMatchObject({ ok: false, code: 'ragged' });
    expect(refusal('1 '.repeat(MAX_PASTE_LENGTH))).toMatchObject({ ok: false, code: 'tooLong' });
    expect(parsePasted(undefined, plain)).toMatchObject({ ok: false, code: 'empty' });
    expect(parsePasted(42, plain)).toMatchObject({ ok: false, code: 'empty' });
  });
  it('counts that are no rotation, and values the maths refuses', () => {
    const options = { quaternionOrder: 'wxyz', matrixOrder: 'row' };
    const seventeen = parse(Array.from({ length: 17 }, () => '1').join(' '));
    expect(rotationFromNumbers(core, 'paste', seventeen, options)).toMatchObject({
      ok: false,
      key: 'pasteCount',
      params: { got: 17 },
    });
    expect(rotationFromNumbers(core, 'paste', parse('1 2 3'), options)).toMatchObject({
      key: 'threeNumbers',
    });
    expect(rotationFromNumbers(core, 'quaternion', parse('1 2 3'), options)).toMatchObject({
      key: 'count',
      params: { want: 4, got: 3 },
    });
    expect(rotationFromNumbers(core, 'quaternion', parse('0 0 0 0'), options)).toMatchObject({
      key: 'zeroQuaternion',
    });
    expect(rotationFromNumbers(core, 'matrix', parse('1 0 0 0 1 0 0 0 0'), options)).toMatchObject({
      key: 'singular',
    });
    expect(rotationFromAxisAngle(core, [0, 0, 0], 90, 'deg')).toMatchObject({ key: 'zeroAxis' });
    expect(rotationFromEuler(core, 'ZYX', 'intrinsic', [1, 2], 'rad')).toMatchObject({ key: 'count' });
  });
  it('every message key the parser and the input can return has both languages', async () => {
    await loadPageStrings('converter'); // the page's own table, which only the converter page loads
    for (const code of ['empty', 'tooLong', 'unclosedCall', 'noNumber', 'badNumber', 'ragged'])
      expect(STRINGS[`converter.paste.${code}`], code).toHaveProperty('en');
    for (const key of [
      'count',
      'threeNumbers',
      'pasteCount',
      'zeroAxis',
      'zeroQuaternion',
      'notRigid',
      'singular',
      'core',
    ])
      expect(STRINGS[`converter.input.${key}`], key).toHaveProperty('fr');
    for (const key of ['normalised', 'notRotation', 'reflection', 'translation', 'knownOrder'])
      expect(STRINGS[`converter.note.${key}`], key).toHaveProperty('fr');
  });
});

describe('what the numbers become', () => {
  const options = { quaternionOrder: 'wxyz', matrixOrder: 'row' };
  it('a quaternion that is not unit is normalised, and the page is told', () => {
    const r = rotationFromNumbers(core, 'quaternion', parse('2 0 0 0'), options);
    expect(r).toMatchObject({ ok: true, q: [1, 0, 0, 0] });
    expect(r.notes).toEqual([{ key: 'normalised', params: { norm: 2 } }]);
    expect(rotationFromNumbers(core, 'quaternion', parse('1 0 0 0'), options).notes).toEqual([]);
    // the sign entered is kept (q and −q are one rotation; the field does not flip under the reader's eyes)
    expect(rotationFromNumbers(core, 'quaternion', parse('-1 0 0 0'), options).q).toEqual([-1, 0, 0, 0]);
  });
  it('a matrix that is not a rotation: the nearest one, with how far it was; a reflection said so', () => {
    const r = rotationFromNumbers(core, 'matrix', parse('1 0 0 0 1 0 0 0 1.1'), options);
    expect(r.ok).toBe(true);
    expect(r.q).toEqual([1, 0, 0, 0]);
    expect(r.notes[0].key).toBe('notRotation');
    expect(r.notes[0].params.orthogonality).toBeCloseTo(0.21, 12); // ‖MᵀM − I‖ = 1.21 − 1
    expect(r.notes[0].params.determinant).toBeCloseTo(1.1, 12);
    const mirror = rotationFromNumbers(core, 'matrix', parse('1 0 0 0 1 0 0 0 -1'), options);
    expect(mirror.ok).toBe(true);
    expect(mirror.notes[0].key).toBe('reflection');
    expect(core.rotationDefect(mirror.nearest).isRotation).toBe(true);
  });
  it('axis–angle and Euler angles in degrees or radians', () => {
    const a = rotationFromAxisAngle(core, [0, 0, 2], 90, 'deg');
    expect(quatClose(a.q, [S, 0, 0, S], 1e-12)).toBe(true);
    const e = rotationFromEuler(core, 'ZYX', 'intrinsic', [Math.PI / 2, 0, 0], 'rad');
    expect(quatClose(e.q, [S, 0, 0, S], 1e-12)).toBe(true);
    const degrees = parsePasted('90°, 0, 0', (token) => readTypedNumber(token, 'degrees'));
    expect(degrees.numbers).toEqual([90, 0, 0]);
    const radians = parsePasted('π/2 0 0', (token) => readTypedNumber(token, 'radians'));
    expect(radians.numbers[0]).toBeCloseTo(Math.PI / 2, 15);
  });
});

describe('the wxyz / xyzw doubt rule', () => {
  it('reads four numbers in either order', () => {
    expect(quaternionInOrder([1, 2, 3, 4], 'wxyz')).toEqual([1, 2, 3, 4]);
    expect(quaternionInOrder([1, 2, 3, 4], 'xyzw')).toEqual([4, 1, 2, 3]);
  });
  it('is in doubt when the other order reads the smaller rotation', () => {
    expect(orderInDoubt([0, 0, 0, 1], 'wxyz')).toBe(true); // scalar last: the identity
    expect(orderInDoubt([1, 0, 0, 0], 'xyzw')).toBe(true);
    expect(orderInDoubt([S, 0, S, 0], 'wxyz')).toBe(false); // 90° about y read first; 180° the other way
    expect(orderInDoubt([0.5, 0.5, 0.5, 0.5], 'wxyz')).toBe(false); // equal: no hint either way
    expect(orderInDoubt([0.1, 0.2, 0.3, 0.9], 'xyzw')).toBe(false);
  });
  it('never when the pasted call states the order', () => {
    expect(orderInDoubt([0, 0, 0, 1], 'wxyz', 'wxyz')).toBe(false);
  });
});
