import { bilingual, vector3 } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'a rotation q = `core.quatFromAxisAngle(u, θ)`, θ from 0 to 360°, its matrix R = `core.matrixFromQuat(q)`, and R back to a quaternion three ways: the slide’s w (`core.quatFromMatrixBySlide`, the erratum), the trace formula (`core.quatFromMatrixByTrace`, whose error grows as tr R → −1) and Shepperd’s branch on the largest term (`core.quatFromMatrix`, `core.quatFromMatrixBranch`); then q back to (θ, u) by acos(w² − |v|²) (`core.angleFromQuatBySlide`, wrong for w < 0) and 2 atan2(|v|, w) (`core.angleFromQuatByAtan2`); the student first says which formula fails near 180°',
  additionalProperties: false,
  properties: {
    /** the axis u of the rotation (any non-zero vector; the core normalizes it) */
    axis: { ...vector3, default: [1, 2, 2] },
    /** the angle θ of the rotation, degrees: past 180° the quaternion's w is negative */
    angleDeg: { type: 'number', minimum: 0, maximum: 360, default: 120 },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { axis, angleDeg, done } (done: the goal reached). */
export const saved = ['axis', 'angleDeg'];
