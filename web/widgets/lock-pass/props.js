import { eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'a body turning at a constant rate about a fixed axis along a path that passes at a chosen distance from the lock of a sequence; the three intrinsic Euler angles (core.eulerFromMatrix, unwrapped) and their rates plotted against time; asks first what the outer angles do at the lock',
  additionalProperties: false,
  properties: {
    /** the sequence whose angles are read (intrinsic); its lock is θ = 0 (proper) or θ = 90° (Tait–Bryan) */
    sequence: { ...eulerSequence, default: 'ZYZ' },
    /** the path's closest approach to the lock: the smallest distance of the middle angle to its lock value, degrees */
    closestDeg: { type: 'number', minimum: 0, maximum: 45, default: 5 },
    /** the body's constant angular speed about the path's axis, degrees per second */
    speedDeg: { type: 'number', minimum: 5, maximum: 90, default: 30 },
    /** whether the plots wait for the student's guess */
    predict: { type: 'boolean', default: true },
  },
};

/** Saved: { sequence, closestDeg, time }. */
export const saved = ['sequence', 'closestDeg'];
