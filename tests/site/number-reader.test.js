// The widgets' fields read with the core's number reader (web/controls/number-reader): no JS reader is left, every
// refusal code the C++ reader can return (read from its source) has its words in French and English, and the words
// say what was read.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadRotationCore } from '../../web/core/rotation-core.js';
import {
  REFUSAL_KEYS,
  isReaderRefusal,
  readAsWords,
  readTypedNumber,
  refusalWords,
  useNumberReader,
} from '../../web/controls/number-reader/number-reader.js';
import { STRINGS } from '../../web/i18n/strings.js';

const source = (path) => readFileSync(fileURLToPath(new URL(`../../${path}`, import.meta.url)), 'utf8');

/** The codes of wasm/src/number_reader.cpp's readingErrorCode, read from its switch. */
function readerCodes() {
  const text = source('wasm/src/number_reader.cpp');
  const body = text.slice(
    text.indexOf('const char* readingErrorCode'),
    text.indexOf('NumberUnit numberUnitFromName'),
  );
  return [...body.matchAll(/case ReadingError::\w+:\s*return "([a-z-]+)";/g)].map((m) => m[1]);
}

describe('before the core is there', () => {
  it('says so instead of reading in JavaScript', async () => {
    const fresh = await import('../../web/controls/number-reader/number-reader.js?fresh');
    expect(() => fresh.readTypedNumber('1')).toThrow('the rotation core is not loaded yet');
  });
});

describe('a field read by the core', () => {
  beforeAll(async () => useNumberReader(await loadRotationCore()));

  it.each([
    ['1,5', 'plain', 1.5],
    ['-0.25', 'plain', -0.25],
    ['−2', 'plain', -2],
    [' 3 ', 'plain', 3],
    ['+.5', 'plain', 0.5],
    ['√3/2', 'plain', Math.sqrt(3) / 2],
    [' 45° ', 'degrees', 45],
    ['-12,5', 'degrees', -12.5],
  ])('reads %j (%s) as %d', (text, unit, value) => {
    expect(readTypedNumber(text, unit)).toEqual({ ok: true, value: expect.closeTo(value, 15) });
  });

  it.each([
    ['', 'plain', 'empty'],
    ['abc', 'plain', 'unknown-word'],
    ['1,2,3', 'plain', 'second-decimal-point'],
    ['1e999', 'plain', 'not-finite'],
    ['2°', 'plain', 'degree-sign-not-allowed'],
    ['2 45', 'degrees', 'two-numbers'],
    ['π/2', 'degrees', 'pi-in-degrees'],
    ['0x10', 'plain', 'unknown-word'],
  ])('refuses %j (%s): %s, keeping what was typed', (text, unit, code) => {
    expect(readTypedNumber(text, unit)).toMatchObject({ ok: false, code, text: text.trim() });
  });

  it('never throws on what it is given', () => {
    for (const value of [null, undefined, {}, [], 12]) expect(() => readTypedNumber(value)).not.toThrow();
    expect(readTypedNumber(12)).toEqual({ ok: true, value: 12 });
    expect(readTypedNumber(null)).toMatchObject({ ok: false, code: 'empty' });
  });

  it('words a refusal with what was read, in both languages', () => {
    const twoNumbers = readTypedNumber('0.70 71');
    expect(refusalWords(twoNumbers, 'fr')).toBe(
      '«\u202f0.70 71\u202f»\u202f: deux nombres dans une même case. Un espace ne multiplie pas\u202f: une seule valeur par case (2*45 pour un produit).',
    );
    expect(refusalWords(twoNumbers, 'en')).toMatch(/^“0.70 71”: two numbers in one box/);
    expect(refusalWords(readTypedNumber('1/0'), 'en')).toMatch(/^“1\/0” has no finite value/);
    expect(refusalWords({ code: 'something-new', text: '§' }, 'fr')).toBe(
      '«\u202f§\u202f» n’a pas pu être lu comme un nombre.',
    );
  });

  it('shows the value read before it is checked', () => {
    expect(readAsWords(Math.SQRT1_2, 'fr')).toBe('lu\u202f: 0,7071');
    expect(readAsWords(Math.SQRT1_2, 'en')).toBe('read as 0.7071');
    expect(readAsWords(90, 'fr', 'degrees')).toBe('lu\u202f: 90°');
    expect(readAsWords(-0.5, 'en')).toBe('read as −0.5');
    expect(readAsWords(1.23e-7, 'en')).toBe('read as 1.230e−7');
    expect(readAsWords(0, 'en')).toBe('read as 0');
  });
});

describe('the words of every refusal (messages in the reader’s language)', () => {
  it('has a key for every code of the C++ reader, and no other', () => {
    const codes = readerCodes();
    expect(codes.length).toBeGreaterThanOrEqual(14);
    expect(Object.keys(REFUSAL_KEYS).sort()).toEqual([...codes].sort());
    for (const code of codes) expect(isReaderRefusal(code), code).toBe(true);
    expect(isReaderRefusal('wrong-count')).toBe(false);
  });

  it.each(Object.entries(REFUSAL_KEYS))('%s is worded in French and English', (code, key) => {
    const words = STRINGS[key];
    expect(words, key).toBeDefined();
    expect(words.fr.length, `${key}.fr`).toBeGreaterThan(20);
    expect(words.en.length, `${key}.en`).toBeGreaterThan(20);
    expect(words.fr).not.toBe(words.en);
    // French typography of the quotes; the English ones
    if (words.fr.includes('{fragment}')) expect(words.fr).toContain('« {fragment} »');
    if (words.en.includes('{fragment}')) expect(words.en).toContain('“{fragment}”');
  });
});
