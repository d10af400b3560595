import { bilingual, degreeTriple, eulerSequence, pointers } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'three nested rings for a sequence; at the lock two rings turn coplanar and one freedom is lost',
  additionalProperties: false,
  properties: {
    /** the sequence the rig is built for (intrinsic: the rings are the moving axes) */
    sequence: { ...eulerSequence, default: 'ZYZ' },
    /** [φ, θ, ψ] in degrees */
    angles: { ...degreeTriple, default: [30, 40, 40] },
    /** a closing remark and where to read on (e.g. the lesson on quaternions); none by default */
    seeAlso: {
      type: 'object',
      additionalProperties: false,
      required: ['text'],
      properties: { text: bilingual, pointers },
      default: null,
    },
  },
};

/** Saved: { sequence, angles, nudge }. */
export const saved = ['sequence', 'angles'];
