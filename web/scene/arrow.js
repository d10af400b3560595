import { ConeGeometry, CylinderGeometry, Group, Mesh, MeshLambertMaterial, Vector3 } from 'three';

const UP = new Vector3(0, 1, 0); // three.js builds cylinders and cones along +y
const scratchDirection = new Vector3();

/**
 * An arrow from the origin along `direction`: a shaft and a cone. Placing it is drawing, not maths the course
 * shows: the direction itself comes from the core.
 * @param {number[]} direction [x, y, z], need not be unit
 * @param {{ length?: number, radius?: number, color: number, opacity?: number }} options lengths in scene units
 * @returns {Group}
 */
export function makeArrow(direction, { length = 1, radius = 0.025, color, opacity = 1 }) {
  const material = new MeshLambertMaterial({ color, transparent: opacity < 1, opacity });
  const headLength = Math.min(0.18, length * 0.3);
  const shaft = new Mesh(new CylinderGeometry(radius, radius, length - headLength, 12), material);
  shaft.position.y = (length - headLength) / 2;
  const head = new Mesh(new ConeGeometry(radius * 2.6, headLength, 16), material);
  head.position.y = length - headLength / 2;
  const arrow = new Group();
  arrow.add(shaft, head);
  pointArrow(arrow, direction);
  return arrow;
}

/**
 * Turns an arrow made by makeArrow to point along `direction`.
 * @param {Group} arrow
 * @param {number[]} direction [x, y, z]
 */
export function pointArrow(arrow, direction) {
  scratchDirection.set(direction[0], direction[1], direction[2]).normalize();
  arrow.quaternion.setFromUnitVectors(UP, scratchDirection);
}
