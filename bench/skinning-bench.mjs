// The skinning benchmark (issue 18): LBS and DLB of a 10,000- and a 100,000-vertex mesh per frame, k = 2 and 4 bones
// per vertex, natively (build/native/rotcore_skinning_bench), in wasm without the JS boundary ("wasm inside",
// build/wasm/rotcore_skinning_bench_wasm.cjs), through core.skinning's workspace in node (checked and unchecked, the
// mesh and bones written in place in the module's memory) and in plain JS with three.js's types (Matrix4, Vector3,
// Quaternion), side by side in one run. Figures: CPU time per vertex and per frame (the best of REPEATS runs of
// about 10⁶ vertices); they go into docs/benchmarks.md by hand, with the machine and its load.
import { execFileSync } from 'node:child_process';
import os from 'node:os';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { loadRotationCore } from '../web/core/rotation-core.js';

const REPEATS = Number(process.argv[2] ?? 5);
const SIZES = [10_000, 100_000];
const KS = [2, 4];
const BONES = 8;
const FRAME_MS = 1000 / 60;

const core = await loadRotationCore();
const cpuNs = () => {
  const { user, system } = process.cpuUsage();
  return (user + system) * 1000;
};
let sink = 0;

function bestNsPerVertex(n, passes, frame) {
  let best = Infinity;
  for (let r = 0; r < REPEATS; r++) {
    const t0 = cpuNs();
    for (let p = 0; p < passes; p++) frame();
    best = Math.min(best, (cpuNs() - t0) / (n * passes));
  }
  return best;
}

/** The same kind of mesh and pose as wasm/bench/skinning_bench.cpp, drawn in the workspace itself. */
function scene(n, k) {
  let seed = 42;
  const uni = () => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return seed / 2147483648;
  };
  const ws = core.skinning.workspace({ vertices: n, bonesPerVertex: k, bones: BONES });
  const { rest, weights, boneIndices } = ws;
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < 3; c++) rest[3 * i + c] = 6 * uni() - 3;
    let sum = 0;
    for (let j = 0; j < k; j++) sum += weights[k * i + j] = 0.05 + uni();
    for (let j = 0; j < k; j++) {
      weights[k * i + j] /= sum;
      boneIndices[k * i + j] = Math.floor(uni() * BONES) % BONES;
    }
  }
  const poses = [];
  for (let b = 0; b < BONES; b++) {
    const q = [uni() - 0.5, uni() - 0.5, uni() - 0.5, uni() - 0.5];
    const len = Math.hypot(...q);
    const unit = q.map((x) => x / len);
    const t = [4 * uni() - 2, 4 * uni() - 2, 4 * uni() - 2];
    const r = core.matrixFromQuat(unit);
    ws.boneMatrices.set([r[0], r[1], r[2], t[0], r[3], r[4], r[5], t[1], r[6], r[7], r[8], t[2]], 12 * b);
    const dq = core.dualQuatFromRotationTranslation(unit, t);
    ws.boneDualQuats.set([...dq.real, ...dq.dual], 8 * b);
    poses.push({ q: unit, t, dq });
  }
  return { ws, poses };
}

/** three.js's CPU skinning (SkinnedMesh.applyBoneTransform's loop) and DLB written with its Quaternion/Vector3. */
function threeSkinning(ws, poses) {
  const n = ws.vertices;
  const k = ws.bonesPerVertex;
  const rest = new Float64Array(ws.rest);
  const weights = new Float64Array(ws.weights);
  const indices = new Int32Array(ws.boneIndices);
  const out = new Float32Array(3 * n);
  const matrices = poses.map(({ q, t }) =>
    new Matrix4().compose(new Vector3(...t), new Quaternion(q[1], q[2], q[3], q[0]), new Vector3(1, 1, 1)),
  );
  const reals = poses.map(({ dq }) => new Quaternion(dq.real[1], dq.real[2], dq.real[3], dq.real[0]));
  const duals = poses.map(({ dq }) => new Quaternion(dq.dual[1], dq.dual[2], dq.dual[3], dq.dual[0]));
  const v = new Vector3();
  const acc = new Vector3();
  const tmp = new Vector3();
  const r = new Quaternion();
  const d = new Quaternion();
  const conj = new Quaternion();
  return {
    lbs() {
      for (let i = 0; i < n; i++) {
        v.set(rest[3 * i], rest[3 * i + 1], rest[3 * i + 2]);
        acc.set(0, 0, 0);
        for (let j = 0; j < k; j++) {
          const w = weights[k * i + j];
          acc.addScaledVector(tmp.copy(v).applyMatrix4(matrices[indices[k * i + j]]), w);
        }
        out[3 * i] = acc.x;
        out[3 * i + 1] = acc.y;
        out[3 * i + 2] = acc.z;
      }
      sink += out[0];
    },
    dlb() {
      for (let i = 0; i < n; i++) {
        const first = reals[indices[k * i]];
        r.set(0, 0, 0, 0);
        d.set(0, 0, 0, 0);
        for (let j = 0; j < k; j++) {
          const b = indices[k * i + j];
          const w = reals[b].dot(first) < 0 ? -weights[k * i + j] : weights[k * i + j];
          const rb = reals[b];
          const db = duals[b];
          r.set(r.x + w * rb.x, r.y + w * rb.y, r.z + w * rb.z, r.w + w * rb.w);
          d.set(d.x + w * db.x, d.y + w * db.y, d.z + w * db.z, d.w + w * db.w);
        }
        const len = r.length();
        r.set(r.x / len, r.y / len, r.z / len, r.w / len);
        d.set(d.x / len, d.y / len, d.z / len, d.w / len);
        // t = 2 d r*, then r v r* + t.
        conj.copy(r).conjugate();
        const t = d.multiply(conj);
        v.set(rest[3 * i], rest[3 * i + 1], rest[3 * i + 2]).applyQuaternion(r);
        out[3 * i] = v.x + 2 * t.x;
        out[3 * i + 1] = v.y + 2 * t.y;
        out[3 * i + 2] = v.z + 2 * t.z;
      }
      sink += out[0];
    },
    out,
  };
}

function childFigures(command, args) {
  try {
    const text = execFileSync(command, args, { encoding: 'utf8' });
    return Object.fromEntries(
      text
        .trim()
        .split('\n')
        .map((line) => JSON.parse(line))
        .map(({ name, nsPerVertex }) => [name, nsPerVertex]),
    );
  } catch (err) {
    console.error(`(${command} did not run: ${err.message.split('\n')[0]})`);
    return {};
  }
}

const fmt = (x) => (Number.isFinite(x) ? x.toFixed(2) : '–');
const ratio = (a, b) => (Number.isFinite(a) && Number.isFinite(b) ? (a / b).toFixed(2) : '–');
const native = new URL('../build/native/rotcore_skinning_bench', import.meta.url).pathname;
const inside = new URL('../build/wasm/rotcore_skinning_bench_wasm.cjs', import.meta.url).pathname;

console.log(`\nSkinning: ${os.cpus().length} × ${os.cpus()[0].model}, load ${os.loadavg()[0].toFixed(1)}`);
console.log('ns per vertex (CPU time), and ms per frame for DLB; best of', REPEATS);
const header =
  '| mesh | method | native | native unchecked | wasm inside | workspace | workspace unchecked | three.js | ' +
  'workspace / native | unchecked / native unchecked | three.js / workspace | ms per frame (workspace) | share of 16.7 ms |';
console.log(header);
console.log('|' + ' --- |'.repeat(13));
for (const n of SIZES) {
  for (const k of KS) {
    const passes = Math.max(1, Math.round(1_000_000 / n));
    const args = [String(n), String(k), String(REPEATS), String(passes)];
    const nat = childFigures(native, args);
    const ins = childFigures('node', [inside, ...args]);
    const { ws, poses } = scene(n, k);
    const three = threeSkinning(ws, poses);
    for (const method of ['lbs', 'dlb']) {
      const checked = bestNsPerVertex(n, passes, () => (sink += ws.run(method)[0]));
      const unchecked = bestNsPerVertex(n, passes, () => (sink += ws.runUnchecked(method)[0]));
      const js = bestNsPerVertex(n, passes, three[method]);
      // The three.js loop computes the same positions (a check that the comparison is fair).
      const wasmOut = ws.out(method);
      let diff = 0;
      for (let i = 0; i < 3 * n; i++) diff = Math.max(diff, Math.abs(wasmOut[i] - three.out[i]));
      if (diff > 1e-4) throw new Error(`three.js ${method} differs from the core's by ${diff}`);
      const ms = (checked * n) / 1e6;
      console.log(
        `| ${n.toLocaleString('en')} × k=${k} | ${method.toUpperCase()} | ${fmt(nat[method])} | ` +
          `${fmt(nat[`${method}/unchecked`])} | ${fmt(ins[method])} | ${fmt(checked)} | ${fmt(unchecked)} | ` +
          `${fmt(js)} | ${ratio(checked, nat[method])} | ${ratio(unchecked, nat[`${method}/unchecked`])} | ` +
          `${ratio(js, checked)} | ${ms.toFixed(2)} | ${((100 * ms) / FRAME_MS).toFixed(0)} % |`,
      );
    }
    ws.free();
  }
}
if (sink === 42) console.log('');
