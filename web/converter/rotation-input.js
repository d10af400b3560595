import { degToRad } from '../controls/format/units.js';
import { quaternionInOrder } from './quaternion-order.js';

/**
 * Numbers read from a field (paste-parser.js), turned into the one rotation the page shows, by the core. Each field
 * says what its numbers are; the paste box at the top guesses from their count. Every refusal is a message key under
 * `converter.input.` (web/converter/strings.js) with its parameters, never a throw: the page shows it at the
 * field.
 */

/** How far from 1 a quaternion's norm may be before the page says it normalised it. */
export const UNIT_TOLERANCE = 1e-6;
/** How far from a rotation a matrix may be (‖MᵀM − I‖ and |det M − 1|) before the page says it took the nearest. */
export const ROTATION_TOLERANCE = 1e-6;

/**
 * @typedef {{ ok: true, q: number[], notes: { key: string, params?: object }[], translation?: number[],
 *   nearest?: number[] }} Rotation q: [w, x, y, z] unit, the sign as entered where a quaternion was entered
 * @typedef {{ ok: false, key: string, params?: object }} Refusal
 */

/**
 * @param {object} core the rotation core
 * @param {'paste'|'quaternion'|'matrix'|'rotationVector'|'gibbs'|'mrp'} field
 * @param {{ numbers: number[], order?: 'wxyz'|'xyzw'|null }} parsed
 * @param {{ quaternionOrder: 'wxyz'|'xyzw', matrixOrder: 'row'|'column' }} options
 * @returns {Rotation | Refusal}
 */
export function rotationFromNumbers(core, field, parsed, options) {
  const n = parsed.numbers.length;
  const want = (count) => ({ ok: false, key: 'count', params: { want: count, got: n } });
  switch (field) {
    case 'paste':
      if (n === 4) return fromQuaternion(core, parsed, options);
      if (n === 9 || n === 16) return fromMatrix(core, parsed.numbers, options);
      if (n === 3) return { ok: false, key: 'threeNumbers' };
      return { ok: false, key: 'pasteCount', params: { got: n } };
    case 'quaternion':
      return n === 4 ? fromQuaternion(core, parsed, options) : want(4);
    case 'matrix':
      return n === 9 || n === 16 ? fromMatrix(core, parsed.numbers, options) : want('9 / 16');
    case 'rotationVector':
      return n === 3 ? guarded(() => plain(core.quatFromRotationVector(parsed.numbers))) : want(3);
    case 'gibbs':
      return n === 3 ? guarded(() => plain(core.quatFromGibbsVector(parsed.numbers))) : want(3);
    case 'mrp':
      return n === 3 ? guarded(() => plain(core.quatFromMrp(parsed.numbers))) : want(3);
    default:
      throw new Error(`rotationFromNumbers: unknown field ${field}`);
  }
}

/**
 * Axis–angle: any non-zero axis (normalised by the core), the angle in the page's unit.
 * @param {object} core
 * @param {number[]} axis
 * @param {number} angle
 * @param {'deg'|'rad'} unit
 * @returns {Rotation | Refusal}
 */
export function rotationFromAxisAngle(core, axis, angle, unit) {
  if (axis.length !== 3) return { ok: false, key: 'count', params: { want: 3, got: axis.length } };
  if (axis.every((c) => c === 0)) return { ok: false, key: 'zeroAxis' };
  const radians = unit === 'deg' ? degToRad(angle) : angle;
  return guarded(() => plain(core.quatFromAxisAngle(axis, radians)));
}

/**
 * Euler angles of one of the 24 conventions, in the page's unit.
 * @param {object} core
 * @param {string} seq
 * @param {'intrinsic'|'extrinsic'} kind
 * @param {number[]} angles
 * @param {'deg'|'rad'} unit
 * @returns {Rotation | Refusal}
 */
export function rotationFromEuler(core, seq, kind, angles, unit) {
  if (angles.length !== 3) return { ok: false, key: 'count', params: { want: 3, got: angles.length } };
  const radians = unit === 'deg' ? angles.map(degToRad) : angles;
  return guarded(() => plain(core.quatFromEuler(seq, kind, radians)));
}

const plain = (q) => ({ ok: true, q, notes: [] });

/** A core refusal (a value the maths cannot take) as a message, not a crash. */
function guarded(compute) {
  try {
    return compute();
  } catch (error) {
    return { ok: false, key: 'core', params: { message: String(error?.message ?? error) } };
  }
}

function fromQuaternion(core, parsed, options) {
  const q = quaternionInOrder(parsed.numbers, parsed.order ?? options.quaternionOrder);
  const norm = core.quatNorm(q);
  if (norm === 0) return { ok: false, key: 'zeroQuaternion' };
  return guarded(() => {
    const unit = core.quatNormalize(q);
    const notes = Math.abs(norm - 1) > UNIT_TOLERANCE ? [{ key: 'normalised', params: { norm } }] : [];
    return { ok: true, q: unit, notes };
  });
}

/**
 * 9 numbers (3×3) or 16 (4×4 rigid transform), row- or column-major. A 4×4's translation is kept apart; its last
 * row must be 0 0 0 1. A matrix that is not a rotation is replaced by the nearest rotation, and the page says so with
 * how far it was.
 */
function fromMatrix(core, numbers, { matrixOrder }) {
  const size = numbers.length === 16 ? 4 : 3;
  const rowMajor =
    matrixOrder === 'column'
      ? Array.from({ length: size * size }, (_, i) => numbers[(i % size) * size + Math.floor(i / size)])
      : numbers;
  let m = rowMajor;
  let translation;
  if (size === 4) {
    const last = rowMajor.slice(12);
    if (last[0] !== 0 || last[1] !== 0 || last[2] !== 0 || last[3] !== 1)
      return { ok: false, key: 'notRigid', params: { row: last.join(' ') } };
    m = [0, 1, 2, 4, 5, 6, 8, 9, 10].map((i) => rowMajor[i]);
    translation = [rowMajor[3], rowMajor[7], rowMajor[11]];
  }
  return guarded(() => {
    const defect = core.rotationDefect(m, ROTATION_TOLERANCE);
    const notes = [];
    let rotation = m;
    if (!defect.isRotation) {
      if (Math.abs(defect.determinant) < 1e-9) return { ok: false, key: 'singular' };
      rotation = core.nearestRotation(m);
      notes.push({
        key: defect.determinant < 0 ? 'reflection' : 'notRotation',
        // how far: the core's defect of M (‖MᵀM − I‖, det M), the numbers the lessons use
        params: { orthogonality: defect.orthogonality, determinant: defect.determinant },
      });
    }
    const result = { ok: true, q: core.quatFromMatrix(rotation), notes };
    if (translation) {
      result.translation = translation;
      notes.push({ key: 'translation', params: { translation } });
    }
    if (!defect.isRotation) result.nearest = rotation;
    return result;
  });
}
