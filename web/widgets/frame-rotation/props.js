import { axisLetters, degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'turns frame 1 against frame 0 with three Euler-angle sliders or by dragging the body; shows ⁰R₁ from `core.matrixFromEuler`, whose COLUMNS are frame 1’s axes in frame 0, and `core.rotationDefect`',
  additionalProperties: false,
  properties: {
    /** the Euler angles frame 1 is turned by */
    sequence: { ...eulerSequence, default: 'ZYX' },
    kind: { ...eulerKind, default: 'intrinsic' },
    angles: { ...degreeTriple, default: [30, 20, 10] },
    /** whether dragging the body turns frame 1 (else it turns the view) */
    draggable: { type: 'boolean', default: true },
    /** 'ijk' names frame 1's axes i₁, j₁, k₁ as in the lecture */
    axisLetters: { ...axisLetters, default: 'xyz' },
  },
};

/** Saved: { angles }. */
export const saved = ['angles'];
