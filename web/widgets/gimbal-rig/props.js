import { degreeTriple, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    /** the sequence the rig is built for (intrinsic: the rings are the moving axes) */
    sequence: eulerSequence,
    /** [φ, θ, ψ] in degrees */
    angles: degreeTriple,
  },
};
