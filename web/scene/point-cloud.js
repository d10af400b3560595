import { BufferGeometry, Float32BufferAttribute, Points, PointsMaterial } from 'three';

/**
 * Many points of space as one draw call (thousands of rotations projected into 3-D): their positions come from the
 * core (a batch call), their colours from the caller. Drawing them is only handing the numbers to the GPU.
 * @param {ArrayLike<number>} positions 3 numbers per point, scene units
 * @param {ArrayLike<number>} colors 3 numbers in [0, 1] per point (r, g, b)
 * @param {{ size?: number, opacity?: number }} [options] size in scene units
 * @returns {Points}
 */
export function makePointCloud(positions, colors, { size = 0.035, opacity = 0.8 } = {}) {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
  geometry.setAttribute('color', new Float32BufferAttribute(colors, 3));
  const material = new PointsMaterial({
    size,
    vertexColors: true,
    transparent: opacity < 1,
    opacity,
    depthWrite: false,
  });
  return new Points(geometry, material);
}
