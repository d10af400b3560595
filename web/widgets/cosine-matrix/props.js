import { axisLetters, degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    '⁰R₁ whose entries, hovered or focused, light the two axes and draw the angle whose cosine they are',
  additionalProperties: false,
  properties: {
    /** the Euler angles frame 1 is turned by; the default is 30° about k₀, the lesson's example */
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

/** Saved: { angles, entry: [r, c] } (the saved entry counts from 0, so the widget reads it itself). */
export const saved = ['angles'];
