import { bilingual, degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'two bodies set by Euler angles: the angle of R₁ᵀR₂ (`core.axisAngleFromMatrix`) and 2 acos |q₁·q₂| (`core.geodesicAngle`), the geodesic arc between q₁ and ±q₂ on their great circle of S³, beside the naive Euclidean distance of the two triples; presets where the triples are far apart and the rotations close (wrap-around, near the lock); asks first whether the rotations are close',
  additionalProperties: false,
  properties: {
    sequence: { ...eulerSequence, default: 'ZYX' },
    kind: { ...eulerKind, default: 'intrinsic' },
    /** the two triples, degrees */
    angles1: { ...degreeTriple, default: [170, 20, 30] },
    angles2: { ...degreeTriple, default: [-170, 20, 30] },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angles1, angles2, done } (done: the goal reached). */
export const saved = ['angles1', 'angles2'];
