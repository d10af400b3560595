import { axisLetters, degrees } from '../prop-types.js';

const axis = { enum: ['x', 'y', 'z'] };
const coordinate = { type: 'number', minimum: -3, maximum: 3 };

export const props = {
  type: 'object',
  description:
    'three frames: frame 1 turned about an axis of frame 0, frame 2 about an axis of frame 1; ⁰R₁, ¹R₂ and ⁰R₂ = ⁰R₁ ¹R₂ from `core.matMul`, checked against frame 2’s axes; a point p² → p¹ → p⁰; asks where k₂ points in frame 0 before showing frame 2',
  additionalProperties: false,
  properties: {
    /** frame 1 is frame 0 turned by angle1Deg about frame 0's axis axis1 */
    axis1: { ...axis, default: 'z' },
    angle1Deg: { ...degrees, default: 90 },
    /** frame 2 is frame 1 turned by angle2Deg about frame 1's axis axis2 */
    axis2: { ...axis, default: 'x' },
    angle2Deg: { ...degrees, default: 90 },
    /** p², the point's coordinates in frame 2 */
    point2: { type: 'array', minItems: 3, maxItems: 3, items: coordinate, default: [1, 2, 0] },
    /** ask where k₂ points in frame 0 before frame 2 and ⁰R₂ are shown (only asked when, for the props' turns, k₂ lies along an axis of frame 0) */
    predict: { type: 'boolean', default: true },
    axisLetters: { ...axisLetters, default: 'ijk' },
  },
};

/**
 * Saved: { axis1, angle1Deg, axis2, angle2Deg, point2, guess }, all read back by the widget itself: the props stay the
 * lesson's turns, which the prediction asks about.
 */
export const saved = [];
