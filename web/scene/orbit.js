import { BufferGeometry, Float32BufferAttribute, Line, LineBasicMaterial } from 'three';

/**
 * The path of a point under the rotations rotationBy(φ), φ from `from` to `to` (radians): its whole circle for
 * φ ∈ [0, 2π], or the arc it travels for φ ∈ [0, θ]. The points are the caller's (the core's) images of `point`, so
 * the drawn circle is exactly the orbit the readouts speak of; drawing it is only joining them.
 * @param {(angle: number) => number[]} rotationBy angle → row-major 3×3 matrix (e.g. φ ↦ core.matrixFromAxisAngle(u, φ))
 * @param {(m: number[], v: number[]) => number[]} apply matrix × vector (core.matApply)
 * @param {number[]} point
 * @param {{ from?: number, to?: number, samples?: number, color?: number, opacity?: number }} [options]
 * @returns {Line}
 */
export function makeOrbit(
  rotationBy,
  apply,
  point,
  { from = 0, to = 2 * Math.PI, samples = 72, color = 0x55575f, opacity = 0.8 } = {},
) {
  const positions = [];
  for (let i = 0; i <= samples; i++)
    positions.push(...apply(rotationBy(from + ((to - from) * i) / samples), point));
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
  return new Line(geometry, new LineBasicMaterial({ color, transparent: opacity < 1, opacity }));
}
