import { BoxGeometry, ConeGeometry, Group, Mesh, MeshLambertMaterial } from 'three';
import { BODY_COLORS } from './colors.js';

/**
 * A small aeroplane-like body whose orientation reads at a glance, in its own frame: the nose points along +x, the
 * fin stands up along +z, and only the +y wing has a yellow tip (so a half-turn about x cannot be mistaken for the
 * identity). Its size (about 1.3 long) fits inside the unit axes.
 * @returns {Group} meshes named for picking
 */
export function makeAsymmetricBody() {
  const hull = new MeshLambertMaterial({ color: BODY_COLORS.hull });
  const body = new Group();
  body.name = 'body';
  const fuselage = new Mesh(new BoxGeometry(0.9, 0.14, 0.14), hull);
  const nose = new Mesh(
    new ConeGeometry(0.07, 0.22, 16),
    new MeshLambertMaterial({ color: BODY_COLORS.nose }),
  );
  nose.rotation.z = -Math.PI / 2; // the cone is built along +y; lay it along +x
  nose.position.x = 0.56;
  const wing = new Mesh(new BoxGeometry(0.26, 0.9, 0.03), hull);
  wing.position.x = 0.05;
  const wingTip = new Mesh(
    new BoxGeometry(0.26, 0.12, 0.035),
    new MeshLambertMaterial({ color: BODY_COLORS.wingTip }),
  );
  wingTip.position.set(0.05, 0.45, 0);
  const fin = new Mesh(
    new BoxGeometry(0.18, 0.03, 0.26),
    new MeshLambertMaterial({ color: BODY_COLORS.fin }),
  );
  fin.position.set(-0.36, 0, 0.19);
  body.add(fuselage, nose, wing, wingTip, fin);
  body.scale.setScalar(1.25);
  return body;
}
