import { degreeTriple } from '../prop-types.js';

export const props = {
  type: 'object',
  description: 'roll, pitch, yaw on the aeroplane: Rz(Φ) Ry(Θ) Rx(Ψ)',
  additionalProperties: false,
  properties: {
    /** [roll Ψ, pitch Θ, yaw Φ] in degrees */
    angles: { ...degreeTriple, default: [20, 15, 30] },
  },
};

/** Saved: { angles: [roll, pitch, yaw] }. */
export const saved = ['angles'];
