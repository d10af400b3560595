// core.skinning (web/core/skinning.js over wasm/src/skinning.cpp) on the WebAssembly build, against independent
// per-vertex references built on tests/core/reference.js: LBS by 4×4 homogeneous matrices, DLB by quaternion products.
import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore } from './load.js';
import { PI, matrixOfQuat, maxDiff, qaxis, qconj, qmul, qrotate, random } from './reference.js';

let core;
beforeAll(async () => {
  core = await loadCore();
});

/** LBS of one vertex: Σ wⱼ Mⱼ with Mⱼ = [Rⱼ tⱼ; 0 0 0 1], applied to (v, 1). */
function lbsVertex(bones, idx, w, v) {
  const sum = Array.from({ length: 16 }, () => 0);
  idx.forEach((b, j) => {
    const r = matrixOfQuat(bones[b].q);
    const m = [
      ...r.slice(0, 3),
      bones[b].t[0],
      ...r.slice(3, 6),
      bones[b].t[1],
      ...r.slice(6, 9),
      bones[b].t[2],
    ];
    m.push(0, 0, 0, 1);
    m.forEach((x, c) => (sum[c] += w[j] * x));
  });
  const h = [...v, 1];
  return [0, 1, 2].map((r) => h.reduce((acc, x, c) => acc + sum[4 * r + c] * x, 0));
}

/** DLB of one vertex: Σ ±wⱼ (qⱼ, ½ tⱼ qⱼ) on the first bone's side, over |real|, then r v r* + 2 d r*. */
function dlbVertex(bones, idx, w, v) {
  const r = [0, 0, 0, 0];
  const d = [0, 0, 0, 0];
  const first = bones[idx[0]].q;
  idx.forEach((b, j) => {
    const { q, t } = bones[b];
    const dual = qmul([0, ...t], q).map((x) => x / 2);
    const side = q.reduce((acc, x, c) => acc + x * first[c], 0);
    const wj = side < 0 ? -w[j] : w[j];
    for (let c = 0; c < 4; c++) ((r[c] += wj * q[c]), (d[c] += wj * dual[c]));
  });
  const n = Math.hypot(...r);
  const rn = r.map((x) => x / n);
  const dn = d.map((x) => x / n);
  const t = qmul(dn, qconj(rn));
  return qrotate(rn, v).map((x, c) => x + 2 * t[c + 1]);
}

/** A workspace filled with a random mesh and pose; returns the workspace and the plain data the references use. */
function randomScene(seed, vertices, k, boneCount) {
  const rng = random(seed);
  const bones = Array.from({ length: boneCount }, () => ({
    q: rng.quaternion(),
    t: [rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)],
  }));
  const ws = core.skinning.workspace({ vertices, bonesPerVertex: k, bones: boneCount });
  const mesh = [];
  for (let i = 0; i < vertices; i++) {
    const v = [rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)];
    const raw = Array.from({ length: k }, () => rng.uniform(0.05, 1));
    const sum = raw.reduce((a, b) => a + b, 0);
    const w = raw.map((x) => x / sum);
    const idx = Array.from({ length: k }, () => Math.floor(rng.uniform(0, boneCount)));
    ws.rest.set(v, 3 * i);
    ws.weights.set(w, k * i);
    ws.boneIndices.set(idx, k * i);
    mesh.push({ v, w, idx });
  }
  poseBones(ws, bones);
  return { ws, bones, mesh };
}

/** Both bone forms from the core's own single-item functions, as the widgets fill them. */
function poseBones(ws, bones) {
  bones.forEach(({ q, t }, b) => {
    const r = core.matrixFromQuat(q);
    ws.boneMatrices.set([r[0], r[1], r[2], t[0], r[3], r[4], r[5], t[1], r[6], r[7], r[8], t[2]], 12 * b);
    const dq = core.dualQuatFromRotationTranslation(q, t);
    ws.boneDualQuats.set([...dq.real, ...dq.dual], 8 * b);
  });
}

const vertexOf = (out, i) => [out[3 * i], out[3 * i + 1], out[3 * i + 2]];

describe('core.skinning', () => {
  it('LBS is the blend of the bones’ homogeneous matrices, for 1 to 4 bones per vertex', () => {
    for (const k of [1, 2, 3, 4]) {
      const { ws, bones, mesh } = randomScene(100 + k, 200, k, 5);
      const out = ws.run('lbs');
      mesh.forEach(({ v, w, idx }, i) =>
        expect(maxDiff(vertexOf(out, i), lbsVertex(bones, idx, w, v))).toBeLessThan(1e-12),
      );
      ws.free();
    }
  });

  it('DLB moves each vertex by its blended, sign-aligned, normalised dual quaternion', () => {
    for (const k of [1, 2, 3, 4]) {
      const { ws, bones, mesh } = randomScene(200 + k, 200, k, 6);
      const out = ws.run('dlb');
      mesh.forEach(({ v, w, idx }, i) =>
        expect(maxDiff(vertexOf(out, i), dlbVertex(bones, idx, w, v))).toBeLessThan(1e-12),
      );
      // core.dualQuatBlend item by item gives the same motion.
      mesh.slice(0, 20).forEach(({ v, w, idx }, i) => {
        const dqs = idx.map((b) => core.dualQuatFromRotationTranslation(bones[b].q, bones[b].t));
        const p = core.dualQuatTransformPoint(core.dualQuatBlend(dqs, w), v);
        expect(maxDiff(vertexOf(out, i), p)).toBeLessThan(1e-12);
      });
      ws.free();
    }
  });

  it('at a half-turn twist LBS collapses the joint onto the axis and DLB keeps its radius', () => {
    const n = 32;
    const ws = core.skinning.workspace({ vertices: n, bonesPerVertex: 2, bones: 2 });
    for (let i = 0; i < n; i++) {
      const a = (2 * PI * i) / n;
      ws.rest.set([0, Math.cos(a), Math.sin(a)], 3 * i);
      ws.boneIndices.set([0, 1], 2 * i);
      ws.weights.set([0.5, 0.5], 2 * i);
    }
    poseBones(ws, [
      { q: [1, 0, 0, 0], t: [0, 0, 0] },
      { q: qaxis([1, 0, 0], PI), t: [0, 0, 0] },
    ]);
    const lbs = ws.run('lbs');
    const dlb = ws.run('dlb');
    for (let i = 0; i < n; i++) {
      expect(Math.hypot(lbs[3 * i + 1], lbs[3 * i + 2])).toBeLessThan(1e-12);
      expect(Math.hypot(dlb[3 * i + 1], dlb[3 * i + 2])).toBeCloseTo(1, 12);
    }
    ws.free();
  });

  it('runs unchecked with the checked bits, and each method keeps its own output', () => {
    const { ws } = randomScene(300, 500, 4, 7);
    const lbs = Array.from(ws.run('lbs'));
    const dlb = Array.from(ws.run('dlb'));
    expect(Array.from(ws.out('lbs'))).toEqual(lbs);
    ws.out('lbs').fill(0);
    ws.out('dlb').fill(0);
    expect(Array.from(ws.runUnchecked('lbs'))).toEqual(lbs);
    expect(Array.from(ws.runUnchecked('dlb'))).toEqual(dlb);
    // count: only the first vertices are deformed.
    ws.out('dlb').fill(7);
    ws.run('dlb', 10);
    expect(Array.from(ws.out('dlb').subarray(0, 30))).toEqual(dlb.slice(0, 30));
    expect(ws.out('dlb')[30]).toBe(7);
    ws.free();
  });

  it('names what is wrong with the mesh, the bones or the call', () => {
    const { ws } = randomScene(400, 20, 2, 3);
    ws.boneIndices[2 * 7 + 1] = 3;
    expect(() => ws.run('lbs')).toThrow('skinning.run(lbs): vertex 7: bone index 3 is not a bone (0 to 2)');
    ws.boneIndices[2 * 7 + 1] = 0;
    ws.weights[2 * 4] += 0.01;
    expect(() => ws.run('dlb')).toThrow('skinning.run(dlb): vertex 4: its weights must sum to 1');
    ws.weights[2 * 4] -= 0.01;
    ws.rest[5] = NaN;
    expect(() => ws.run('lbs')).toThrow('vertex 1: its rest position must hold finite numbers');
    ws.rest[5] = 0;
    ws.boneMatrices[12] = 2;
    expect(() => ws.run('lbs')).toThrow("bone 1's matrix: its 3×3 part must be a rotation");
    ws.boneDualQuats[16] += 0.5;
    expect(() => ws.run('dlb')).toThrow("bone 2's dual quaternion: its real part must be a unit quaternion");
    expect(() => ws.run('slerp')).toThrow('skinning.run: method must be "lbs" or "dlb", got "slerp"');
    expect(() => ws.run('lbs', 21)).toThrow(
      'skinning.run: count must be a whole number from 0 to 20, got 21',
    );
    // Unchecked runs on bad data give meaningless numbers, never a crash.
    expect(ws.runUnchecked('lbs')).toHaveLength(60);
    ws.free();
    expect(() => ws.run('lbs')).toThrow('skinning.run: this workspace was freed');
    expect(() => core.skinning.workspace({ vertices: 10, bonesPerVertex: 5, bones: 2 })).toThrow(
      'skinning.workspace: bonesPerVertex must be 1, 2, 3 or 4, got 5',
    );
    expect(() => core.skinning.workspace({ vertices: -1, bonesPerVertex: 2, bones: 2 })).toThrow(
      'skinning.workspace: vertices must be a whole number',
    );
    expect(() => core.skinning.workspace({ vertices: 1, bonesPerVertex: 2, bones: 0 })).toThrow(
      'skinning.workspace: bones must be a whole number from 1 to 1024, got 0',
    );
    expect(() => core.skinning.workspace()).toThrow(
      'skinning.workspace: give { vertices, bonesPerVertex, bones }',
    );
  });

  it('keeps its data when the module’s memory grows under it, and its getters give fresh views', () => {
    const { ws, bones, mesh } = randomScene(500, 100, 2, 3);
    const before = ws.rest;
    // A big workspace grows the memory (detaching every old view).
    const big = core.skinning.workspace({ vertices: 4_000_000, bonesPerVertex: 4, bones: 1 });
    expect(before.length).toBe(0);
    const out = ws.run('dlb');
    mesh.forEach(({ v, w, idx }, i) =>
      expect(maxDiff(vertexOf(out, i), dlbVertex(bones, idx, w, v))).toBeLessThan(1e-12),
    );
    big.free();
    ws.free();
  });
});
