import { BoxGeometry, Group, Mesh, MeshLambertMaterial } from 'three';
import { setObjectRotation } from '../../scene/adapter.js';
import { PLATES } from './belt-path.js';

/** where the belt starts (the wall) and ends (under the body), along x, scene units */
export const WALL_X = -1.55;
export const BELT_END_X = 0.35;
/** the body's centre: its tail sits on the belt's last plate */
export const BODY_X = 0.95;

/**
 * The belt of the belt trick, drawn as a row of thin plates from a fixed wall to the body, each plate posed by its
 * own rotation (one point of S³ each): orange on one face and blue on the other, so a twist shows at a glance.
 * @returns {{ group: Group, pose: (matrices: Float64Array | number[]) => void }} pose takes 9 numbers per plate,
 *   row-major, from the core
 */
export function makeBelt() {
  const group = new Group();
  const wall = new Mesh(new BoxGeometry(0.05, 1.1, 1.1), new MeshLambertMaterial({ color: 0xb9bcc2 }));
  wall.position.x = WALL_X - 0.03;
  group.add(wall);
  const step = (BELT_END_X - WALL_X) / (PLATES - 1);
  const faceGeometry = new BoxGeometry(step * 1.02, 0.42, 0.008);
  const front = new MeshLambertMaterial({ color: 0xe08a00 });
  const back = new MeshLambertMaterial({ color: 0x1f6fd1 });
  const plates = Array.from({ length: PLATES }, (_, k) => {
    const plate = new Group();
    const top = new Mesh(faceGeometry, front);
    top.position.z = 0.004;
    const bottom = new Mesh(faceGeometry, back);
    bottom.position.z = -0.004;
    plate.add(top, bottom);
    plate.userData.x = WALL_X + k * step;
    group.add(plate);
    return plate;
  });
  return {
    group,
    pose(matrices) {
      plates.forEach((plate, k) =>
        setObjectRotation(plate, Array.from(matrices.slice(9 * k, 9 * k + 9)), [plate.userData.x, 0, 0]),
      );
    },
  };
}
