import { bilingual } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'a body turned about x from 0 to 720° (slider or play), tied to a fixed wall by a belt drawn as a row of plates; its quaternion q = `core.quatFromAxisAngle` followed on the great circle of S³ through 1 and −1, with −q and the check that both give one matrix; an untwisting slider (each plate turned half about x, half about an axis tilting to −x) undoes the belt with the body still only at 720°; asks first where q is after 360°',
  additionalProperties: false,
  properties: {
    /** the body's turn about x, degrees */
    angleDeg: { type: 'number', minimum: 0, maximum: 720, default: 0 },
    /** whether q on S³ waits for the student's guess */
    predict: { type: 'boolean', default: true },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angleDeg, done } (done: the goal reached). */
export const saved = ['angleDeg'];
