// Hostile zips for the grader's tests, made here byte by byte (fflate's zipSync only makes honest ones): entries
// with lying sizes, encryption flags, unknown methods, symbolic links, duplicate names, damaged data, and a deflate
// bomb that inflates to gigabytes from a few megabytes.
import { deflateSync, strToU8 } from 'fflate';

/** CRC-32 (IEEE), written here independently of web/grader/zip-entries.js. */
export function crc32(bytes) {
  let c = 0xffffffff;
  for (const b of bytes) {
    c ^= b;
    for (let k = 0; k < 8; k++) c = c & 1 ? (c >>> 1) ^ 0xedb88320 : c >>> 1;
  }
  return (c ^ 0xffffffff) >>> 0;
}

/**
 * A raw deflate stream that inflates to `1 + 258·n` zero bytes in about n/4 bytes: one dynamic-Huffman block whose
 * codes are 1 bit for "repeat 258 bytes at distance 1" and 1 bit for the distance, so the body is all zero bits
 * (RFC 1951, 3.2.7).
 */
export function deflateBomb(n) {
  const bits = [];
  const num = (value, count) => {
    for (let i = 0; i < count; i++) bits.push((value >> i) & 1);
  };
  const code = (text) => {
    for (const ch of text) bits.push(ch === '1' ? 1 : 0);
  };
  num(1, 1); // BFINAL
  num(2, 2); // dynamic Huffman
  num(29, 5); // HLIT: 286 literal/length codes
  num(1, 5); // HDIST: 2 distance codes
  num(14, 4); // HCLEN: 18 code-length codes
  // code-length code lengths in RFC order 16,17,18,0,8,7,9,6,10,5,11,4,12,3,13,2,14,1: 18 → 1 bit, 2 and 1 → 2 bits
  for (const len of [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 2]) num(len, 3);
  // canonical code-length codes: 18 = "0", 1 = "10", 2 = "11"
  const repeatZeros = (count) => (code('0'), num(count - 11, 7));
  code('11'); // literal 0 has length 2
  repeatZeros(138);
  repeatZeros(117); // literals 1..255 unused
  code('11'); // end of block has length 2
  repeatZeros(28); // 257..284 unused
  code('10'); // 285 (length 258) has length 1
  code('10');
  code('10'); // both distance codes have length 1
  // literal/length codes: 285 = "0", 0 = "10", 256 = "11"; distance 0 (distance 1) = "0"
  code('10'); // the one literal zero
  const headerBits = bits.length;
  const total = headerBits + 2 * n + 2;
  const out = new Uint8Array(Math.ceil(total / 8));
  bits.forEach((b, i) => {
    if (b) out[i >> 3] |= 1 << (i & 7);
  });
  // n × ("0" "0"): zero bits, already there; then end of block "11"
  for (const i of [headerBits + 2 * n, headerBits + 2 * n + 1]) out[i >> 3] |= 1 << (i & 7);
  return out;
}

/**
 * A zip written entry by entry.
 * @param {{ name: string, data?: Uint8Array, content?: Uint8Array | string, method?: number, flags?: number,
 *   crc?: number, size?: number, originalSize?: number, unixMode?: number, damageLocal?: boolean }[]} entries
 *   content: deflated here (method 8) unless `data` (already compressed) is given; sizes and crc default to the
 *   truth and can be made to lie; originalSize above 4 GiB is written with a zip64 extra field
 */
export function rawZip(entries) {
  const parts = [];
  const central = [];
  let offset = 0;
  const u16 = (v) => [v & 0xff, (v >> 8) & 0xff];
  const u32 = (v) => [v & 0xff, (v >>> 8) & 0xff, (v >>> 16) & 0xff, (v >>> 24) & 0xff];
  const u64 = (v) => [...u32(v % 2 ** 32), ...u32(Math.floor(v / 2 ** 32))];
  for (const e of entries) {
    const raw = typeof e.content === 'string' ? strToU8(e.content) : e.content;
    const method = e.method ?? 8;
    const data = e.data ?? (raw ? (method === 8 ? deflateSync(raw) : raw) : new Uint8Array(0));
    const name = strToU8(e.name);
    const crc = e.crc ?? (raw ? crc32(raw) : 0);
    const size = e.size ?? data.length;
    const originalSize = e.originalSize ?? (raw ? raw.length : 0);
    const big = originalSize >= 0xffffffff;
    const extra = big ? [...u16(1), ...u16(8), ...u64(originalSize)] : [];
    const flags = (e.flags ?? 0) | 0x0800;
    const fields = [
      ...u16(20),
      ...u16(flags),
      ...u16(method),
      ...u16(0),
      ...u16(0x21),
      ...u32(crc),
      ...u32(size),
    ];
    const local = new Uint8Array([
      ...u32(e.damageLocal ? 0x12345678 : 0x04034b50),
      ...fields,
      ...u32(big ? 0xffffffff : originalSize),
      ...u16(name.length),
      ...u16(extra.length),
      ...name,
      ...extra,
    ]);
    parts.push(local, data);
    const madeBy = e.unixMode !== undefined ? (3 << 8) | 20 : 20;
    const attrs = e.unixMode !== undefined ? e.unixMode * 0x10000 : 0;
    central.push(
      new Uint8Array([
        ...u32(0x02014b50),
        ...u16(madeBy),
        ...fields,
        ...u32(big ? 0xffffffff : originalSize),
        ...u16(name.length),
        ...u16(extra.length),
        ...u16(0),
        ...u16(0),
        ...u16(0),
        ...u32(attrs),
        ...u32(offset),
        ...name,
        ...extra,
      ]),
    );
    offset += local.length + data.length;
  }
  const cdSize = central.reduce((s, c) => s + c.length, 0);
  const end = new Uint8Array([
    ...u32(0x06054b50),
    ...u16(0),
    ...u16(0),
    ...u16(entries.length),
    ...u16(entries.length),
    ...u32(cdSize),
    ...u32(offset),
    ...u16(0),
  ]);
  const all = [...parts, ...central, end];
  const out = new Uint8Array(all.reduce((s, p) => s + p.length, 0));
  let at = 0;
  for (const p of all) (out.set(p, at), (at += p.length));
  return out;
}
