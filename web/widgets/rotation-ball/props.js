import { bilingual, degreeTriple, eulerKind, eulerSequence, vector3 } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'a body set by Euler angles or dragging, then turned further about one fixed axis, and its rotation vector θu (`core.rotationVectorFromMatrix`) as a point of the ball of radius π with its shells of equal angle; after the student guesses what the point does past 180°, its trail over the turn, which jumps to the opposite side of the ball while the body moves smoothly',
  additionalProperties: false,
  properties: {
    /** the Euler angles of the starting orientation */
    sequence: { ...eulerSequence, default: 'ZYZ' },
    kind: { ...eulerKind, default: 'intrinsic' },
    angles: { ...degreeTriple, default: [0, 0, 0] },
    /** the fixed axis of the further turn (any non-zero vector; the core normalizes it) */
    turnAxis: { ...vector3, default: [0, 0, 1] },
    /** the further turn about turnAxis, degrees: the body is R(turn, turnAxis) times the Euler orientation */
    turn: { type: 'number', minimum: 0, maximum: 360, default: 0 },
    /** the step's goal in one sentence; none by default */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angles, turn } (and done, read back by the widget itself). */
export const saved = ['angles', 'turn'];
