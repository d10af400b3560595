import { BufferGeometry, Float32BufferAttribute, Line, LineBasicMaterial } from 'three';

/**
 * A path through points the caller computed with the core (the trail of a rotation vector, a great circle of S³
 * projected): drawing it is only joining them, in order.
 * @param {number[][]} points [x, y, z] each, scene units
 * @param {{ color?: number, opacity?: number }} [options]
 * @returns {Line}
 */
export function makePolyline(points, { color = 0x55575f, opacity = 1 } = {}) {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(points.flat(), 3));
  return new Line(geometry, new LineBasicMaterial({ color, transparent: opacity < 1, opacity }));
}
