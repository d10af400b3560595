import { describe, expect, it } from 'vitest';
import { parseDegrees } from '../../web/controls/format/parse-angle.js';
import { formatNumber } from '../../web/controls/format/format.js';
import { degToRad, radToDeg } from '../../web/controls/format/units.js';

const range = { min: -180, max: 180 };

describe('reading a typed angle (degrees)', () => {
  it.each([
    ['30', 30],
    ['-12.5', -12.5],
    ['-12,5', -12.5],
    [' 45° ', 45],
    ['+90', 90],
    ['−30', -30],
    ['.5', 0.5],
    ['180', 180],
  ])('reads %j as %d°', (text, degrees) => {
    expect(parseDegrees(text, range)).toEqual({ ok: true, degrees });
  });

  it.each([
    ['', 'empty'],
    ['   ', 'empty'],
    ['abc', 'invalid'],
    ['NaN', 'invalid'],
    ['Infinity', 'invalid'],
    ['1e999', 'invalid'],
    ['12abc', 'invalid'],
    ['1.2.3', 'invalid'],
    ['0x10', 'invalid'],
    ['181', 'range'],
    ['-400', 'range'],
  ])('refuses %j (%s) without throwing', (text, reason) => {
    expect(parseDegrees(text, range)).toEqual({ ok: false, reason });
  });

  it('never throws, whatever it is given', () => {
    for (const value of [null, undefined, {}, [], 12]) expect(() => parseDegrees(value, range)).not.toThrow();
  });
});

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
