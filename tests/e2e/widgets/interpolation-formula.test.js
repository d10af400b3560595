import { describe, expect, it } from 'vitest';
import { itFitsBothSizesAndLanguages, json, lastSaved, widgetTestbed } from './kit.js';
import { qaxis, qmul } from '../../core/reference.js';

// The interpolation-formula widget alone on its page: SLERP from q₀ (1 rad about x) to q₁ = q₀ · (θ about (1, 2, 2)/3)
// as θ = 10^e shrinks. The exact point q₀ · (tθ about the same axis), q₁ and the sine formula are recomputed here
// from tests/core/reference.js; where the formula must give up, the test checks that q₀·q₁ itself rounds to 1.

const NAME = 'interpolation-formula';
const bed = widgetTestbed(NAME, {});
const open = bed.open;
const U = [1 / 3, 2 / 3, 2 / 3];
const Q0 = qaxis([1, 0, 0], 1);
const dot = (a, b) => a.reduce((sum, c, i) => sum + c * b[i], 0);
const distance = (a, b) => Math.hypot(...a.map((c, i) => c - b[i]));
/** the sine formula, written out */
const sineFormula = (q0, q1, t) => {
  const omega = Math.acos(dot(q0, q1));
  return q0.map((c, i) => (Math.sin((1 - t) * omega) * c + Math.sin(t * omega) * q1[i]) / Math.sin(omega));
};

const values = (widget) => json(widget.locator('.formula-results'));
const setExponent = (widget, e) => widget.locator('[data-input="exponent"]').fill(String(e));

function expectReference(v) {
  const q1 = qmul(Q0, qaxis(U, v.theta));
  const exact = qmul(Q0, qaxis(U, v.t * v.theta));
  expect(v.theta).toBeCloseTo(10 ** v.exponent, 25);
  expect(distance(v.q0, Q0)).toBeLessThan(1e-15);
  expect(distance(v.q1, q1)).toBeLessThan(1e-15);
  expect(distance(v.exact, exact)).toBeLessThan(1e-15);
  expect(v.distance).toBeCloseTo(distance(q1, Q0), 15);
  // every result the widget shows is the point of the arc, to rounding; its error is what it says
  for (const name of ['power', 'slerp', ...(v.naive ? ['naive'] : [])]) {
    expect(distance(v[name], exact), name).toBeLessThan(1e-14);
    expect(v.errors[name]).toBeCloseTo(distance(v[name], exact), 15);
  }
  expect(Math.abs(v.omegaAtan2 - v.theta / 2) / (v.theta / 2)).toBeLessThan(1e-4);
}

describe('the interpolation-formula widget', () => {
  it('hides the numbers until the student guesses; at θ = 10⁻² the two forms and the core agree with the arc', async () => {
    const { page, errors, widget } = await open();
    const results = widget.locator('.formula-results');
    expect(await results.isVisible()).toBe(false);
    const prediction = widget.locator('[data-prediction="formula-fails"]');
    await prediction.locator('button[data-value="e8"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await results.isVisible()).toBe(true);
    const v = await values(widget);
    expect(v.exponent).toBe(-2);
    expectReference(v);
    expect(distance(v.naive, sineFormula(Q0, qmul(Q0, qaxis(U, v.theta)), v.t))).toBeLessThan(1e-14);
    // the sine formula refuses from about 10⁻⁸ on: there q₀·q₁ = cos(θ/2) rounds to 1 in the reference too
    expect(v.firstFailure).toBeGreaterThanOrEqual(-8.5);
    expect(v.firstFailure).toBeLessThanOrEqual(-7);
    expect(dot(Q0, qmul(Q0, qaxis(U, 1e-9)))).toBe(1);
    expect(dot(Q0, qmul(Q0, qaxis(U, 1e-6)))).toBeLessThan(1);
    expect(await lastSaved(page)).toEqual({ exponent: -2, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('as θ shrinks, Ω read by arccos loses its digits and the sine formula gives 0/0; the core’s SLERP still lands on the arc', async () => {
    const { page, errors, widget } = await open({ props: { exponent: -6 } });
    await widget.locator('[data-prediction="formula-fails"] button[data-value="never"]').click();
    expect(await widget.locator('[data-prediction="formula-fails"]').getAttribute('data-correct')).toBe(
      'false',
    );
    let v = await values(widget);
    expectReference(v);
    const byExponent = Object.fromEntries(v.omegaErrors.map((o) => [o.exponent, o]));
    expect(byExponent[-1].acos).toBeLessThan(1e-12);
    expect(byExponent[-6].acos).toBeGreaterThan(1e-8); // half the digits gone
    expect(byExponent[-6].atan2).toBeLessThan(1e-9);
    for (const e of [-9, -10, -11, -12]) expect(byExponent[e].acos).toBe(1); // Ω read as 0

    await setExponent(widget, -10);
    v = await values(widget);
    expect(v.exponent).toBe(-10);
    expect(v.naive).toBeNull();
    expectReference(v);
    expect(await widget.locator('[data-readout="naive"]').textContent()).toContain('0/0');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="formula-fails"] button[data-value="e4"]').click();
    return opened;
  }, NAME);
});
