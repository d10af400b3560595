import { degrees } from '../prop-types.js';

const axis = { enum: ['X', 'Y', 'Z'] };

export const props = {
  type: 'object',
  description:
    'two copies turned by R_first R_second and R_second R_first, both matrices, their angular distance',
  additionalProperties: false,
  properties: {
    /** the two elementary rotations composed both ways, and their common angle in degrees */
    first: { ...axis, default: 'Y' },
    second: { ...axis, default: 'X' },
    angleDeg: { ...degrees, default: 90 },
  },
};

/** Saved: { first, second, angle, stage } (the angle under its older name; stage is read by the widget). */
export const saved = ['first', 'second', ['angleDeg', 'angle']];
