import {
  BufferGeometry,
  CylinderGeometry,
  Float32BufferAttribute,
  Group,
  Line,
  LineDashedMaterial,
  Mesh,
  MeshLambertMaterial,
  SphereGeometry,
  Vector3,
} from 'three';
import { AXIS_COLORS } from './colors.js';
import { makeTextSprite } from './text-sprite.js';

const UP = new Vector3(0, 1, 0); // three.js builds cylinders along +y
const scratchA = new Vector3();
const scratchB = new Vector3();

/**
 * A point of space as a small ball, optionally named (P, v…). Its position is a core vector, set by the caller.
 * @param {{ radius?: number, color?: number, label?: string, labelColor?: string }} [options] scene units
 * @returns {Group} the ball is named 'point' (for picking)
 */
export function makePoint({ radius = 0.07, color = 0x2b2b33, label = '', labelColor = '#2b2b33' } = {}) {
  const group = new Group();
  const ball = new Mesh(new SphereGeometry(radius, 20, 14), new MeshLambertMaterial({ color }));
  ball.name = 'point';
  group.add(ball);
  if (label) {
    const text = makeTextSprite(label, labelColor, 0.22);
    text.position.set(0, 0, radius + 0.16);
    group.add(text);
  }
  return group;
}

/**
 * A solid segment from a to b (a thin cylinder): the signed length of a coordinate along its axis. Placing it is
 * drawing; both ends come from the core.
 * @param {number[]} a @param {number[]} b [x, y, z]
 * @param {{ color: number, radius?: number, opacity?: number }} options
 * @returns {Mesh}
 */
export function makeSegment(a, b, { color, radius = 0.03, opacity = 1 }) {
  scratchA.set(...a);
  scratchB.set(...b);
  const length = scratchA.distanceTo(scratchB);
  const mesh = new Mesh(
    new CylinderGeometry(radius, radius, Math.max(length, 1e-6), 10),
    new MeshLambertMaterial({ color, transparent: opacity < 1, opacity }),
  );
  mesh.position.copy(scratchA).add(scratchB).multiplyScalar(0.5);
  if (length > 1e-9) mesh.quaternion.setFromUnitVectors(UP, scratchB.sub(scratchA).normalize());
  mesh.visible = length > 1e-9;
  return mesh;
}

/**
 * A dashed line from a to b (a projection line).
 * @param {number[]} a @param {number[]} b
 * @param {{ color?: number, opacity?: number }} [options]
 * @returns {Line}
 */
export function makeDashedLine(a, b, { color = 0x55575f, opacity = 0.9 } = {}) {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute([...a, ...b], 3));
  const line = new Line(
    geometry,
    new LineDashedMaterial({ color, dashSize: 0.06, gapSize: 0.04, transparent: true, opacity }),
  );
  line.computeLineDistances();
  return line;
}

/**
 * The projections of a point on the three axes of a frame: for each axis, a solid segment in the axis's colour
 * from the origin to the foot v_i e_i (its signed length is the coordinate v_i) and a dashed line from the point to
 * that foot. The feet are computed by the caller with the core (v_i times the axis, in the scene's frame).
 * @param {number[]} point [x, y, z] in the scene's frame
 * @param {number[][]} feet the three feet, in the scene's frame
 * @param {{ opacity?: number, radius?: number, dashColor?: number }} [options]
 * @returns {Group}
 */
export function makeProjections(point, feet, { opacity = 1, radius = 0.03, dashColor } = {}) {
  const group = new Group();
  for (const [i, axis] of ['x', 'y', 'z'].entries()) {
    group.add(makeSegment([0, 0, 0], feet[i], { color: AXIS_COLORS[axis], radius, opacity }));
    group.add(makeDashedLine(point, feet[i], { color: dashColor }));
  }
  return group;
}
