import { bilingual, degreeTriple } from '../prop-types.js';
import { PRESETS } from './presets.js';

export const props = {
  type: 'object',
  description:
    'four or five keyframes (intrinsic ZYX Euler angles, presets or edited key by key) joined by piecewise SLERP and by SQUAD (`core.keyframePath`): two bodies moved along t, the trail of their noses, and the angular speed along t for both, with the jump of the angular velocity at each inner key (`core.keyframeAngularVelocity`): piecewise SLERP jerks at the keys, SQUAD does not; asks first where piecewise SLERP jerks',
  additionalProperties: false,
  properties: {
    /** the keys, degrees, at t = i/(K − 1) */
    keys: { type: 'array', minItems: 4, maxItems: 5, items: degreeTriple, default: PRESETS.zigzag },
    /** where along the keys, t in [0, 1] */
    t: { type: 'number', minimum: 0, maximum: 1, default: 0 },
    /** whether the speeds wait for the student's guess */
    predict: { type: 'boolean', default: true },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { keys, t, done } (done: the goal reached). */
export const saved = ['keys', 't'];
