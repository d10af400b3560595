import { bilingual, vector3 } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'one small rotation composed with itself thousands of times in float (`core.compositionDriftFloat`), as a quaternion and as a matrix: |q| − 1 and ‖RᵀR − I‖ plotted along the way, with or without renormalising every k steps; then the drifted matrix renormalised two ways side by side, R(RᵀR)^(−1/2) (`core.nearestRotation`) and the slide’s R(RᵀR)^(1/2) (`core.slideNormalization`), and the quaternion by a division (`core.quatNormalize`); the student first says what the slide’s formula does to the drifted matrix',
  additionalProperties: false,
  properties: {
    /** the axis of the small rotation (any non-zero vector; the core normalizes it) */
    axis: { ...vector3, default: [1, 2, 2] },
    /** the angle of the small rotation, degrees */
    stepDeg: { type: 'number', minimum: 0.01, maximum: 10, default: 0.5 },
    /** how many times it is composed */
    steps: { enum: [1000, 10000, 100000], default: 100000 },
    /**
     * renormalise every this many steps (0: never); not more often than every 100 steps, since a float polar
     * decomposition at each of 10⁵ steps would keep the page busy for seconds
     */
    renormaliseEvery: { enum: [0, 100, 1000, 10000], default: 0 },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { axis, stepDeg, steps, renormaliseEvery, done } (done: the goal reached). */
export const saved = ['axis', 'stepDeg', 'steps', 'renormaliseEvery'];
