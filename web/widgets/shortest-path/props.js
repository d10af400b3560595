import { bilingual, degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'q₀ and q₁ set by Euler angles (`core.quatFromEuler`), the sign of q₁ flipped by a button (the same matrix, `core.matrixFromQuat`): the live q₀·q₁, two bodies driven from q₀ to q₁ at the same t, one by GLM’s `mix` (q₁ as given, `core.slerpNaive`), one by `slerp` (negates q₁ when q₀·q₁ < 0, `core.slerp`), the angles they turn (θ and 360° − θ, `core.angleFromQuatByAtan2`) and both arcs on the great circle of S³ through q₀ and q₁; asks first which way the body driven by `mix` turns',
  additionalProperties: false,
  properties: {
    sequence: { ...eulerSequence, default: 'ZYX' },
    kind: { ...eulerKind, default: 'intrinsic' },
    /** the start orientation q₀, degrees */
    angles0: { ...degreeTriple, default: [-20, 10, 0] },
    /** the end orientation q₁, degrees (the student edits it) */
    angles1: { ...degreeTriple, default: [70, -10, 30] },
    /** whether q₁ is the negative of the core's quaternion of angles1 */
    flipped: { type: 'boolean', default: true },
    /** how far along the interpolation, t in [0, 1] */
    t: { type: 'number', minimum: 0, maximum: 1, default: 0 },
    /** whether the paths wait for the student's guess */
    predict: { type: 'boolean', default: true },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angles1, flipped, t, done } (done: the goal reached). */
export const saved = ['angles1', 'flipped', 't'];
