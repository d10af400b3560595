import { SceneView } from '../scene/scene-view.js';
import { makeFrameAxes } from '../scene/frame-axes.js';
import { makeAsymmetricBody } from '../scene/body.js';
import { setObjectRotation } from '../scene/adapter.js';
import { Group } from 'three';

/**
 * The converter's 3-D view, as the lessons draw a rotation: the fixed frame 0 (thin, faded), and the body with its
 * frame 1 turned by the rotation shown. The matrix comes from the core; the scene only draws it.
 * @param {HTMLElement} container
 * @param {string} label what the scene shows, for screen readers
 * @returns {{ show(m: number[]): void, setLabel(label: string): void, dispose(): void }}
 */
export function mountConverterView(container, label) {
  const view = new SceneView(container, { label });
  const turned = new Group();
  turned.add(makeFrameAxes({ index: 1 }), makeAsymmetricBody());
  view.scene.add(makeFrameAxes({ index: 0, length: 1.3, radius: 0.012, opacity: 0.45 }), turned);
  return {
    show(m) {
      setObjectRotation(turned, m);
      view.requestRender();
    },
    setLabel(text) {
      view.setLabel(text);
    },
    dispose() {
      view.dispose();
    },
  };
}
