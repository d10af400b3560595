import { axisLetters, degrees } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'turns frame 1 against frame 0 by elementary rotations about frame 0’s axes (an axis, a slider, or dragging the body); choosing another axis chains a new turn after the ones kept; shows ⁰R₁, whose COLUMNS are frame 1’s axes in frame 0, and `core.rotationDefect`',
  additionalProperties: false,
  properties: {
    /** the axis of frame 0 the current turn is about, and its angle: frame 1 starts as R_axis(angleDeg) */
    axis: { enum: ['x', 'y', 'z'], default: 'z' },
    angleDeg: { ...degrees, default: 30 },
    /** whether dragging the body turns frame 1 (else it turns the view) */
    draggable: { type: 'boolean', default: true },
    /** 'ijk' names frame 1's axes i₁, j₁, k₁ as in the lecture */
    axisLetters: { ...axisLetters, default: 'xyz' },
  },
};

/** Saved: { axis, angleDeg, kept } (kept, the turns kept before the current one as a matrix, is read by the widget). */
export const saved = ['axis', 'angleDeg'];
