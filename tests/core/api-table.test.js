import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import createRotationCore from '../../web/core/gen/rotcore.mjs';
import { BATCH_API, BATCH_SAMPLERS, CORE_FUNCTIONS, TYPE_FIELDS } from '../../web/core/core-api-table.js';
import {
  EULER_SEQUENCES,
  PROPER_EULER_SEQUENCES,
  TAIT_BRYAN_SEQUENCES,
} from '../../web/core/rotation-core.js';
import { staleFiles } from '../../scripts/generate-core-api.js';
import { core as loadCore } from './load.js';
import { SEQUENCES } from './reference.js';

// The one table of the core's API (web/core/core-api-table.js) against what is built from it by hand (the
// bindings) and what is generated from it (the .d.ts, the docs), so that none can drift.

/** What emscripten and embind put on the module besides the bound functions. */
const RUNTIME = new Set(['InternalError', 'BindingError', 'UnboundTypeError', 'count_emval_handles']);
RUNTIME.add('get_first_emval').add('run');
/** The exercise engine's bindings: not the core's API (they move to their own module). */
const NOT_CORE = /^exercise/;

let module;
let core;
beforeAll(async () => {
  module = await createRotationCore({
    wasmBinary: readFileSync(new URL('../../web/core/gen/rotcore.wasm', import.meta.url)),
  });
  core = await loadCore();
});

describe('the table and the bindings', () => {
  it('binds every function of the table, and nothing the table does not list', () => {
    const bound = Object.keys(module).filter(
      (k) => typeof module[k] === 'function' && !k.startsWith('_') && !RUNTIME.has(k) && !NOT_CORE.test(k),
    );
    const listed = [
      'version',
      ...CORE_FUNCTIONS.map((f) => (f.custom ? `batch_${f.name}` : f.name)),
      ...BATCH_API.map((b) => `batch_${b.name}`),
      ...BATCH_SAMPLERS.map((b) => `batch_${b.name}`),
    ];
    expect([...bound].sort()).toEqual([...listed].sort());
  });

  it('gives the facade every function of the table, and the batch every batch entry', () => {
    const own = Object.keys(core).filter((k) => !['version', 'batch', 'skinning', 'exercises'].includes(k));
    expect(own.sort()).toEqual(CORE_FUNCTIONS.map((f) => f.name).sort());
    expect(Object.keys(core.batch).sort()).toEqual(
      [...BATCH_API, ...BATCH_SAMPLERS]
        .map((b) => b.name)
        .concat('workspace')
        .sort(),
    );
  });

  it('writes rotation-core.d.ts and the reference of docs/core-api.md as the table gives them', () => {
    expect(staleFiles().map(([path]) => path)).toEqual([]);
  });
});

describe('the Euler sequences, defined once in the core', () => {
  it('EULER_SEQUENCES is the core’s list, in the core’s order, proper Euler first', () => {
    expect(core.eulerSequences()).toEqual([...EULER_SEQUENCES]);
    expect([...EULER_SEQUENCES].sort()).toEqual([...SEQUENCES].sort());
    expect([...PROPER_EULER_SEQUENCES]).toEqual(EULER_SEQUENCES.filter((s) => s[0] === s[2]));
    expect([...TAIT_BRYAN_SEQUENCES]).toEqual(EULER_SEQUENCES.filter((s) => new Set(s).size === 3));
    for (const list of [EULER_SEQUENCES, PROPER_EULER_SEQUENCES, TAIT_BRYAN_SEQUENCES])
      expect(Object.isFrozen(list)).toBe(true);
  });
});

// One valid argument per kind, enough for every function to answer (a rotation, a unit quaternion…).
const c = Math.cos(0.3),
  s = Math.sin(0.3);
const SAMPLE = {
  v3: [0.6, 0, 0.8],
  q: [0.5, 0.5, 0.5, 0.5],
  m: [c, -s, 0, s, c, 0, 0, 0, 1],
  rad: 0.25,
  num: 0.5,
  int: 2,
  str: 'x',
  bool: false,
  seq: 'ZYZ',
  kind: 'intrinsic',
  method: 'slerp',
  unit: 'degrees',
  dq: { real: [0.5, 0.5, 0.5, 0.5], dual: [0, 0, 0, 0] },
  'dq[]': [{ real: [1, 0, 0, 0], dual: [0, 0, 0, 0] }],
  'num[]': [1],
  'q[]': [
    [1, 0, 0, 0],
    [0.5, 0.5, 0.5, 0.5],
  ],
  pathMethod: 'slerp',
  pathOptions: {},
  keyframeMethod: 'squad',
  m4: [0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1],
  dn: [2, 1],
  motion: { q: [0.5, 0.5, 0.5, 0.5], t: [1, 2, 3] },
  'motion[]': [{ q: [1, 0, 0, 0], t: [1, 2, 3] }],
  screw: { angle: 0.5, slide: 1, direction: [0, 0, 1], point: [1, 0, 0] },
  dualFunction: 'sqrt',
  rigidPathMethod: 'sclerp',
};

/** Whether `value` has the TypeScript type `type` as the table writes it. */
function hasType(value, type) {
  const tuple = { Vec3: 3, Quat: 4, Mat3: 9 }[type];
  if (tuple)
    return Array.isArray(value) && value.length === tuple && value.every((x) => typeof x === 'number');
  if (type === 'number' || type === 'boolean' || type === 'string') return typeof value === type;
  if (type === 'number[]') return Array.isArray(value) && value.every((x) => typeof x === 'number');
  if (type === 'Float64Array') return value instanceof Float64Array;
  if (type === 'Quat[]') return Array.isArray(value) && value.every((x) => hasType(x, 'Quat'));
  if (type === 'EulerSequence') return EULER_SEQUENCES.includes(value);
  if (type.endsWith('[]')) return Array.isArray(value) && value.every((x) => hasType(x, type.slice(0, -2)));
  if (type === 'EulerKind') return value === 'intrinsic' || value === 'extrinsic';
  if (type.includes("'")) return type.split(' | ').includes(JSON.stringify(value).replaceAll('"', "'"));
  const fields = TYPE_FIELDS[type];
  if (!fields) throw new Error(`the test does not know the type ${type}`);
  return (
    value !== null &&
    typeof value === 'object' &&
    JSON.stringify(Object.keys(value).sort()) === JSON.stringify(Object.keys(fields).sort()) &&
    Object.entries(fields).every(([field, fieldType]) => hasType(value[field], fieldType))
  );
}

describe('every function returns what the table declares', () => {
  // The samples of a function the shared ones cannot serve: the textbook SLERP refuses q1 = q0 (0/0).
  const OWN_SAMPLES = { slerpNaive: [[1, 0, 0, 0], SAMPLE.q, 0.5] };
  it.each(CORE_FUNCTIONS.map((f) => [f.name, f]))('%s', (name, fn) => {
    const result = core[name](...(OWN_SAMPLES[name] ?? fn.args.map(([, kind]) => SAMPLE[kind])));
    expect(hasType(result, fn.returns), `${name} returned ${JSON.stringify(result)}`).toBe(true);
  });

  it('knows a wrong shape when it sees one (the check above can fail)', () => {
    expect(hasType([1, 2], 'Vec3')).toBe(false);
    expect(hasType({ axis: [1, 0, 0] }, 'AxisAngle')).toBe(false);
    expect(hasType({ angles: [0, 0, 0], relation: 'product', error: 0 }, 'LockFamilyMember')).toBe(false);
    expect(hasType('ABC', 'EulerSequence')).toBe(false);
  });
});

describe('the facade checks arguments against the table', () => {
  it('applies the defaults of the table, and says which argument is missing or wrong', () => {
    expect(core.rotationDefect([1, 0, 0, 0, 1, 0, 0, 0, 1]).isRotation).toBe(true);
    expect(core.slerp([1, 0, 0, 0], [0, 1, 0, 0], 0.5)).toEqual(
      core.slerp([1, 0, 0, 0], [0, 1, 0, 0], 0.5, false),
    );
    expect(() => core.eulerStepAxis('ZYZ', 'intrinsic', [0, 0, 0])).toThrow(
      'eulerStepAxis: missing argument index',
    );
    expect(() => core.eulerStepAxis('ZYZ', 'intrinsic', [0, 0, 0], 0.5)).toThrow(
      'eulerStepAxis: index must be an integer, got number 0.5',
    );
    expect(() => core.quatShortestArc([1, 0, 0], [0, 1], [0, 0, 1])).toThrow(
      'quatShortestArc: b must be a vector [x, y, z], got an array of 2',
    );
    expect(() => core.eulerPartialProduct(3, 'intrinsic', [0, 0, 0], 1)).toThrow(
      'eulerPartialProduct: seq must be a string',
    );
    expect(() => core.batch.matrixFromEuler('ZYZ', 7, new Float64Array(3))).toThrow(
      'batch.matrixFromEuler: kind must be a string',
    );
  });
});
