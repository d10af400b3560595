import { describe, expect, it } from 'vitest';
import { formatNumber } from '../../web/controls/format/format.js';
import { degToRad, radToDeg } from '../../web/controls/format/units.js';

// Typed angles are read by the core's number reader: tests/site/number-reader.test.js.

describe('readout numbers', () => {
  it('prints fixed decimals, the decimal comma in French, a true minus sign, and no −0', () => {
    expect(formatNumber(0.8660254, 'en')).toBe('0.866');
    expect(formatNumber(0.8660254, 'fr')).toBe('0,866');
    expect(formatNumber(-0.5, 'en')).toBe('−0.500');
    expect(formatNumber(-1e-17, 'en')).toBe('0.000');
    expect(formatNumber(6.123e-17, 'fr')).toBe('0,000');
  });

  it('converts degrees to radians for the core and back', () => {
    expect(degToRad(180)).toBe(Math.PI);
    expect(radToDeg(Math.PI / 2)).toBeCloseTo(90, 12);
  });
});
