// The one number reader (wasm/src/number_reader.cpp) as the WebAssembly builds give it: the rotation core's
// `readNumber` (every widget field) and the exercise engine's `readBox` (every answer box) read the cases as
// the native tests do (wasm/tests/number_reader_test.cpp), and print the same JSON as the native build, byte for
// byte, for those cases and a few thousand random texts. Expected values are computed here with Math.
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore, engine as loadEngine } from './load.js';

const dump = fileURLToPath(new URL('../../build/native/rotcore_dump', import.meta.url));

/** [text, unit, a value or the code of the refusal, the fragment refused] */
const CASES = [
  ['2 45', 'degrees', 'two-numbers', '2 45'],
  ['1 2 3', 'plain', 'two-numbers', '1 2'],
  ['1 000', 'plain', 'thousands-separator', '1 000'],
  ['1.2.3', 'plain', 'second-decimal-point', '1.2.3'],
  ['0.70 71', 'plain', 'two-numbers', '0.70 71'],
  ['1,000.5', 'plain', 'thousands-separator', '1,000.5'],
  ['0,5', 'plain', 0.5],
  ['√3/2', 'plain', Math.sqrt(3) / 2],
  ['sqrt(3)/2', 'plain', Math.sqrt(3) / 2],
  ['2pi/3', 'radians', (2 * Math.PI) / 3],
  ['2π/3', 'radians', (2 * Math.PI) / 3],
  ['-π/4', 'radians', -Math.PI / 4],
  ['90°', 'degrees', 90],
  ['90°', 'radians', 'degree-sign-not-allowed', '°'],
  ['π/2', 'degrees', 'pi-in-degrees', 'π'],
  ['abc', 'plain', 'unknown-word', 'abc'],
  ['NaN', 'plain', 'unknown-word', 'NaN'],
  ['2π', 'radians', 2 * Math.PI],
  ['3√2', 'plain', 3 * Math.SQRT2],
  ['2(1+1)', 'plain', 4],
  ['π2', 'radians', 'number-after-factor', '2'],
  ['1/2π', 'radians', 1 / (2 * Math.PI)],
  ['(1', 'plain', 'unbalanced-parenthesis', '('],
  ['2*', 'plain', 'missing-operand', '*'],
  ['1/0', 'plain', 'not-finite', ''],
  ['', 'plain', 'empty', ''],
  ['−0,25', 'plain', -0.25],
];

let core;
let engine;
beforeAll(async () => {
  [core, engine] = await Promise.all([loadCore(), loadEngine()]);
});

describe('the number reader in WebAssembly', () => {
  it.each(CASES)('reads %j in a box of %s', (text, unit, expected, fragment) => {
    const reading = core.readNumber(text, unit);
    const box = engine.readBox(text, unit);
    if (typeof expected === 'number') {
      expect(reading).toEqual({ ok: true, value: expect.any(Number), code: '', fragment: '', at: -1 });
      expect(reading.value).toBeCloseTo(expected, 15);
      expect(box).toEqual({ ok: true, value: reading.value });
    } else {
      expect(reading).toMatchObject({ ok: false, value: 0, code: expected, fragment });
      expect(box).toEqual({ ok: false, code: expected, fragment, at: reading.at });
    }
  });

  it('reads a plain number when no unit is given, and refuses an unknown unit with a message', () => {
    expect(core.readNumber('0,5').value).toBe(0.5);
    expect(() => core.readNumber('1', 'deg')).toThrow(
      'readNumber: unit must be "plain", "degrees" or "radians"',
    );
    expect(() => engine.readBox('1', 'deg')).toThrow('unit must be');
    expect(() => core.readNumber(12)).toThrow('readNumber: text must be a string, got number 12');
  });

  it('gives the place of a refusal in characters of the JS string', () => {
    const text = '√2/2 rad';
    const { fragment, at } = core.readNumber(text);
    expect(text.slice(at, at + fragment.length)).toBe('rad');
  });
});

/** Texts from the characters people type in a box, some of them wrong. */
function randomTexts(count) {
  const alphabet = [...'0123456789012345678901234567890., +-*/^()°πa√ e'];
  alphabet.push('sqrt', 'pi', '−', '×');
  let state = 7;
  const next = () => (state = (state * 1103515245 + 12345) % 2147483648) / 2147483648;
  const texts = [];
  for (let i = 0; i < count; i++) {
    const n = 1 + Math.floor(next() * 9);
    let text = '';
    for (let k = 0; k < n; k++) text += alphabet[Math.floor(next() * alphabet.length)];
    texts.push(text);
  }
  return texts;
}

describe('the number reader natively and in WebAssembly', () => {
  it('prints the same reading, byte for byte, as the native build', () => {
    expect(
      existsSync(dump),
      `${dump} is missing: build it with \`npm run build:native\` (npm test builds it first)`,
    ).toBe(true);
    const boxes = [
      ...CASES.map(([text, unit]) => [text, unit]),
      ...randomTexts(3000).map((text, i) => [text, ['plain', 'degrees', 'radians'][i % 3]]),
    ];
    const native = execFileSync(dump, ['--read'], {
      input: boxes.map((box) => JSON.stringify(box)).join('\n') + '\n',
      encoding: 'utf8',
      maxBuffer: 16 * 1024 * 1024,
    })
      .trim()
      .split('\n');
    expect(native.length).toBe(boxes.length);
    const codes = new Set();
    boxes.forEach(([text, unit], i) => {
      const box = engine.readBox(text, unit);
      codes.add(box.ok ? 'ok' : box.code);
      // nlohmann's JSON of the engine against the native line; the core's object against the same reading
      expect(JSON.stringify(JSON.parse(native[i])), text).toBe(
        JSON.stringify(JSON.parse(JSON.stringify(box))),
      );
      const reading = core.readNumber(text, unit);
      expect(reading.ok ? { ok: true, value: reading.value } : reading, text).toEqual(
        box.ok ? box : { ...box, value: 0 },
      );
    });
    // the random texts reach the reader's main verdicts, or they test little
    for (const code of ['ok', 'two-numbers', 'missing-operand', 'unknown-word', 'pi-in-degrees'])
      expect(codes, code).toContain(code);
  });
});
