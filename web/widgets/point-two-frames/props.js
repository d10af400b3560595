import { axisLetters, degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

const coordinate = { type: 'number', minimum: -4, maximum: 4 };

export const props = {
  type: 'object',
  description: 'a point in both frames: p⁰ = ⁰R₁ p¹ and p¹ = ⁰R₁ᵀ p⁰, both editable',
  additionalProperties: false,
  properties: {
    /** p¹, the point's coordinates in frame 1 at first */
    point1: { type: 'array', minItems: 3, maxItems: 3, items: coordinate, default: [1, 2, 3] },
    angles: { ...degreeTriple, default: [30, 20, 10] },
    sequence: { ...eulerSequence, default: 'ZYX' },
    kind: { ...eulerKind, default: 'intrinsic' },
    axisLetters: { ...axisLetters, default: 'ijk' },
  },
};

/** Saved: { angles, point0 } (point0, the point in space in frame 0, is read by the widget: it is not a prop). */
export const saved = ['angles'];
