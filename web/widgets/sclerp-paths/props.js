import { bilingual, vector3 } from '../prop-types.js';

/** a translation of the scene, scene units */
const translation = {
  type: 'array',
  minItems: 3,
  maxItems: 3,
  items: { type: 'number', minimum: -2, maximum: 2 },
};

export const props = {
  type: 'object',
  description:
    'two poses of a body, each a rotation R(θ, u) and a translation, joined by ScLERP (`core.rigidInterpolationPath` with `sclerp`: a screw, every point on a helix about the screw axis of `core.dualQuatScrew`, drawn) and by SLERP of the rotations with LERP of the translations (`separate`); the trajectories of a point of the body and of its origin, ghosts at equal t, a t slider and the gap between the two at t; asks first whether the two trajectories meet between the ends',
  additionalProperties: false,
  properties: {
    /** the rotation of the first pose: angle (degrees) and axis */
    angle0: { type: 'number', minimum: -180, maximum: 180, default: 0 },
    axis0: { ...vector3, default: [0, 0, 1] },
    /** the translation of the first pose */
    translation0: { ...translation, default: [-1.2, -0.4, -0.3] },
    /** the rotation of the second pose */
    angle1: { type: 'number', minimum: -180, maximum: 180, default: 150 },
    axis1: { ...vector3, default: [0, 0, 1] },
    /** the translation of the second pose */
    translation1: { ...translation, default: [1.2, 0.4, 0.5] },
    /** the point of the body whose trajectories are drawn, in the body's frame (the tip of its nose by default) */
    point: { ...vector3, default: [0.4, 0, 0] },
    /** where the bodies are, 0 (first pose) to 1 (second) */
    t: { type: 'number', minimum: 0, maximum: 1, default: 0.5 },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angle1, translation1, t, done } (done: the goal reached). */
export const saved = ['angle1', 'translation1', 't'];
