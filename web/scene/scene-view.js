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
 * At most this many scenes hold a WebGL context at once. Chromium keeps 16 per page and silently kills the oldest
 * beyond; instead we release the scene hidden the longest and rebuild it when it scrolls back. Tests lower the
 * budget through `window.M3D_MAX_LIVE_SCENES`.
 */
const DEFAULT_MAX_LIVE_SCENES = 8;
/** @type {Set<SceneView>} the scenes that hold a WebGL context now */
const liveScenes = new Set();
/** @type {Set<SceneView>} every scene of the page */
const allScenes = new Set();

/**
 * A printed page has no live scene: before printing, each scene is drawn once more and its picture put in an
 * <img class="scene-still"> beside the canvas, which the print style shows instead of it (web/styles/print.css).
 * A scene without a WebGL context gets one for the picture and gives it back, so the budget holds.
 */
export function takeStills() {
  for (const view of allScenes) view.takeStill();
}
if (typeof window !== 'undefined') {
  window.addEventListener('beforeprint', takeStills);
  // a print preview emulated by the browser (and the tests) changes the media without a beforeprint event
  window.matchMedia?.('print').addEventListener?.('change', (event) => event.matches && takeStills());
}

function maxLiveScenes() {
  const override = Number(globalThis.M3D_MAX_LIVE_SCENES);
  return Number.isInteger(override) && override > 0 ? override : DEFAULT_MAX_LIVE_SCENES;
}

/** Frees the context of the scene off-screen the longest, when the budget is spent. */
function makeRoomForOneContext() {
  if (liveScenes.size < maxLiveScenes()) return;
  const hidden = [...liveScenes]
    .filter((view) => !view.visible)
    .sort((a, b) => a.hiddenSince - b.hiddenSince);
  hidden[0]?.releaseContext();
}

/**
 * One live 3-D scene in the page: a canvas, a camera orbiting the origin, lights, and the course's conventions
 * (right-handed, z up). It renders on demand only — after a change, a camera move or a resize — and not at all
 * while off-screen; the WebGL context is created the first time the scene scrolls into view.
 *
 * The canvas keeps its drawing buffer (preserveDrawingBuffer) so tests can read its pixels; `data-frames` counts
 * the frames drawn, to check that nothing is drawn when nothing moves; `data-context` says whether the scene holds
 * a WebGL context ('live') or not ('none' yet, or 'released' to make room for others).
 */
export class SceneView {
  /**
   * @param {HTMLElement} container the element the canvas fills (its CSS decides the size)
   * @param {{ label: string, cameraPosition?: number[] }} options label: what the scene shows, for screen readers;
   *   cameraPosition in scene units (a frame axis is 1 long)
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
    this.canvas.dataset.context = 'none';
    /** @type {[string, EventListener][]} listeners of the widget on the canvas, moved to a fresh canvas if need be */
    this.canvasListeners = [];
    this.setLabel(label);
    container.append(this.canvas);

    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.enablePan = false;
    this.controls.minDistance = 2;
    this.controls.maxDistance = 9;
    this.controls.addEventListener('change', () => this.requestRender());

    this.renderer = null;
    this.visible = false;
    this.hiddenSince = 0;
    this.dirty = true;
    this.frame = 0;
    this.frames = 0;

    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.intersectionObserver = new IntersectionObserver((entries) => {
      for (const entry of entries) this.setVisible(entry.isIntersecting);
    });
    this.intersectionObserver.observe(container);
    allScenes.add(this);
  }

  /** Draws the scene now and keeps the picture as the scene's still (see takeStills). */
  takeStill() {
    const hadContext = Boolean(this.renderer);
    if (!hadContext) this.createRenderer();
    this.applySize();
    this.renderer.render(this.scene, this.camera);
    let still = this.container.querySelector(':scope > img.scene-still');
    if (!still) {
      still = document.createElement('img');
      still.className = 'scene-still';
      this.container.append(still);
    }
    still.alt = this.canvas.getAttribute('aria-label') ?? '';
    still.src = this.canvas.toDataURL('image/png');
    if (!hadContext && !this.visible) this.releaseContext();
  }

  /** @param {string} label what the scene shows (the canvas's accessible name) */
  setLabel(label) {
    this.canvas.setAttribute('aria-label', label);
  }

  /** @param {boolean} visible whether any part of the scene is on screen */
  setVisible(visible) {
    this.visible = visible;
    if (!visible) {
      this.hiddenSince = performance.now();
      cancelAnimationFrame(this.frame);
      this.frame = 0;
      return;
    }
    if (this.dirty || !this.renderer) this.requestRender();
  }

  /**
   * Creates the WebGL context, making room first if the budget is spent. Called from an animation frame, so that
   * every scene has heard from its IntersectionObserver and the ones that scrolled away count as hidden.
   */
  createRenderer() {
    makeRoomForOneContext();
    this.renderer = new WebGLRenderer({ canvas: this.canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    liveScenes.add(this);
    this.canvas.dataset.context = 'live';
    this.applySize();
  }

  /**
   * Gives the WebGL context back (the scene is off-screen and others need one). A canvas keeps a lost context for
   * good, so a fresh canvas takes its place, with the camera controls and the listeners moved over; the scene graph
   * stays as it is, and the next renderer uploads it again.
   */
  releaseContext() {
    if (!this.renderer) return;
    cancelAnimationFrame(this.frame);
    this.frame = 0;
    this.renderer.dispose();
    this.renderer.forceContextLoss();
    this.renderer = null;
    liveScenes.delete(this);
    const fresh = this.canvas.cloneNode(false);
    fresh.dataset.context = 'released';
    this.canvas.replaceWith(fresh);
    this.canvas = fresh;
    this.controls.connect(fresh);
    for (const [type, listener] of this.canvasListeners) fresh.addEventListener(type, listener);
    this.dirty = true;
  }

  resize() {
    this.applySize();
    this.requestRender();
  }

  /** Fits the camera and the drawing buffer to the container's size in CSS pixels. */
  applySize() {
    const width = this.container.clientWidth;
    const height = this.container.clientHeight;
    if (!width || !height) return;
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.renderer?.setSize(width, height, false);
  }

  /** Asks for one frame; several requests before the next animation frame draw once, off-screen ones not at all. */
  requestRender() {
    this.dirty = true;
    if (!this.visible || this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      if (!this.visible) return;
      if (!this.renderer) this.createRenderer();
      this.dirty = false;
      this.renderer.render(this.scene, this.camera);
      this.frames += 1;
      this.canvas.dataset.frames = String(this.frames);
    });
  }

  /** Listens on the canvas, and on any canvas that later replaces it (see releaseContext). */
  listen(type, listener) {
    this.canvasListeners.push([type, listener]);
    this.canvas.addEventListener(type, listener);
  }

  /**
   * Lets the student drag `targets` (e.g. the body) to turn them; dragging elsewhere still orbits the camera.
   * @param {import('three').Object3D[]} targets what can be grabbed
   * @param {(dxPixels: number, dyPixels: number, event: PointerEvent) => void} onDrag called with the pointer's
   *   motion since the last call (and the event, for a widget that follows the pointer itself: see pointerRay)
   */
  enableObjectDrag(targets, onDrag) {
    const raycaster = new Raycaster();
    let last = null;
    this.listen('pointerdown', (event) => {
      if (this.pointerRay(event, raycaster).intersectObjects(targets, true).length === 0) return;
      last = [event.clientX, event.clientY];
      this.controls.enabled = false;
      this.canvas.setPointerCapture(event.pointerId);
      this.canvas.classList.add('dragging');
    });
    this.listen('pointermove', (event) => {
      if (!last) return;
      const [x, y] = last;
      last = [event.clientX, event.clientY];
      onDrag(event.clientX - x, event.clientY - y, event);
    });
    const end = () => {
      if (!last) return;
      last = null;
      this.controls.enabled = true;
      this.canvas.classList.remove('dragging');
    };
    this.listen('pointerup', end);
    this.listen('pointercancel', end);
  }

  /**
   * The ray from the camera through the pointer, to find where in the scene a drag is (a point dragged on a plane).
   * @param {PointerEvent} event
   * @param {Raycaster} [raycaster] reused if given
   * @returns {Raycaster}
   */
  pointerRay(event, raycaster = new Raycaster()) {
    const rect = this.canvas.getBoundingClientRect();
    scratchPointer.set(
      ((event.clientX - rect.left) / rect.width) * 2 - 1,
      -((event.clientY - rect.top) / rect.height) * 2 + 1,
    );
    raycaster.setFromCamera(scratchPointer, this.camera);
    return raycaster;
  }

  dispose() {
    cancelAnimationFrame(this.frame);
    liveScenes.delete(this);
    allScenes.delete(this);
    this.resizeObserver.disconnect();
    this.intersectionObserver.disconnect();
    this.controls.dispose();
    this.renderer?.dispose();
    this.renderer?.forceContextLoss();
    this.canvas.remove();
  }
}
