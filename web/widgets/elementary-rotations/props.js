import { degrees } from '../prop-types.js';

export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    axes: { type: 'array', minItems: 1, maxItems: 3, items: { enum: ['x', 'y', 'z'] } },
    angles: {
      type: 'object',
      additionalProperties: false,
      properties: { x: degrees, y: degrees, z: degrees },
    },
    show: { enum: ['x', 'y', 'z'] },
  },
};
