import { conventionFromId, conventionId } from './euler-conventions.js';

/**
 * The converter's state in the page's address, so that a link reproduces the exact rotation and conventions:
 * `converter.html?q=w,x,y,z&order=wxyz&matrix=row&unit=deg&euler=ZYX-i`. The quaternion is written with the
 * shortest decimal that reads back as the same double (JavaScript's own number-to-text), so the link is exact.
 * Anything missing or unreadable falls back to its default, and `problems` names it (the page says so, once).
 */

/**
 * @typedef {{ q: number[], order: 'wxyz'|'xyzw', matrix: 'row'|'column', unit: 'deg'|'rad',
 *   euler: { seq: string, kind: 'intrinsic'|'extrinsic' } }} ConverterState
 */

/** @type {ConverterState} */
export const DEFAULT_STATE = Object.freeze({
  q: [1, 0, 0, 0],
  order: 'wxyz',
  matrix: 'row',
  unit: 'deg',
  euler: Object.freeze({ seq: 'ZYX', kind: 'intrinsic' }),
});

/**
 * @param {ConverterState} state
 * @returns {string} the query string, with its `?`
 */
export function encodeState(state) {
  const params = new URLSearchParams();
  params.set('q', state.q.map((v) => String(v)).join(','));
  params.set('order', state.order);
  params.set('matrix', state.matrix);
  params.set('unit', state.unit);
  params.set('euler', conventionId(state.euler.seq, state.euler.kind));
  // commas need no escaping in a query: keep the link readable
  return `?${params.toString().replace(/%2C/g, ',')}`;
}

/**
 * @param {string} search a query string (with or without its `?`)
 * @returns {{ state: ConverterState, problems: string[] }}
 */
export function decodeState(search) {
  const params = new URLSearchParams(search);
  const problems = [];
  const state = { ...DEFAULT_STATE, q: [...DEFAULT_STATE.q], euler: { ...DEFAULT_STATE.euler } };
  const choice = (name, allowed) => {
    if (!params.has(name)) return;
    const value = params.get(name);
    if (allowed.includes(value)) state[name] = value;
    else problems.push(name);
  };
  choice('order', ['wxyz', 'xyzw']);
  choice('matrix', ['row', 'column']);
  choice('unit', ['deg', 'rad']);
  if (params.has('euler')) {
    const convention = conventionFromId(params.get('euler'));
    if (convention) state.euler = { seq: convention.seq, kind: convention.kind };
    else problems.push('euler');
  }
  if (params.has('q')) {
    const parts = params.get('q').split(',');
    const numbers = parts.map((p) => (/^\s*-?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?\s*$/i.test(p) ? Number(p) : NaN));
    const norm = Math.hypot(...numbers);
    // a link is data from anywhere: only four finite numbers of a unit quaternion (within 1e-9) are taken
    if (numbers.length === 4 && numbers.every(Number.isFinite) && Math.abs(norm - 1) < 1e-9)
      state.q = numbers;
    else problems.push('q');
  }
  return { state, problems };
}
