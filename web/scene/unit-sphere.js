import { Mesh, MeshBasicMaterial, SphereGeometry } from 'three';

/**
 * The unit sphere as a faint wireframe: where the tips of unit axes live.
 * @param {{ radius?: number, color?: number, opacity?: number }} [options]
 * @returns {Mesh}
 */
export function makeUnitSphere({ radius = 1, color = 0x9aa0a6, opacity = 0.1 } = {}) {
  const material = new MeshBasicMaterial({
    color,
    wireframe: true,
    transparent: true,
    opacity,
    depthWrite: false,
  });
  return new Mesh(new SphereGeometry(radius, 24, 12), material);
}
