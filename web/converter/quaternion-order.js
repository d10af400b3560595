/**
 * Four numbers can be a quaternion scalar first [w, x, y, z] (this course, GLM's and Eigen's constructors) or scalar
 * last [x, y, z, w] (three.js, scipy, ROS, Unity, GLM's and Eigen's memory). Nothing in the numbers proves the order,
 * but a hint exists: the orientations people paste are mostly closer to the identity than to a half turn, and a
 * quaternion's scalar is cos(θ/2), so its magnitude is the largest of the four when θ < 90° about any axis.
 *
 * The rule (docs/converter.md): when the order is not known from the text (a call such as `glm::quat(...)` says it),
 * the converter is **in doubt** when the number the other order would take as the scalar has a strictly larger
 * magnitude than the one the chosen order takes — that is, when the other reading is the smaller rotation. In doubt,
 * the page shows both readings side by side and lets the reader choose; it never switches silently.
 */

/**
 * The quaternion [w, x, y, z] that four numbers are in `order`.
 * @param {number[]} four
 * @param {'wxyz'|'xyzw'} order
 * @returns {number[]}
 */
export function quaternionInOrder(four, order) {
  if (four.length !== 4) throw new Error(`quaternionInOrder: 4 numbers expected, got ${four.length}`);
  return order === 'xyzw' ? [four[3], four[0], four[1], four[2]] : [...four];
}

/**
 * Four numbers as written in `order`, from a quaternion [w, x, y, z].
 * @param {number[]} q
 * @param {'wxyz'|'xyzw'} order
 */
export function quaternionAsWritten(q, order) {
  return order === 'xyzw' ? [q[1], q[2], q[3], q[0]] : [...q];
}

/** @param {'wxyz'|'xyzw'} order */
export function otherOrder(order) {
  return order === 'wxyz' ? 'xyzw' : 'wxyz';
}

/**
 * Whether four numbers read in `order` leave the order in doubt (the rule above).
 * @param {number[]} four
 * @param {'wxyz'|'xyzw'} order the order the reader chose
 * @param {'wxyz'|'xyzw'|null} known the order the pasted text states (a constructor call), if any
 */
export function orderInDoubt(four, order, known = null) {
  if (known) return false;
  const chosenScalar = Math.abs(quaternionInOrder(four, order)[0]);
  const otherScalar = Math.abs(quaternionInOrder(four, otherOrder(order))[0]);
  return otherScalar > chosenScalar;
}
