import { bilingual, degrees, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'Euler angles as coordinates on the ball of rotations (θu/π): the surface of all rotations whose middle angle is d away from the lock (a point cloud from `core.batch.matrixFromEuler` and `core.rotationVectorFromMatrix`) and one circle of triples (φ₀ + t, middle, ψ₀ ± t) drawn as the loop of rotations it gives; as d → 0 the loop shrinks to one point and the surface to a line: a whole circle of triples, one rotation; asks first what the loop becomes',
  additionalProperties: false,
  properties: {
    sequence: { ...eulerSequence, default: 'ZYZ' },
    kind: { ...eulerKind, default: 'intrinsic' },
    /** how far the middle angle is from its lock value, degrees */
    distanceDeg: { type: 'number', minimum: 0, maximum: 90, default: 30 },
    /** the outer angles φ₀, ψ₀ the circle of triples starts from, degrees */
    outer: { type: 'array', minItems: 2, maxItems: 2, items: degrees, default: [40, 20] },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { distanceDeg, done } (done: the goal reached). */
export const saved = ['distanceDeg'];
