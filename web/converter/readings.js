import { radToDeg } from '../controls/format/units.js';
import { quaternionAsWritten } from './quaternion-order.js';
import { EULER_CONVENTIONS } from './euler-conventions.js';

/**
 * Every reading of one rotation, from the core, as the converter's fields write them. Field text is code-ready: a
 * decimal point in both languages (it is pasted into programs), numbers separated by ", ", 9 decimals at most
 * (the field text is read back exactly as shown when edited; the library snippets carry 15 digits).
 */

/** How close to a half turn (radians) the page says the axis has two signs. */
export const HALF_TURN_TOLERANCE = 1e-9;

/** A number as a field writes it. @param {number} value */
export function fieldNumber(value) {
  const text = String(Number(value.toFixed(9)));
  return text === '-0' ? '0' : text;
}
/** @param {number[]} values */
export const fieldList = (values) => values.map(fieldNumber).join(', ');

/** A 3×3 row-major matrix as three lines, or a 4×4 with its translation in the last column. */
export function fieldMatrix(m, matrixOrder = 'row') {
  const at = (r, c) => (matrixOrder === 'column' ? m[3 * c + r] : m[3 * r + c]);
  return [0, 1, 2].map((r) => fieldList([at(r, 0), at(r, 1), at(r, 2)])).join('\n');
}

/**
 * @param {object} core
 * @param {number[]} q unit [w, x, y, z]
 * @param {{ order: 'wxyz'|'xyzw', matrix: 'row'|'column', unit: 'deg'|'rad',
 *   euler: { seq: string, kind: 'intrinsic'|'extrinsic' } }} options
 */
export function readingsOf(core, q, options) {
  const m = core.matrixFromQuat(q);
  const { axis, angle } = core.axisAngleFromQuat(q);
  const inUnit = (a) => (options.unit === 'deg' ? radToDeg(a) : a);
  const halfTurn = Math.abs(angle - Math.PI) < HALF_TURN_TOLERANCE;
  let gibbs;
  try {
    gibbs = core.gibbsVectorFromQuat(core.quatCanonical(q));
  } catch {
    gibbs = null; // infinite at a half turn: the page says so in the field
  }
  const euler = eulerReading(core, options.euler.seq, options.euler.kind, m, inUnit);
  return {
    matrix: m,
    quaternionText: fieldList(quaternionAsWritten(q, options.order)),
    matrixText: fieldMatrix(m, options.matrix),
    axisText: fieldList(axis),
    angleText: fieldNumber(inUnit(angle)),
    angle,
    halfTurn,
    rotationVectorText: fieldList(core.rotationVectorFromQuat(q)),
    gibbsText: gibbs ? fieldList(gibbs) : '',
    mrpText: fieldList(core.mrpFromQuat(core.quatCanonical(q))),
    euler,
    eulerText: fieldList(euler.angles.map(inUnit)),
  };
}

/**
 * One Euler convention's readback, with the gimbal-lock family when it is locked: two more triples of the family
 * (the free angle at +45° and −45°) and how the outer angles are bound.
 */
export function eulerReading(core, seq, kind, m, inUnit) {
  const reading = core.eulerFromMatrix(seq, kind, m);
  const result = {
    seq,
    kind,
    angles: reading.angles,
    alternative: reading.alternative,
    locked: reading.gimbalLock,
  };
  if (reading.gimbalLock) {
    const members = [Math.PI / 4, -Math.PI / 4].map((free) =>
      core.eulerLockFamilyMember(seq, kind, m, reading.angles, free),
    );
    result.family = {
      relation: members[0].relation,
      members: members.map((member) => fieldList(member.angles.map(inUnit))),
    };
  }
  return result;
}

/** The 24 conventions' readbacks, for the table. */
export function allEulerReadings(core, m, unit) {
  const inUnit = (a) => (unit === 'deg' ? radToDeg(a) : a);
  return EULER_CONVENTIONS.map((c) => {
    const reading = eulerReading(core, c.seq, c.kind, m, inUnit);
    return { ...c, text: fieldList(reading.angles.map(inUnit)), locked: reading.locked };
  });
}
