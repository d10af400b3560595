// Hostile zips never hurt the other files (issue 21, §4): sizes are checked on what the headers declare before
// anything is inflated, inflating runs with a cap, nested zips count against the total, and an encrypted, unknown,
// damaged, linked, hidden or doubled entry is refused alone, with its reason.
import { inflateSync, strToU8, zipSync } from 'fflate';
import { describe, expect, test, vi } from 'vitest';
import { LIMITS, readZip } from '../../web/grader/zip-entries.js';
import { say } from '../../web/grader/messages.js';
import { zlibInflateCapped } from '../../bin/collect-inputs.js';
import { crc32, deflateBomb, rawZip } from './hostile-zips.js';

// These spawn the command line or inflate megabytes: room for a loaded 2-core machine.
vi.setConfig({ testTimeout: 120_000, hookTimeout: 120_000 });

const GIB = 1024 ** 3;
const good = { name: 'Alice_1_assignsubmission_file_/alice.json', content: '{"format":"x"}' };
const outcome = (zip) =>
  Object.fromEntries(readZip(zip).entries.map((e) => [e.name, e.reason ? e.reason.code : 'read']));

describe('the test bomb itself', () => {
  test('inflates to 1 + 258·n zero bytes (checked with fflate, not the code under test)', () => {
    const out = inflateSync(deflateBomb(4000));
    expect(out.length).toBe(1 + 258 * 4000);
    expect(out.every((b) => b === 0)).toBe(true);
    expect(deflateBomb(4000).length).toBeLessThan(1100);
  });
});

describe('zip bombs', () => {
  const n = Math.ceil((10 * GIB) / 258);
  const bomb = deflateBomb(n); // ~10 MB that inflate to 10 GiB
  const size = 1 + 258 * n;

  test('a 10 GB entry declared as such is refused from its header, in well under a second', () => {
    const zip = rawZip([good, { name: 'bomb.json', data: bomb, originalSize: size, crc: 0 }]);
    const before = process.memoryUsage().rss;
    const start = performance.now();
    const r = readZip(zip);
    expect(performance.now() - start).toBeLessThan(1000);
    expect(process.memoryUsage().rss - before).toBeLessThan(200 * 1024 * 1024);
    const bombEntry = r.entries.find((e) => e.name === 'bomb.json');
    expect(bombEntry.reason).toEqual({
      code: 'zip.entry-too-large',
      params: { size, limit: LIMITS.entryBytes },
    });
    expect(r.entries.find((e) => e.name === good.name).content).toEqual(strToU8(good.content));
  });

  test('a 10 GB entry whose header lies is stopped by the running cap, in under a second and 200 MB', () => {
    const zip = rawZip([{ name: 'small-says-i.json', data: bomb, originalSize: 1000, crc: 0 }, good]);
    const before = process.memoryUsage().rss;
    const start = performance.now();
    // the command line's inflater (node's zlib, capped natively)
    const r = readZip(zip, { inflateRaw: zlibInflateCapped });
    expect(performance.now() - start).toBeLessThan(1000);
    expect(process.memoryUsage().rss - before).toBeLessThan(200 * 1024 * 1024);
    expect(r.entries[0].reason.code).toBe('zip.inflates-past');
    expect(r.entries[1].content).toBeDefined();
  });

  test('fflate’s streaming inflater (the one a page uses) stops the lying bomb at the cap too', () => {
    const zip = rawZip([{ name: 'small-says-i.json', data: bomb, originalSize: 1000, crc: 0 }, good]);
    const r = readZip(zip, { limits: { ...LIMITS, entryBytes: 1024 * 1024 } });
    expect(r.entries[0].reason).toEqual({ code: 'zip.inflates-past', params: { limit: 1024 * 1024 } });
    expect(r.entries[1].content).toBeDefined();
  });

  test('the same lying bomb inside a nested zip is stopped too, and the outer entries still read', () => {
    const inner = rawZip([{ name: 'deep.json', data: bomb, originalSize: 10, crc: 0 }]);
    const zip = rawZip([{ name: 'inner.zip', content: inner, method: 0 }, good]);
    const r = readZip(zip);
    expect(r.entries.map((e) => e.reason?.code ?? 'read')).toEqual(['read', 'read']);
    // the nested zip is read by the caller with the same shared budget
    const budget = { left: LIMITS.totalBytes - r.entries[0].content.length };
    const nested = readZip(r.entries[0].content, { budget, inflateRaw: zlibInflateCapped });
    expect(nested.entries[0].reason.code).toBe('zip.inflates-past');
  });

  test('declared sizes impossible for deflate (over 1032:1) are refused as forged', () => {
    const zip = rawZip([{ name: 'a.json', data: new Uint8Array(10), originalSize: 100000, crc: 0 }]);
    expect(outcome(zip)['a.json']).toBe('zip.damaged');
  });

  test('nested zips count against the total: once it is spent, the rest is refused, each with a line', () => {
    // the three nested zips (30,112 bytes each) are inflated with the outer zip, then their entries
    const limits = { ...LIMITS, totalBytes: 130_000, entryBytes: 60_000, nestedZipBytes: 60_000 };
    const json = 'x'.repeat(30_000);
    const inner = (i) => rawZip([{ name: `s${i}.json`, content: json, method: 0 }]);
    const outer = rawZip([0, 1, 2].map((i) => ({ name: `z${i}.zip`, content: inner(i), method: 0 })));
    const budget = { left: limits.totalBytes };
    const top = readZip(outer, { budget, limits });
    const codes = [];
    for (const e of top.entries) {
      if (e.reason) {
        codes.push(`${e.name}: ${e.reason.code}`);
        continue;
      }
      codes.push(`${e.name}: read`);
      for (const x of readZip(e.content, { budget, limits }).entries)
        codes.push(`${e.name}!${x.name}: ${x.reason?.code ?? 'read'}`);
    }
    expect(codes).toEqual([
      'z0.zip: read',
      'z0.zip!s0.json: read',
      'z1.zip: read',
      'z1.zip!s1.json: zip.total-too-large',
      'z2.zip: read',
      'z2.zip!s2.json: zip.total-too-large',
    ]);
    expect(budget.left).toBe(130_000 - 3 * 30_112 - 30_000);
  });

  test('a zip declaring more entries than the limit is not read at all', () => {
    const limits = { ...LIMITS, entries: 3 };
    const zip = rawZip([1, 2, 3, 4].map((i) => ({ name: `${i}.json`, content: '{}' })));
    expect(readZip(zip, { limits })).toEqual({
      ok: false,
      reason: { code: 'zip.too-many-entries', params: { count: 4, limit: 3 } },
    });
  });
});

describe('one bad entry rejects that entry only', () => {
  test('damaged data, a damaged header, a wrong CRC, a lying size: each refused, the good one read', () => {
    const body = strToU8(JSON.stringify({ pad: 'y'.repeat(5000) }));
    const garbled = rawZip([{ name: 'garbled.json', content: body }]);
    // flip bytes in the middle of the deflate data
    const data = garbled.slice(30 + 'garbled.json'.length, garbled.length - 100);
    for (let i = 10; i < data.length; i += 7) data[i] ^= 0x5a;
    const zip = rawZip([
      good,
      { name: 'garbled.json', data, originalSize: body.length, crc: crc32(body) },
      { name: 'header.json', content: '{}', damageLocal: true },
      { name: 'crc.json', content: '{"a":1}', crc: 1234 },
      { name: 'size.json', content: '{"a":1}', method: 0, originalSize: 99 },
    ]);
    const r = outcome(zip);
    expect(r[good.name]).toBe('read');
    expect(r['garbled.json']).toMatch(/^zip\.(damaged|size-mismatch)$/);
    expect(r['header.json']).toBe('zip.damaged');
    expect(r['crc.json']).toBe('zip.damaged');
    expect(r['size.json']).toBe('zip.size-mismatch');
  });

  test('encrypted (ZipCrypto, strong, AES) and unsupported methods', () => {
    const zip = rawZip([
      good,
      { name: 'zipcrypto.json', content: '{}', flags: 0x0001 },
      { name: 'strong.json', content: '{}', flags: 0x0041 },
      { name: 'aes.json', content: '{}', method: 99 },
      { name: 'bzip2.json', data: strToU8('BZh9'), method: 12, originalSize: 2, crc: 0 },
    ]);
    expect(outcome(zip)).toEqual({
      [good.name]: 'read',
      'zipcrypto.json': 'zip.encrypted',
      'strong.json': 'zip.encrypted',
      'aes.json': 'zip.encrypted',
      'bzip2.json': 'zip.unsupported-method',
    });
  });

  test('hidden files, symbolic links, unsafe paths, names given twice, other file types', () => {
    const zip = rawZip([
      good,
      { name: '.DS_Store', content: 'x' },
      { name: '__MACOSX/Alice/._alice.json', content: 'x' },
      { name: 'Bob/.secret.json', content: '{}' },
      { name: 'link.json', content: '/etc/passwd', method: 0, unixMode: 0o120777 },
      { name: '../escape.json', content: '{}' },
      { name: '/etc/abs.json', content: '{}' },
      { name: 'C:/win.json', content: '{}' },
      { name: 'twice.json', content: '{"n":1}' },
      { name: 'twice.json', content: '{"n":2}' },
      { name: 'notes.txt', content: 'hello' },
      { name: 'Alice_1_assignsubmission_file_/', content: '' },
    ]);
    const r = readZip(zip);
    const codes = r.entries.map((e) => `${e.name} ${e.reason?.code ?? 'read'}`);
    expect(codes).toEqual([
      `${good.name} read`,
      '.DS_Store input.hidden',
      '__MACOSX/Alice/._alice.json input.hidden',
      'Bob/.secret.json input.hidden',
      'link.json zip.symlink',
      '../escape.json zip.unsafe-path',
      '/etc/abs.json zip.unsafe-path',
      'C:/win.json zip.unsafe-path',
      'twice.json zip.duplicate',
      'twice.json zip.duplicate',
      'notes.txt input.not-json',
    ]);
    expect(say(r.entries[8].reason, 'en')).toBe('the zip holds 2 entries of this name: none is graded');
    expect(say(r.entries[8].reason, 'fr')).toBe(
      'le zip contient 2 entrées de ce nom\u202f: aucune n’est notée',
    );
  });

  test('not a zip, a zip cut short, an empty zip', () => {
    expect(readZip(strToU8('PK this is not a zip'))).toMatchObject({
      ok: false,
      reason: { code: 'zip.unreadable' },
    });
    const whole = zipSync({ 'a.json': strToU8('{}') });
    expect(readZip(whole.subarray(0, whole.length - 10))).toMatchObject({
      ok: false,
      reason: { code: 'zip.unreadable' },
    });
    expect(readZip(zipSync({}))).toEqual({ ok: true, entries: [] });
  });
});
