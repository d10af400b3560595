import { axisLetters, degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description: 'swap the frames’ roles: ¹R₀ = ⁰R₁ᵀ, and ⁰R₁ᵀ ⁰R₁ = I from core.matMul',
  additionalProperties: false,
  properties: {
    sequence: { ...eulerSequence, default: 'ZYX' },
    kind: { ...eulerKind, default: 'intrinsic' },
    angles: { ...degreeTriple, default: [30, 0, 0] },
    axisLetters: { ...axisLetters, default: 'ijk' },
    /** whether frame 1 is seen as the reference at first (¹R₀ rather than ⁰R₁) */
    swapped: { type: 'boolean', default: false },
  },
};

/** Saved: { angles, swapped }. */
export const saved = ['angles', 'swapped'];
