// The core's benchmark: 1e6-item batches (quaternion products, quaternion→matrix, matrix→quaternion,
// Euler→matrix, SLERP, vector rotation), natively (wasm/bench), through the WebAssembly batch API
// in node, and with three.js's own maths in JS, in one run. Prints ns/op and the ratios; the
// figures go into docs/benchmarks.md by hand, with the machine.
import { execFileSync } from 'node:child_process';
import os from 'node:os';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import { loadRotationCore } from '../web/core/rotation-core.js';

const N = Number(process.argv[2] ?? 1_000_000);
const REPEATS = Number(process.argv[3] ?? 5);

function bestNsPerOp(work) {
  let best = Infinity;
  for (let r = 0; r < REPEATS; r++) {
    const t0 = process.hrtime.bigint();
    work();
    const t1 = process.hrtime.bigint();
    best = Math.min(best, Number(t1 - t0) / N);
  }
  return best;
}

// Inputs: the same kind of data as the native benchmark (unit quaternions, angles, vectors).
let seed = 42;
const uni = () => {
  seed = (seed * 1103515245 + 12345) % 2147483648;
  return (seed / 2147483648) * 2 - 1;
};
const qa = new Float64Array(4 * N);
const qb = new Float64Array(4 * N);
const angles = new Float64Array(3 * N);
const vs = new Float64Array(3 * N);
const ts = new Float64Array(N);
for (let i = 0; i < N; i++) {
  for (const q of [qa, qb]) {
    const w = uni(),
      x = uni(),
      y = uni(),
      z = uni();
    const n = Math.hypot(w, x, y, z);
    q.set([w / n, x / n, y / n, z / n], 4 * i);
  }
  angles.set([3 * uni(), 3 * uni(), 3 * uni()], 3 * i);
  vs.set([uni(), uni(), uni()], 3 * i);
  ts[i] = (uni() + 1) / 2;
}

const core = await loadRotationCore();
const mats = core.batch.matrixFromQuat(qa);
let sink = 0;

// Results go into preallocated arrays, as three.js's loop writes into its own.
const o4 = new Float64Array(4 * N),
  o9 = new Float64Array(9 * N),
  o3 = new Float64Array(3 * N);
const wasm = {
  quatMultiply: () => (sink += core.batch.quatMultiply(qa, qb, o4)[0]),
  matrixFromQuat: () => (sink += core.batch.matrixFromQuat(qa, o9)[0]),
  quatFromMatrix: () => (sink += core.batch.quatFromMatrix(mats, o4)[0]),
  matrixFromEuler: () => (sink += core.batch.matrixFromEuler('ZYX', 'intrinsic', angles, o9)[0]),
  slerp: () => (sink += core.batch.slerp(qa, qb, ts, o4)[0]),
  quatRotate: () => (sink += core.batch.quatRotate(qa, vs, o3)[0]),
};

// three.js, its own objects and methods, scratch objects reused (no allocation per item); data
// read from and written to the same flat arrays. three stores x, y, z, w.
const A = new Quaternion(),
  B = new Quaternion(),
  C = new Quaternion(),
  M = new Matrix4(),
  E = new Euler(),
  V = new Vector3();
const out = new Float64Array(16 * N);
const loadQ = (q, arr, i) => q.set(arr[4 * i + 1], arr[4 * i + 2], arr[4 * i + 3], arr[4 * i]);
const three = {
  quatMultiply: () => {
    for (let i = 0; i < N; i++) {
      C.multiplyQuaternions(loadQ(A, qa, i), loadQ(B, qb, i));
      out[4 * i] = C.w;
      out[4 * i + 1] = C.x;
      out[4 * i + 2] = C.y;
      out[4 * i + 3] = C.z;
    }
  },
  matrixFromQuat: () => {
    for (let i = 0; i < N; i++) {
      M.makeRotationFromQuaternion(loadQ(A, qa, i));
      out.set(M.elements, 16 * i);
    }
  },
  quatFromMatrix: () => {
    for (let i = 0; i < N; i++) {
      const m = mats.subarray(9 * i, 9 * i + 9);
      M.set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
      C.setFromRotationMatrix(M);
      out[4 * i] = C.w;
    }
  },
  matrixFromEuler: () => {
    for (let i = 0; i < N; i++) {
      // three's 'XYZ' Euler order is the matrix Rx Ry Rz; ZYX intrinsic is order 'ZYX'.
      E.set(angles[3 * i + 2], angles[3 * i + 1], angles[3 * i], 'ZYX');
      M.makeRotationFromEuler(E);
      out.set(M.elements, 16 * i);
    }
  },
  slerp: () => {
    for (let i = 0; i < N; i++) {
      C.slerpQuaternions(loadQ(A, qa, i), loadQ(B, qb, i), ts[i]);
      out[4 * i] = C.w;
    }
  },
  quatRotate: () => {
    for (let i = 0; i < N; i++) {
      V.set(vs[3 * i], vs[3 * i + 1], vs[3 * i + 2]).applyQuaternion(loadQ(A, qa, i));
      out[3 * i] = V.x;
      out[3 * i + 1] = V.y;
      out[3 * i + 2] = V.z;
    }
  },
};

const figures = (command, args) =>
  Object.fromEntries(
    execFileSync(command, args, { encoding: 'utf8' })
      .trim()
      .split('\n')
      .map((line) => JSON.parse(line))
      .map(({ name, nsPerOp }) => [name, nsPerOp]),
  );
const native = figures('build/native/rotcore_bench', [String(N), String(REPEATS)]);
// The same C++ compiled to wasm, run inside the module: the batches without the JS boundary's copies.
const inside = figures(process.execPath, ['build/wasm/rotcore_bench_wasm.cjs', String(N), String(REPEATS)]);

const rows = Object.keys(wasm).map((name) => {
  const w = bestNsPerOp(wasm[name]);
  const t = bestNsPerOp(three[name]);
  return { name, native: native[name], inside: inside[name], wasm: w, three: t };
});

const cpu = os.cpus()[0]?.model ?? 'unknown CPU';
console.log(
  `machine: ${cpu}, ${os.cpus().length} cores, node ${process.version}; n = ${N}, best of ${REPEATS}`,
);
const columns = [
  'batch',
  'native',
  'wasm inside',
  'wasm API',
  'three.js',
  'inside/native',
  'API/native',
  'three/API',
];
console.log(`ns per item | ${columns.join(' | ')}`);
for (const r of rows) {
  const cells = [r.native, r.inside, r.wasm, r.three].map((x) => x.toFixed(2));
  const ratios = [r.inside / r.native, r.wasm / r.native, r.three / r.wasm].map((x) => x.toFixed(2));
  console.log(`| ${[r.name, ...cells, ...ratios].join(' | ')} |`);
}
if (sink === 0.123456789) console.log(out[0]); // keeps the results alive
