import { bilingual, degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'two orientations set by Euler angles; at t ∈ [0, 1] one body posed by the linear interpolation of the three angles (`core.quatFromEuler`), the other by `core.slerp` of the same pair, each tracing the tip of its nose; the total turn along each path (sums of `core.geodesicAngle` over small steps) beside the distance of the two orientations; examples far from and near the lock; asks first which body turns less on the way',
  additionalProperties: false,
  properties: {
    sequence: { ...eulerSequence, default: 'ZYX' },
    kind: { ...eulerKind, default: 'intrinsic' },
    /** the start and end triples, degrees */
    angles0: { ...degreeTriple, default: [-90, 60, 90] },
    angles1: { ...degreeTriple, default: [90, 60, -90] },
    /** where along the paths the bodies are, 0 (start) to 1 (end) */
    t: { type: 'number', minimum: 0, maximum: 1, default: 0.5 },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angles0, angles1, t, done } (done: the goal reached). */
export const saved = ['angles0', 'angles1', 't'];
