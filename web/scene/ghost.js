import { MeshBasicMaterial } from 'three';
import { makeAsymmetricBody } from './body.js';

/**
 * A see-through copy of the asymmetric body (body.js), to show an orientation beside another one: a target, or a
 * second triple of angles that should land on the same orientation. `wireframe` draws only its edges, so two
 * ghosts that coincide both stay visible. Pose it with adapter.setObjectRotation.
 * @param {{ color: number, opacity?: number, wireframe?: boolean }} options
 * @returns {import('three').Group}
 */
export function makeGhostBody({ color, opacity = 0.35, wireframe = false }) {
  const ghost = makeAsymmetricBody();
  ghost.name = 'ghost';
  const material = new MeshBasicMaterial({
    color,
    transparent: true,
    opacity,
    wireframe,
    depthWrite: false,
  });
  ghost.traverse((node) => {
    if (node.isMesh) {
      node.material.dispose();
      node.material = material;
      node.renderOrder = 2;
    }
  });
  return ghost;
}
