import { bilingual, degreeTriple } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'a head turned towards a target each frame as a game loop does it, with three.js’s `Quaternion.slerp` (its numbers beside `core.turnTowards`): the naive factor k·dt and the damped factor 1 − e^{−k·dt} (`core.dampedSlerpFactor`) side by side, at 30, 60 or 144 frames per second; the angle left to the target (`core.geodesicAngle`) after a time the student scrubs, in a table and two plots for 30 and 144 fps (the angle left, and its gap to θ₀e^{−kt}): the naive turn depends on the frame rate, the damped one does not; asks first how the frame rate changes the naive turn',
  additionalProperties: false,
  properties: {
    /** the head's start and the target, intrinsic ZYX Euler angles, degrees */
    start: { ...degreeTriple, default: [0, 0, 0] },
    target: { ...degreeTriple, default: [120, 30, -20] },
    /** the rate k of the turn, per second */
    rate: { type: 'number', minimum: 0.5, maximum: 10, default: 4 },
    /** the frame rate the scene runs at */
    fps: { enum: [30, 60, 144], default: 30 },
    /** the time since the turn began, seconds */
    time: { type: 'number', minimum: 0, maximum: 2, default: 0.5 },
    /** whether the results wait for the student's guess */
    predict: { type: 'boolean', default: true },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { rate, fps, time, done } (done: the goal reached). */
export const saved = ['rate', 'fps', 'time'];
