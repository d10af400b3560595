import { axisLetters, degreeTriple, degrees, eulerKind, eulerSequence } from '../prop-types.js';

const coordinate = { type: 'number', minimum: -4, maximum: 4 };

export const props = {
  type: 'object',
  description: 'a point in both frames: p⁰ = ⁰R₁ p¹ and p¹ = ⁰R₁ᵀ p⁰, both editable',
  additionalProperties: false,
  properties: {
    /** p¹, the point's coordinates in frame 1 at first */
    point1: { type: 'array', minItems: 3, maxItems: 3, items: coordinate, default: [1, 2, 3] },
    /** how frame 1 is turned: 'turns', elementary rotations about frame 0's axes (lesson 1, before Euler angles), or
     * 'euler', three Euler angles */
    control: { enum: ['turns', 'euler'], default: 'turns' },
    /** 'turns': frame 1 starts as R_axis(angleDeg) */
    axis: { enum: ['x', 'y', 'z'], default: 'z' },
    angleDeg: { ...degrees, default: 30 },
    /** 'euler': the angles, sequence and kind frame 1 is turned by */
    angles: { ...degreeTriple, default: [30, 20, 10] },
    sequence: { ...eulerSequence, default: 'ZYX' },
    kind: { ...eulerKind, default: 'intrinsic' },
    axisLetters: { ...axisLetters, default: 'ijk' },
  },
};

/**
 * Saved: { angles } or { axis, angleDeg, kept }, and point0 (kept, R′, and point0, the point in space in frame 0, are
 * read by the widget: they are not props).
 */
export const saved = ['angles', 'axis', 'angleDeg'];
