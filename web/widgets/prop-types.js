/** JSON Schema fragments shared by the widgets' `<name>.props.js` files. */

/** An angle in degrees, as the UI shows it. */
export const degrees = { type: 'number', minimum: -180, maximum: 180 };

/** One of the 12 Euler sequences. */
export const eulerSequence = {
  enum: ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'],
};

export const eulerKind = { enum: ['intrinsic', 'extrinsic'] };

/** Three angles in degrees. */
export const degreeTriple = { type: 'array', minItems: 3, maxItems: 3, items: degrees };

/** A vector of three numbers. */
export const vector3 = { type: 'array', minItems: 3, maxItems: 3, items: { type: 'number' } };
