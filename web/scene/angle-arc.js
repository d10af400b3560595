import {
  BufferGeometry,
  CatmullRomCurve3,
  Group,
  Mesh,
  MeshBasicMaterial,
  TubeGeometry,
  Vector3,
} from 'three';
import { makeTextSprite } from './text-sprite.js';
import { ACCENT } from './colors.js';

const SAMPLES = 33;

/**
 * An arc showing an angle: the path of the tip of `from` as it turns by 0…angle. The points are produced by the
 * caller's rotation (from the core), so the arc shows exactly the rotation the readout shows.
 * @param {(angle: number) => number[]} rotationBy angle in radians → row-major 3×3 matrix (e.g. core.rotationX)
 * @param {(m: number[], v: number[]) => number[]} apply matrix × vector (core.matApply)
 * @param {{ from: number[], angle: number, radius?: number, color?: number, label?: string }} options angle in radians
 * @returns {Group} empty when the angle is (almost) zero
 */
export function makeAngleArc(rotationBy, apply, { from, angle, radius = 0.55, color = ACCENT, label = 'θ' }) {
  const arc = new Group();
  if (Math.abs(angle) < 1e-4) return arc;
  const points = [];
  for (let i = 0; i < SAMPLES; i++) {
    const [x, y, z] = apply(rotationBy((angle * i) / (SAMPLES - 1)), from);
    points.push(new Vector3(x * radius, y * radius, z * radius));
  }
  const tube = new TubeGeometry(new CatmullRomCurve3(points), 48, 0.012, 6, false);
  arc.add(new Mesh(tube, new MeshBasicMaterial({ color })));
  const middle = points[(SAMPLES - 1) / 2].clone().multiplyScalar(1.25);
  const text = makeTextSprite(label, '#a35f00', 0.18);
  text.position.copy(middle);
  arc.add(text);
  return arc;
}

/**
 * Frees the GPU memory of an arc (or any group of meshes and sprites) before it is replaced.
 * @param {import('three').Object3D} object
 */
export function disposeObject(object) {
  object.traverse((node) => {
    if (node.geometry instanceof BufferGeometry) node.geometry.dispose();
    if (node.material) {
      node.material.map?.dispose();
      node.material.dispose();
    }
  });
}
