import { CylinderGeometry, Group, Mesh, MeshLambertMaterial, SphereGeometry, TorusGeometry } from 'three';
import { AXIS_COLORS, AXIS_CSS, ACCENT } from './colors.js';
import { makeTextSprite } from './text-sprite.js';

/**
 * One ring of a gimbal rig, drawn as in Blender's "gimbal" view: a circle perpendicular to the axis it turns about,
 * with a knob on its rim (so that its own turn shows) and its axle through the centre. The ring is built in its own
 * frame; the widget poses the whole group with the core's partial product (adapter.setObjectRotation), so the ring,
 * its knob and its axle all follow the core's numbers. Two rings whose axes line up are then coplanar: gimbal lock.
 */

/** Where the knob sits on the rim, for each axis: the next axis in the cycle x → y → z → x. */
const KNOB_AT = { x: [0, 1, 0], y: [0, 0, 1], z: [1, 0, 0] };

/**
 * @param {{ axis: 'x'|'y'|'z', radius: number, label: string, tube?: number }} options radius in scene units;
 *   label e.g. "y′ (θ)"
 * @returns {Group & { userData: { setHighlight: (on: boolean) => void } }}
 */
export function makeGimbalRing({ axis, radius, label, tube = 0.03 }) {
  const color = AXIS_COLORS[axis];
  const material = new MeshLambertMaterial({ color });
  const ring = new Group();
  ring.name = `ring-${axis}`;

  // TorusGeometry lies in its xy plane (normal +z); the fixed turns below stand it perpendicular to its axis.
  const torus = new Mesh(new TorusGeometry(radius, tube, 12, 96), material);
  const axle = new Mesh(new CylinderGeometry(tube * 0.45, tube * 0.45, radius * 2.3, 10), material);
  if (axis === 'x') {
    torus.rotation.y = Math.PI / 2;
    axle.rotation.z = Math.PI / 2;
  } else if (axis === 'y') {
    torus.rotation.x = Math.PI / 2;
  } else {
    axle.rotation.x = Math.PI / 2;
  }
  const knob = new Mesh(new SphereGeometry(tube * 2.4, 16, 12), material);
  knob.position.set(...KNOB_AT[axis].map((c) => c * radius));
  const text = makeTextSprite(label, AXIS_CSS[axis], 0.17);
  // the label rides beside the knob, so that each ring's name follows its own turn and two aligned rings'
  // names stay apart
  text.position.set(...KNOB_AT[axis].map((c) => c * (radius + 0.2)));
  ring.add(torus, axle, knob, text);

  ring.userData.setHighlight = (on) => {
    material.color.setHex(on ? ACCENT : color);
    material.emissive.setHex(on ? 0x4a2a00 : 0x000000);
  };
  return ring;
}
