/**
 * Reading a file someone handed in, defensively: a size limit, JSON that must parse, no deeper than a
 * limit, and no `__proto__` / `constructor` / `prototype` keys (harmless to JSON.parse itself, but a
 * trap for any code that later merges or indexes with them). Each failure is a reason (web/grader/messages.js), not a
 * throw.
 */
import { reason } from './messages.js';

export const MAX_BYTES = 5 * 1024 * 1024;
export const MAX_DEPTH = 32;
const FORBIDDEN_KEYS = new Set(['__proto__', 'constructor', 'prototype']);

/**
 * @param {string | Uint8Array} input the file's text or bytes
 * @returns {{ ok: true, value: unknown } | { ok: false, reason: { code: string, params: object } }}
 */
export function parseSafeJson(input) {
  const size = typeof input === 'string' ? new TextEncoder().encode(input).length : input.length;
  if (size > MAX_BYTES) return { ok: false, reason: reason('json.too-large', { size, limit: MAX_BYTES }) };
  const text = typeof input === 'string' ? input : new TextDecoder('utf-8', { fatal: false }).decode(input);
  if (text.trim() === '') return { ok: false, reason: reason('json.empty') };
  let value;
  try {
    value = JSON.parse(text.replace(/^\uFEFF/, ''));
  } catch (error) {
    return { ok: false, reason: reason('json.invalid', { detail: error.message }) };
  }
  const problem = inspect(value, 0);
  return problem ? { ok: false, reason: problem } : { ok: true, value };
}

function inspect(value, depth) {
  if (depth > MAX_DEPTH) return reason('json.too-deep', { limit: MAX_DEPTH });
  if (Array.isArray(value)) {
    for (const item of value) {
      const p = inspect(item, depth + 1);
      if (p) return p;
    }
  } else if (value !== null && typeof value === 'object') {
    for (const key of Object.keys(value)) {
      if (FORBIDDEN_KEYS.has(key)) return reason('json.forbidden-key', { key });
      const p = inspect(value[key], depth + 1);
      if (p) return p;
    }
  }
  return null;
}
