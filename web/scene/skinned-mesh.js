import { BufferAttribute, BufferGeometry, Color, DoubleSide, Mesh, MeshLambertMaterial } from 'three';

/**
 * A skinned arm for lesson 7's widgets: a tube along x from 0 to `length`, `rings` rings of `segments` vertices,
 * held by two bones, the upper arm (bone 0, fixed) and the forearm (bone 1, turned about the joint at x = length/2).
 * Each vertex has k = 2 influences (bone 0, bone 1), the forearm's weight rising smoothly over `blend` each side of
 * the joint. The core deforms it (core.skinning, web/core/skinning.js); three.js only draws what the core computed.
 */
export const ARM = { length: 2.4, radius: 0.28 };

/**
 * @param {{ rings: number, segments: number, blend?: number }} shape
 * @returns {{ vertices: number, rings: number, segments: number, joint: number[], jointRing: number,
 *   rest: Float64Array, boneIndices: Int32Array, weights: Float64Array, triangles: Uint32Array }}
 */
export function armMesh({ rings, segments, blend = 0.35 }) {
  const { length, radius } = ARM;
  const vertices = rings * segments;
  const rest = new Float64Array(3 * vertices);
  const boneIndices = new Int32Array(2 * vertices);
  const weights = new Float64Array(2 * vertices);
  const middle = length / 2;
  for (let r = 0; r < rings; r++) {
    const x = (length * r) / (rings - 1);
    // smoothstep from 0 (upper arm) to 1 (forearm) over [middle − blend, middle + blend]
    const s = Math.min(1, Math.max(0, (x - middle + blend) / (2 * blend)));
    const w1 = s * s * (3 - 2 * s);
    for (let k = 0; k < segments; k++) {
      const i = r * segments + k;
      const a = (2 * Math.PI * k) / segments;
      rest.set([x, radius * Math.cos(a), radius * Math.sin(a)], 3 * i);
      boneIndices.set([0, 1], 2 * i);
      weights.set([1 - w1, w1], 2 * i);
    }
  }
  const triangles = new Uint32Array(6 * (rings - 1) * segments);
  let t = 0;
  for (let r = 0; r + 1 < rings; r++)
    for (let k = 0; k < segments; k++) {
      const a = r * segments + k;
      const b = r * segments + ((k + 1) % segments);
      triangles.set([a, b, a + segments, b, b + segments, a + segments], t);
      t += 6;
    }
  // the ring nearest the joint: its cross-section is what LBS loses
  const jointRing = Math.round((rings - 1) / 2);
  return {
    vertices,
    rings,
    segments,
    joint: [middle, 0, 0],
    jointRing,
    rest,
    boneIndices,
    weights,
    triangles,
  };
}

/** Copies the mesh into a skinning workspace (once: the mesh does not change, only the bones). */
export function fillWorkspace(ws, mesh) {
  ws.rest.set(mesh.rest);
  ws.boneIndices.set(mesh.boneIndices);
  ws.weights.set(mesh.weights);
}

/**
 * Writes the arm's two bones into the workspace, in both forms, from the core: bone 0 at rest, bone 1 turned by q
 * about the joint c (x ↦ q (x − c) q* + c, i.e. the rotation q then the translation c − q c q*, from
 * core.rotateAboutPoint). Returns the forearm's quaternion and translation.
 */
export function poseArm(core, ws, mesh, q) {
  const t = core.rotateAboutPoint(q, mesh.joint, [0, 0, 0]);
  const bones = [
    { q: [1, 0, 0, 0], t: [0, 0, 0] },
    { q, t },
  ];
  bones.forEach((bone, b) => {
    const r = core.matrixFromQuat(bone.q);
    const m = ws.boneMatrices;
    m.set([r[0], r[1], r[2], bone.t[0], r[3], r[4], r[5], bone.t[1], r[6], r[7], r[8], bone.t[2]], 12 * b);
    const dq = core.dualQuatFromRotationTranslation(bone.q, bone.t);
    ws.boneDualQuats.set(dq.real, 8 * b);
    ws.boneDualQuats.set(dq.dual, 8 * b + 4);
  });
  return bones[1];
}

/**
 * The area of a ring's polygon (its vector area ½ |Σ pₖ × pₖ₊₁|, exact for a flat ring, the projected area of a
 * twisted one) from 3 numbers per vertex.
 */
export function ringArea(positions, mesh, ring) {
  const { segments } = mesh;
  let ax = 0;
  let ay = 0;
  let az = 0;
  for (let k = 0; k < segments; k++) {
    const p = 3 * (ring * segments + k);
    const q = 3 * (ring * segments + ((k + 1) % segments));
    const [x0, y0, z0] = [positions[p], positions[p + 1], positions[p + 2]];
    const [x1, y1, z1] = [positions[q], positions[q + 1], positions[q + 2]];
    ax += y0 * z1 - z0 * y1;
    ay += z0 * x1 - x0 * z1;
    az += x0 * y1 - y0 * x1;
  }
  return Math.hypot(ax, ay, az) / 2;
}

/** A three.js mesh drawing `mesh`'s triangles, whose positions `draw(out)` sets from a core output view. */
export function drawnArm(mesh, color) {
  const geometry = new BufferGeometry();
  const positions = new Float32Array(3 * mesh.vertices);
  positions.set(mesh.rest);
  geometry.setAttribute('position', new BufferAttribute(positions, 3));
  geometry.setIndex(new BufferAttribute(mesh.triangles, 1));
  // four light stripes along the arm, so that a twist shows on a round tube
  const base = new Color(color);
  const light = base.clone().lerp(new Color(0xffffff), 0.55);
  const colors = new Float32Array(3 * mesh.vertices);
  for (let i = 0; i < mesh.vertices; i++) {
    const k = i % mesh.segments;
    const c = Math.floor((8 * k) / mesh.segments) % 2 === 0 ? base : light;
    colors.set([c.r, c.g, c.b], 3 * i);
  }
  geometry.setAttribute('color', new BufferAttribute(colors, 3));
  const material = new MeshLambertMaterial({ vertexColors: true, side: DoubleSide });
  const object = new Mesh(geometry, material);
  return {
    object,
    /** @param {Float64Array} out the core's deformed positions (3 per vertex) */
    draw(out) {
      positions.set(out);
      geometry.attributes.position.needsUpdate = true;
      // shading only: three.js's normals of the triangles the core moved
      geometry.computeVertexNormals();
      geometry.computeBoundingSphere();
    },
    dispose() {
      geometry.dispose();
      material.dispose();
    },
  };
}
