import { axisLetters, degreeTriple, degrees, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    '⁰R₁ whose entries, hovered or focused, light the two axes and draw the angle whose cosine they are',
  additionalProperties: false,
  properties: {
    /** how frame 1 is turned: 'turns', elementary rotations about frame 0's axes (lesson 1, before Euler angles), or
     * 'euler', three Euler angles */
    control: { enum: ['turns', 'euler'], default: 'turns' },
    /** 'turns': frame 1 starts as R_axis(angleDeg); the default is 30° about k₀, the lesson's example */
    axis: { enum: ['x', 'y', 'z'], default: 'z' },
    angleDeg: { ...degrees, default: 30 },
    /** 'euler': the Euler angles frame 1 is turned by (the default is 30° about k₀ too) */
    sequence: { ...eulerSequence, default: 'ZYX' },
    kind: { ...eulerKind, default: 'intrinsic' },
    angles: { ...degreeTriple, default: [30, 0, 0] },
    axisLetters: { ...axisLetters, default: 'ijk' },
    /** the entry selected first: [row, column], counted from 1 */
    entry: {
      type: 'array',
      minItems: 2,
      maxItems: 2,
      items: { type: 'integer', minimum: 1, maximum: 3 },
      default: [1, 1],
    },
  },
};

/**
 * Saved: { angles } or { axis, angleDeg, kept }, and entry: [r, c] (the entry counts from 0 and kept is R′, so the
 * widget reads both itself).
 */
export const saved = ['angles', 'axis', 'angleDeg'];
