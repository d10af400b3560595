// The core's benchmark: batches of quaternion products, quaternion→matrix, matrix→quaternion,
// Euler→matrix, SLERP and vector rotation, natively (wasm/bench), through the WebAssembly batch API
// in node (copying, and in place through a workspace, checked and unchecked) and with three.js's own
// maths in JS, in one run, on two workloads: 10⁶ items once (out of cache) and 4096 items over and
// over (in cache, what a frame does). Then what the facade allocates per call on a drag's path.
// Prints ns per item and the ratios; the figures go into docs/benchmarks.md by hand, with the machine.
import { execFileSync } from 'node:child_process';
import os from 'node:os';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import { loadRotationCore } from '../web/core/rotation-core.js';

const BIG = Number(process.argv[2] ?? 1_000_000);
const REPEATS = Number(process.argv[3] ?? 5);
const SMALL = 4096;
// Both workloads time about 10⁶ items per repetition.
const WORKLOADS = [
  { label: `n = ${BIG}, once (out of cache)`, n: BIG, passes: 1 },
  {
    label: `n = ${SMALL}, ${Math.round(BIG / SMALL)} passes (in cache)`,
    n: SMALL,
    passes: Math.round(BIG / SMALL),
  },
];

let sink = 0;
const core = await loadRotationCore();

// CPU time of this process in ns, as the native benchmark measures its own: on a machine shared
// with other work, time spent waiting for the processor is not charged to the batch.
const cpuNs = () => {
  const { user, system } = process.cpuUsage();
  return (user + system) * 1000;
};

function bestOf(n, passes, work) {
  let best = Infinity;
  for (let r = 0; r < REPEATS; r++) {
    const t0 = cpuNs();
    for (let p = 0; p < passes; p++) work();
    const t1 = cpuNs();
    best = Math.min(best, (t1 - t0) / (n * passes));
  }
  return best;
}

async function measure(N, passes) {
  const bestNsPerOp = (work) => bestOf(N, passes, work);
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

  const mats = core.batch.matrixFromQuat(qa);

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
  // The same data already in the module's memory, in a workspace: no copy either way.
  const wsInputs = {
    quatMultiply: [qa, qb],
    matrixFromQuat: [qa],
    quatFromMatrix: [mats],
    matrixFromEuler: [angles],
    slerp: [qa, qb, ts],
    quatRotate: [qa, vs],
  };
  const workspaceOf = (name) => {
    const ws = core.batch.workspace(name, N, ...(name === 'matrixFromEuler' ? ['ZYX', 'intrinsic'] : []));
    Object.values(ws.inputs).forEach((view, k) => view.set(wsInputs[name][k]));
    return ws;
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

  const rows = [];
  for (const name of Object.keys(wasm)) {
    const ws = workspaceOf(name);
    rows.push({
      name,
      copy: bestNsPerOp(wasm[name]),
      checked: bestNsPerOp(() => (sink += ws.run()[0])),
      unchecked: bestNsPerOp(() => (sink += ws.runUnchecked()[0])),
      three: bestNsPerOp(three[name]),
    });
    ws.free();
  }
  if (sink === 0.123456789) console.log(out[0]); // keeps the results alive
  return rows;
}

const figures = (command, args) =>
  Object.fromEntries(
    execFileSync(command, args, { encoding: 'utf8' })
      .trim()
      .split('\n')
      .map((line) => JSON.parse(line))
      .map(({ name, nsPerOp }) => [name, nsPerOp]),
  );
const libm = [];
function mathFigures(n, passes) {
  const a = new Float64Array(3 * n).map((_, i) => Math.sin(i) * 3);
  const v = new Float64Array(3 * n).map((_, i) => Math.cos(i));
  return {
    'libm sin+cos': bestOf(n, passes, () => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += Math.sin(a[3 * i]) + Math.cos(a[3 * i + 1]);
      sink += acc;
    }),
    'libm atan2': bestOf(n, passes, () => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += Math.atan2(v[3 * i], v[3 * i + 1]);
      sink += acc;
    }),
  };
}

const cpu = os.cpus()[0]?.model ?? 'unknown CPU';
console.log(`machine: ${cpu}, ${os.cpus().length} cores, node ${process.version}; best of ${REPEATS}`);
const columns = [
  'batch',
  'native',
  'native unchecked',
  'wasm inside',
  'inside unchecked',
  'API copying',
  'workspace',
  'workspace unchecked',
  'three.js',
  'workspace/native',
  'unchecked/native unchecked',
  'three/workspace',
  'three/unchecked',
];
for (const { label, n, passes } of WORKLOADS) {
  const args = [String(n), String(REPEATS), String(passes)];
  const native = figures('build/native/rotcore_bench', args);
  // The same C++ compiled to wasm, run inside the module: the batches without the JS boundary.
  const inside = figures(process.execPath, ['build/wasm/rotcore_bench_wasm.cjs', ...args]);
  const rows = await measure(n, passes);
  libm.push({ label, native, inside, js: mathFigures(n, passes) });
  console.log(`\n${label}, ns per item`);
  console.log(`| ${columns.join(' | ')} |`);
  for (const r of rows) {
    const nat = native[r.name],
      natU = native[`${r.name}/unchecked`];
    const cells = [
      nat,
      natU,
      inside[r.name],
      inside[`${r.name}/unchecked`],
      r.copy,
      r.checked,
      r.unchecked,
      r.three,
    ];
    const ratios = [r.checked / nat, r.unchecked / natU, r.three / r.checked, r.three / r.unchecked];
    console.log(
      `| ${[r.name, ...cells.map((x) => x.toFixed(2)), ...ratios.map((x) => x.toFixed(2))].join(' | ')} |`,
    );
  }
}

// The C library's sin, cos and atan2 (glibc natively, musl compiled into the wasm module) beside
// JS's Math: the floor under the SLERP and Euler batches.
console.log('\nlibm alone, ns per item | native | wasm inside | JS Math');
for (const { label, native, inside, js } of libm)
  for (const name of ['libm sin+cos', 'libm atan2'])
    console.log(
      `| ${name} (${label}) | ${[native[name], inside[name], js[name]].map((x) => x.toFixed(2)).join(' | ')} |`,
    );

// What one call allocates on the JS heap, on a drag's path (one item per call, as per pointer event):
// heap growth over chunks of 1000 calls. A chunk with a collection in it shrinks the heap, so only
// the chunks that grew count, and the median of those is the steady rate (0: nothing per call).
function bytesPerCall(call) {
  for (let i = 0; i < 20000; i++) call(); // warmed up and optimized first
  const grew = [];
  for (let chunk = 0; chunk < 61; chunk++) {
    const h0 = process.memoryUsage().heapUsed;
    for (let i = 0; i < 1000; i++) call();
    const delta = (process.memoryUsage().heapUsed - h0) / 1000;
    if (delta >= 0) grew.push(delta);
  }
  grew.sort((x, y) => x - y);
  return grew[grew.length >> 1] ?? NaN;
}
const one = {
  q: new Float64Array([1, 0, 0, 0]),
  r: new Float64Array([0, 0.6, 0.8, 0]),
  e: new Float64Array([0.1, 0.2, 0.3]),
};
const into4 = new Float64Array(4),
  into9 = new Float64Array(9);
const wsMul = core.batch.workspace('quatMultiply', 1);
const wsEuler = core.batch.workspace('matrixFromEuler', 1, 'ZYX', 'intrinsic');
wsMul.inputs.a.set(one.q);
wsMul.inputs.b.set(one.r);
wsEuler.inputs.angles.set(one.e);
const euler = [0.1, 0.2, 0.3];
const allocation = {
  'batch.quatMultiply(a, b, out)': () => core.batch.quatMultiply(one.q, one.r, into4),
  'batch.matrixFromEuler(seq, kind, angles, out)': () =>
    core.batch.matrixFromEuler('ZYX', 'intrinsic', one.e, into9),
  'workspace quatMultiply run()': () => wsMul.run(),
  'workspace matrixFromEuler runUnchecked()': () => wsEuler.runUnchecked(),
  'single call matrixFromEuler(seq, kind, [3])': () => core.matrixFromEuler('ZYX', 'intrinsic', euler),
  'single call quatMultiply([4], [4])': () => core.quatMultiply([1, 0, 0, 0], [0, 0.6, 0.8, 0]),
};
console.log('\nJS heap allocated per call (bytes; median over the chunks of 1000 calls with no collection)');
for (const [name, call] of Object.entries(allocation))
  console.log(`| ${name} | ${bytesPerCall(call).toFixed(0)} |`);
