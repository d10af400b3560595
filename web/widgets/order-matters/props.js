import { degrees } from '../prop-types.js';

const axis = { enum: ['X', 'Y', 'Z'] };

/** Lesson 1 (elementary-rotations) and lesson 2 (order-matters) pass { first: 'Y', second: 'X', angleDeg: 90 }. */
export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    first: axis,
    second: axis,
    angleDeg: degrees,
  },
};
