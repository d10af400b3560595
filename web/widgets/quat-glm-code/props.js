import { bilingual, vector3 } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'the slide’s GLM code and its corrections (a unit axis for `glm::angleAxis`, `quat`, `glMultMatrixf`), radians vs degrees, the `glm::quat(w, x, y, z)` constructor vs the x, y, z, w memory order, and the same rotation in three.js (`Quaternion(x, y, z, w)`); every number in the code is the core’s for the rotation the student sets (`core.quatFromAxisAngle`, `core.matrixFromQuat`, `core.quatNorm`); the student first guesses the norm of the slide’s quaternion',
  additionalProperties: false,
  properties: {
    /** the axis as typed in the code (the slide's (1, 1, 0) is not unit) */
    axis: { ...vector3, default: [1, 1, 0] },
    /** the angle, degrees, as the code's glm::radians(…) takes it */
    angleDeg: { type: 'number', minimum: -180, maximum: 180, default: 90 },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { axis, angleDeg, done } (done: the goal reached). */
export const saved = ['axis', 'angleDeg'];
