import {
  AmbientLight,
  Color,
  DirectionalLight,
  PerspectiveCamera,
  Raycaster,
  Scene,
  Vector2,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { BACKGROUND } from './colors.js';

const scratchPointer = new Vector2();

/**
 * One live 3-D scene in the page: a canvas, a camera orbiting the origin, lights, and the course's conventions
 * (right-handed, z up). It renders on demand only — after a change, a camera move or a resize — and not at all
 * while off-screen; the WebGL context is created the first time the scene scrolls into view.
 *
 * The canvas keeps its drawing buffer (preserveDrawingBuffer) so tests can read its pixels; `data-frames` counts
 * the frames drawn, to check that nothing is drawn when nothing moves.
 */
export class SceneView {
  /**
   * @param {HTMLElement} container the element the canvas fills (its CSS decides the size)
   * @param {{ label: string, cameraPosition?: number[] }} options label: what the scene shows, for screen readers
   */
  constructor(container, { label, cameraPosition = [2.95, 2.05, 1.55] }) {
    this.container = container;
    this.scene = new Scene();
    this.scene.background = new Color(BACKGROUND);
    this.scene.add(new AmbientLight(0xffffff, 1.6));
    const sun = new DirectionalLight(0xffffff, 1.8);
    sun.position.set(2, 3, 5);
    this.scene.add(sun);

    this.camera = new PerspectiveCamera(44, 16 / 10, 0.05, 50);
    this.camera.up.set(0, 0, 1); // the course draws z up
    this.camera.position.set(...cameraPosition);

    this.canvas = document.createElement('canvas');
    this.canvas.className = 'scene-canvas';
    this.canvas.setAttribute('role', 'img');
    this.canvas.dataset.frames = '0';
    this.setLabel(label);
    container.append(this.canvas);

    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.enablePan = false;
    this.controls.minDistance = 2;
    this.controls.maxDistance = 9;
    this.controls.addEventListener('change', () => this.requestRender());

    this.renderer = null;
    this.visible = false;
    this.dirty = true;
    this.frame = 0;
    this.frames = 0;

    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.intersectionObserver = new IntersectionObserver((entries) => {
      for (const entry of entries) this.setVisible(entry.isIntersecting);
    });
    this.intersectionObserver.observe(container);
  }

  /** @param {string} label what the scene shows (the canvas's accessible name) */
  setLabel(label) {
    this.canvas.setAttribute('aria-label', label);
  }

  /** @param {boolean} visible whether any part of the scene is on screen */
  setVisible(visible) {
    this.visible = visible;
    if (!visible) {
      cancelAnimationFrame(this.frame);
      this.frame = 0;
      return;
    }
    if (!this.renderer) {
      this.renderer = new WebGLRenderer({
        canvas: this.canvas,
        antialias: true,
        preserveDrawingBuffer: true,
      });
      this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
      this.resize();
    }
    if (this.dirty) this.requestRender();
  }

  resize() {
    const width = this.container.clientWidth;
    const height = this.container.clientHeight;
    if (!width || !height) return;
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.renderer?.setSize(width, height, false);
    this.requestRender();
  }

  /** Asks for one frame; several requests before the next animation frame draw once. */
  requestRender() {
    this.dirty = true;
    if (!this.visible || !this.renderer || this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.dirty = false;
      this.renderer.render(this.scene, this.camera);
      this.frames += 1;
      this.canvas.dataset.frames = String(this.frames);
    });
  }

  /**
   * Lets the student drag `targets` (e.g. the body) to turn them; dragging elsewhere still orbits the camera.
   * @param {import('three').Object3D[]} targets what can be grabbed
   * @param {(dxPixels: number, dyPixels: number) => void} onDrag called with the pointer's motion since the last call
   */
  enableObjectDrag(targets, onDrag) {
    const raycaster = new Raycaster();
    let last = null;
    this.canvas.addEventListener('pointerdown', (event) => {
      const rect = this.canvas.getBoundingClientRect();
      scratchPointer.set(
        ((event.clientX - rect.left) / rect.width) * 2 - 1,
        -((event.clientY - rect.top) / rect.height) * 2 + 1,
      );
      raycaster.setFromCamera(scratchPointer, this.camera);
      if (raycaster.intersectObjects(targets, true).length === 0) return;
      last = [event.clientX, event.clientY];
      this.controls.enabled = false;
      this.canvas.setPointerCapture(event.pointerId);
      this.canvas.classList.add('dragging');
    });
    this.canvas.addEventListener('pointermove', (event) => {
      if (!last) return;
      const [x, y] = last;
      last = [event.clientX, event.clientY];
      onDrag(event.clientX - x, event.clientY - y);
    });
    const end = () => {
      if (!last) return;
      last = null;
      this.controls.enabled = true;
      this.canvas.classList.remove('dragging');
    };
    this.canvas.addEventListener('pointerup', end);
    this.canvas.addEventListener('pointercancel', end);
  }

  dispose() {
    cancelAnimationFrame(this.frame);
    this.resizeObserver.disconnect();
    this.intersectionObserver.disconnect();
    this.controls.dispose();
    this.renderer?.dispose();
    this.renderer?.forceContextLoss();
    this.canvas.remove();
  }
}
