import { BufferAttribute, BufferGeometry, Points, PointsMaterial } from 'three';

/**
 * Thousands of points the core computed (samples of rotations in the ball or on S³), drawn as one three.js Points
 * object: one buffer written in place, no object per point, so a cloud of several thousand draws in one call.
 * @param {number} capacity the most points it will hold
 * @param {{ color?: number, size?: number, opacity?: number }} [options] size in scene units
 * @returns {{ object: Points, set: (positions: ArrayLike<number>, count?: number) => void }} set takes
 *   3 numbers per point (x, y, z, scene units) and shows the first `count`
 */
export function makePointCloud(capacity, { color = 0x1f5fd6, size = 0.03, opacity = 0.8 } = {}) {
  const positions = new Float32Array(3 * capacity);
  const attribute = new BufferAttribute(positions, 3);
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', attribute);
  geometry.setDrawRange(0, 0);
  const material = new PointsMaterial({ color, size, transparent: opacity < 1, opacity, depthWrite: false });
  const object = new Points(geometry, material);
  return {
    object,
    set(values, count = values.length / 3) {
      const shown = Math.min(capacity, count);
      positions.set(values.subarray ? values.subarray(0, 3 * shown) : Array.from(values).slice(0, 3 * shown));
      attribute.needsUpdate = true;
      geometry.setDrawRange(0, shown);
      geometry.computeBoundingSphere();
    },
  };
}
