import { axisLetters, degreeTriple, degrees, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description: 'swap the frames’ roles: ¹R₀ = ⁰R₁ᵀ, and ⁰R₁ᵀ ⁰R₁ = I from core.matMul',
  additionalProperties: false,
  properties: {
    /** how frame 1 is turned: 'turns', elementary rotations about frame 0's axes (lesson 1, before Euler angles), or
     * 'euler', three Euler angles */
    control: { enum: ['turns', 'euler'], default: 'turns' },
    /** 'turns': frame 1 starts as R_axis(angleDeg) */
    axis: { enum: ['x', 'y', 'z'], default: 'z' },
    angleDeg: { ...degrees, default: 30 },
    /** 'euler': the sequence and angles frame 1 is turned by */
    sequence: { ...eulerSequence, default: 'ZYX' },
    kind: { ...eulerKind, default: 'intrinsic' },
    angles: { ...degreeTriple, default: [30, 0, 0] },
    axisLetters: { ...axisLetters, default: 'ijk' },
    /** whether frame 1 is seen as the reference at first (¹R₀ rather than ⁰R₁) */
    swapped: { type: 'boolean', default: false },
  },
};

/** Saved: { angles } or { axis, angleDeg, kept } (kept, R′, is read by the widget), and swapped. */
export const saved = ['angles', 'axis', 'angleDeg', 'swapped'];
