/**
 * Reading a zip someone handed in (an LMS's "download all submissions", or a zip a student made), so that no entry
 * can hurt the others or the machine:
 * - the central directory is read first, and every size check is made on what it declares, BEFORE anything is
 *   inflated: a per-entry cap (a submission is at most MAX_BYTES; a nested zip at most NESTED_ZIP_BYTES), a cap on
 *   the whole input (TOTAL_BYTES, shared with the zips nested inside, which count against it), a cap on the entry
 *   count;
 * - then each entry is inflated by fflate's streaming Inflate, fed a slice at a time, with a running count: an entry
 *   whose declared size lies is stopped as soon as it passes its cap, so a 10 GB bomb costs a few milliseconds and
 *   a few megabytes;
 * - an encrypted entry, an unknown compression method, a damaged header, a CRC or size that does not match, a
 *   symbolic link, an absolute or `..` path, a name given twice: each rejects that entry only, with its reason.
 * Only the headers are read here (the format's fixed little-endian fields, PKWARE APPNOTE 4.3.7 and 4.3.12); the
 * inflating is fflate's. Pure (bytes in, entries out), so the command line and a page alike can use it.
 */
import { Inflate } from 'fflate';
import { reason } from './messages.js';
import { MAX_BYTES } from './safe-json.js';

export const LIMITS = Object.freeze({
  /** a submission file, inflated */
  entryBytes: MAX_BYTES,
  /** a zip inside the zip, inflated (800 submissions of 20 kB) */
  nestedZipBytes: 16 * 1024 * 1024,
  /** everything inflated from one input, nested zips included */
  totalBytes: 160 * 1024 * 1024,
  /** entries in one zip's directory (a class of 2,000 with a folder and a file each fits) */
  entries: 20000,
  /** zips inside zips */
  depth: 3,
});

// Compressed bytes fed to the inflater at a time: at most ~1 MB out per slice past the cap. fflate inflates a
// bomb's distance-1 copies at about 30 MB/s, so the cap, not the bomb's size, sets the time: 5 MB, under 0.2 s.
const SLICE = 1024;
const SIG_EOCD = 0x06054b50;
const SIG_ZIP64_LOCATOR = 0x07064b50;
const SIG_ZIP64_EOCD = 0x06064b50;
const SIG_CENTRAL = 0x02014b50;
const SIG_LOCAL = 0x04034b50;
const FLAG_ENCRYPTED = 0x0001;
const FLAG_STRONG_ENCRYPTION = 0x0040;
const FLAG_UTF8 = 0x0800;
const HOST_UNIX = 3;
const S_IFMT = 0o170000;
const S_IFLNK = 0o120000;
const MAX32 = 0xffffffff;

class Damaged extends Error {}

function reader(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const need = (at, n) => {
    if (at < 0 || at + n > bytes.length)
      throw new Damaged(`a header runs past the end of the file (offset ${at})`);
  };
  return {
    u16: (at) => (need(at, 2), view.getUint16(at, true)),
    u32: (at) => (need(at, 4), view.getUint32(at, true)),
    u64: (at) => (need(at, 8), view.getUint32(at, true) + view.getUint32(at + 4, true) * 2 ** 32),
    bytes: (at, n) => (need(at, n), bytes.subarray(at, at + n)),
  };
}

/** The end-of-central-directory record: where the directory is and how many entries it declares. */
function directoryOf(bytes, r) {
  const last = bytes.length - 22;
  let eocd = -1;
  for (let at = last; at >= 0 && at >= last - 0xffff; at--)
    if (bytes[at] === 0x50 && bytes[at + 1] === 0x4b && r.u32(at) === SIG_EOCD) {
      eocd = at;
      break;
    }
  if (eocd < 0) throw new Damaged('no end of central directory: not a zip, or cut short');
  let count = r.u16(eocd + 10);
  let offset = r.u32(eocd + 16);
  if ((count === 0xffff || offset === MAX32) && eocd >= 20 && r.u32(eocd - 20) === SIG_ZIP64_LOCATOR) {
    const at = r.u64(eocd - 12);
    if (r.u32(at) !== SIG_ZIP64_EOCD) throw new Damaged('zip64 end of central directory not found');
    count = r.u64(at + 32);
    offset = r.u64(at + 48);
  }
  return { count, offset };
}

/** The zip64 extra field (id 1) holds the sizes and offset that did not fit in 32 bits, in this order. */
function zip64Sizes(r, at, length, entry) {
  for (let p = at; p + 4 <= at + length; p += 4 + r.u16(p + 2)) {
    if (r.u16(p) !== 1) continue;
    let q = p + 4;
    if (entry.originalSize === MAX32) ((entry.originalSize = r.u64(q)), (q += 8));
    if (entry.size === MAX32) ((entry.size = r.u64(q)), (q += 8));
    if (entry.offset === MAX32) entry.offset = r.u64(q);
  }
}

/**
 * Every entry the central directory declares, read without inflating anything.
 * @returns {{ name: string, flags: number, method: number, crc: number, size: number, originalSize: number,
 *   offset: number, symlink: boolean, directory: boolean }[]}
 */
function centralDirectory(bytes, r, count) {
  const { offset } = directoryOf(bytes, r);
  const entries = [];
  let p = offset;
  for (let i = 0; i < count; i++) {
    if (r.u32(p) !== SIG_CENTRAL) throw new Damaged(`central directory entry ${i + 1} is damaged`);
    const madeBy = r.u16(p + 4);
    const flags = r.u16(p + 8);
    const nameLength = r.u16(p + 28);
    const extraLength = r.u16(p + 30);
    const commentLength = r.u16(p + 32);
    const mode = (r.u32(p + 38) >>> 16) & S_IFMT;
    const raw = r.bytes(p + 46, nameLength);
    const entry = {
      // Moodle, Windows and macOS write UTF-8 names; a legacy name is read as UTF-8 too, its odd bytes replaced.
      name: new TextDecoder('utf-8', { fatal: false }).decode(raw),
      utf8: (flags & FLAG_UTF8) !== 0,
      flags,
      method: r.u16(p + 10),
      crc: r.u32(p + 16),
      size: r.u32(p + 20),
      originalSize: r.u32(p + 24),
      offset: r.u32(p + 42),
      symlink: madeBy >> 8 === HOST_UNIX && mode === S_IFLNK,
    };
    zip64Sizes(r, p + 46 + nameLength, extraLength, entry);
    entry.directory = entry.name.endsWith('/') || entry.name.endsWith('\\');
    entries.push(entry);
    p += 46 + nameLength + extraLength + commentLength;
  }
  return entries;
}

let crcTable = null;
function crc32(bytes) {
  if (!crcTable) {
    crcTable = new Int32Array(256);
    for (let n = 0; n < 256; n++) {
      let c = n;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      crcTable[n] = c;
    }
  }
  let c = -1;
  for (let i = 0; i < bytes.length; i++) c = crcTable[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return (c ^ -1) >>> 0;
}

/** The entry's compressed bytes, found through its local header. */
function compressedData(r, entry) {
  if (r.u32(entry.offset) !== SIG_LOCAL) throw new Damaged('its local header is missing');
  const start = entry.offset + 30 + r.u16(entry.offset + 26) + r.u16(entry.offset + 28);
  return r.bytes(start, entry.size);
}

/**
 * Raw deflate with a running cap, by fflate's streaming Inflate fed a slice at a time (works in the browser and in
 * node). The command line passes node's zlib instead (bin/collect-inputs.js), which stops natively and ~50 times
 * faster on a bomb's distance-1 copies.
 * @param {Uint8Array} data @param {number} cap
 * @returns {{ content: Uint8Array } | { over: true, spent: number }} throws on damaged data
 */
export function inflateRawCapped(data, cap) {
  const chunks = [];
  let produced = 0;
  let over = false;
  const inflater = new Inflate((chunk) => {
    produced += chunk.length;
    if (produced > cap) over = true;
    else chunks.push(chunk);
  });
  for (let at = 0; at < data.length && !over; at += SLICE)
    inflater.push(data.subarray(at, at + SLICE), at + SLICE >= data.length);
  if (data.length === 0) inflater.push(new Uint8Array(0), true);
  if (over) return { over: true, spent: produced };
  const content = new Uint8Array(produced);
  let at = 0;
  for (const chunk of chunks) (content.set(chunk, at), (at += chunk.length));
  return { content };
}

/**
 * Inflates one entry with a running cap and checks its size and CRC.
 * @returns {{ ok: true, content: Uint8Array, spent: number } | { ok: false, reason: object, spent: number }} spent:
 *   the bytes inflated, counted against the budget whether the entry is kept or not (so many lying entries cannot
 *   each cost a cap's worth of work for free)
 */
function inflateEntry(r, entry, cap, inflateRaw) {
  const damaged = (detail, spent = 0) => ({ ok: false, reason: reason('zip.damaged', { detail }), spent });
  let data;
  try {
    data = compressedData(r, entry);
  } catch (error) {
    return damaged(error.message);
  }
  let content;
  if (entry.method === 0) {
    if (data.length > cap)
      return { ok: false, reason: reason('zip.inflates-past', { limit: cap }), spent: 0 };
    content = data;
  } else {
    let out;
    try {
      out = inflateRaw(data, cap);
    } catch (error) {
      return damaged(error.message);
    }
    if (out.over) return { ok: false, reason: reason('zip.inflates-past', { limit: cap }), spent: out.spent };
    content = out.content;
  }
  const spent = content.length;
  if (content.length !== entry.originalSize)
    return {
      ok: false,
      reason: reason('zip.size-mismatch', { actual: content.length, declared: entry.originalSize }),
      spent,
    };
  if (crc32(content) !== entry.crc) return damaged('CRC-32 does not match', spent);
  return { ok: true, content, spent };
}

const isUnsafe = (name) =>
  name.startsWith('/') || /^[a-zA-Z]:/.test(name) || name.split(/[\\/]/).includes('..');
const baseName = (name) => name.split(/[\\/]/).pop() ?? name;
/** Hidden and system files the OS adds (.DS_Store, ._x, __MACOSX/, Thumbs.db, desktop.ini): not handed in. */
export const isHidden = (path) =>
  path.split(/[\\/]/).some((part) => part.startsWith('.') && part !== '.' && part !== '..') ||
  /(^|[\\/])__MACOSX([\\/]|$)/i.test(path) ||
  /^(thumbs\.db|desktop\.ini)$/i.test(baseName(path));

/**
 * What one entry may inflate to, by its name: only submissions and zips are read at all.
 * @returns {number|null} null: not read
 */
function capFor(name, limits) {
  const lower = name.toLowerCase();
  if (lower.endsWith('.zip')) return limits.nestedZipBytes;
  if (lower.endsWith('.json')) return limits.entryBytes;
  return null;
}

/**
 * Reads a zip's entries, within a budget shared with the zips nested in it.
 * @param {Uint8Array} bytes
 * @param {{ budget?: { left: number }, limits?: typeof LIMITS, inflateRaw?: typeof inflateRawCapped }} [options]
 *   budget: bytes left to inflate for the whole input (decreased by what this zip inflates); inflateRaw: the
 *   capped inflater (default: fflate's)
 * @returns {{ ok: false, reason: object } | { ok: true, entries: ({ name: string, content: Uint8Array } |
 *   { name: string, reason: object })[] }} entries: directories left out; every other entry, read or refused
 */
export function readZip(bytes, { budget, limits = LIMITS, inflateRaw = inflateRawCapped } = {}) {
  const left = budget ?? { left: limits.totalBytes };
  const r = reader(bytes);
  let directory;
  try {
    const { count } = directoryOf(bytes, r);
    if (count > limits.entries)
      return { ok: false, reason: reason('zip.too-many-entries', { count, limit: limits.entries }) };
    directory = centralDirectory(bytes, r, count);
  } catch (error) {
    if (error instanceof Damaged)
      return { ok: false, reason: reason('zip.unreadable', { detail: error.message }) };
    throw error;
  }
  const files = directory.filter((e) => !e.directory);
  const seen = new Map();
  for (const e of files) seen.set(e.name, (seen.get(e.name) ?? 0) + 1);

  const entries = files.map((entry) => {
    const { name } = entry;
    const refuse = (code, params) => ({ name, reason: reason(code, params) });
    if (isUnsafe(name)) return refuse('zip.unsafe-path');
    if (seen.get(name) > 1) return refuse('zip.duplicate', { count: seen.get(name) });
    if (entry.symlink) return refuse('zip.symlink');
    if (isHidden(name)) return refuse('input.hidden');
    const cap = capFor(name, limits);
    if (cap === null) return refuse('input.not-json');
    if (entry.flags & (FLAG_ENCRYPTED | FLAG_STRONG_ENCRYPTION) || entry.method === 99)
      return refuse('zip.encrypted');
    if (entry.method !== 0 && entry.method !== 8)
      return refuse('zip.unsupported-method', { method: entry.method });
    // The declared sizes, before anything is inflated.
    if (entry.originalSize > cap)
      return refuse('zip.entry-too-large', { size: entry.originalSize, limit: cap });
    if (entry.originalSize > left.left) return refuse('zip.total-too-large', { limit: limits.totalBytes });
    // Deflate cannot expand more than 1032 times: a larger declared ratio is a forged header.
    if (entry.method === 8 && entry.originalSize > entry.size * 1032 + 1024)
      return refuse('zip.damaged', { detail: 'declared sizes impossible for deflate' });
    const read = inflateEntry(r, entry, Math.min(cap, left.left), inflateRaw);
    left.left = Math.max(0, left.left - read.spent);
    if (!read.ok) return { name, reason: read.reason };
    return { name, content: read.content };
  });
  return { ok: true, entries };
}
