import { describe, expect, it } from 'vitest';
import { formatSignificant } from '../../web/controls/format/significant.js';

// The precision readouts' numbers (quat-conversions, axis-angle-recovery): the shortest text of a rounding to n
// significant digits, scientific below 10⁻³, a true minus, the decimal comma in French.
describe('formatSignificant', () => {
  it('rounds to the digits asked and drops trailing zeros', () => {
    expect(formatSignificant(0.1234567891, 'en', 6)).toBe('0.123457');
    expect(formatSignificant(0.1234567891, 'fr', 6)).toBe('0,123457');
    expect(formatSignificant(2.5, 'en', 10)).toBe('2.5');
    expect(formatSignificant(179.99999949, 'en', 9)).toBe('179.999999');
    expect(formatSignificant(0, 'fr', 6)).toBe('0');
  });
  it('writes small numbers in scientific notation, negatives with a true minus', () => {
    expect(formatSignificant(1.5e-5, 'en', 3)).toBe('1.50e−5');
    expect(formatSignificant(-0.25, 'fr', 4)).toBe('−0,25');
    expect(formatSignificant(-2.2e-16, 'en', 2)).toBe('−2.2e-16');
  });
  it('leaves what is not a finite number as JavaScript writes it', () => {
    expect(formatSignificant(Number.NaN, 'fr', 6)).toBe('NaN');
    expect(formatSignificant(-Infinity, 'en', 6)).toBe('-Infinity');
  });
});
