import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  expectClose,
  field,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  widgetTestbed,
} from './kit.js';
import { qaxis } from '../../core/reference.js';

// The quat-angle-precision widget alone on its page: θ = 10^e, q = (cos θ/2, sin θ/2 u), read back by 2 acos w and
// 2 atan2(|v|, w). The quaternion comes from the textbook formula and each reading is recomputed here with node's own
// Math.acos and Math.atan2 (the core's are C++'s).

const NAME = 'quat-angle-precision';
const PROPS = { axis: [1, 2, 2], exponent: -3 };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const U = [1 / 3, 2 / 3, 2 / 3];

async function expectReference(widget, exponent) {
  const v = await json(widget.locator('.precision-results'));
  const theta = 10 ** exponent;
  expect(v.exponent).toBeCloseTo(exponent, 12);
  expect(v.theta).toBeCloseTo(theta, 15);
  expectClose(v.axis, U, 15);
  expectClose(v.q, qaxis(U, theta), 15);
  const w = v.q[0];
  const s = Math.hypot(v.q[1], v.q[2], v.q[3]);
  const byAcos = 2 * Math.acos(w);
  const byAtan2 = 2 * Math.atan2(s, w);
  expect(Math.abs(v.values.acos - byAcos)).toBeLessThanOrEqual(1e-14 * Math.max(byAcos, theta));
  expect(Math.abs(v.values.atan2 - byAtan2)).toBeLessThanOrEqual(1e-14 * theta);
  expect(v.errors.acos).toBeCloseTo(Math.abs(v.values.acos - theta) / theta, 12);
  expect(v.errors.atan2).toBeLessThan(1e-15);
  return v;
}

describe('the quat-angle-precision widget', () => {
  it('hides the readings until the student guesses; acos loses digits as θ shrinks, atan2 keeps them', async () => {
    const { page, errors, widget, canvas } = await open();
    const results = widget.locator('.precision-results');
    const prediction = widget.locator('[data-prediction="losing-recipe"]');
    expect(await results.isVisible()).toBe(false);
    expect((await expectReference(widget, -3)).answer).toBe('acos');
    const before = await canvasPixels(canvas);
    await prediction.locator('button[data-value="acos"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await results.isVisible()).toBe(true);
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'the two readings appear').not.toBe(before.digest);

    // at 10⁻³ acos keeps about ten digits; at 10⁻⁶ about four; at 10⁻⁸ none: w rounds to 1 and acos reads 0
    expect((await expectReference(widget, -3)).errors.acos).toBeLessThan(1e-9);
    await field(widget, 'exponent').fill('-6');
    const at6 = await expectReference(widget, -6);
    expect(at6.errors.acos).toBeGreaterThan(1e-6);
    expect(at6.errors.acos).toBeLessThan(1e-3);
    await field(widget, 'exponent').fill('-8');
    const at8 = await expectReference(widget, -8);
    expect(at8.values.acos).toBe(0);
    expect(at8.errors.acos).toBe(1);
    expect(await widget.locator('[data-recipe="acos"] [data-cell="digits"]').textContent()).toBe('0');
    expect(await lastSaved(page)).toEqual({ axis: [1, 2, 2], exponent: -8, done: true });
    // the plot has both series
    expect(await widget.locator('.precision-plot polyline').count()).toBe(2);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('judges "atan2" and "neither" wrong, and refuses an exponent out of range with a message', async () => {
    const { page, errors, widget } = await open({ props: { axis: [0, 0, 1], exponent: -10 } });
    const prediction = widget.locator('[data-prediction="losing-recipe"]');
    await prediction.locator('button[data-value="atan2"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    await prediction.locator('.prediction-again').click();
    await prediction.locator('button[data-value="neither"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    const v = await json(widget.locator('.precision-results'));
    expectClose(v.axis, [0, 0, 1], 15);
    await field(widget, 'exponent').fill('-20');
    expect(await widget.locator('[data-angle="exponent"] .angle-error').isVisible()).toBe(true);
    expect((await json(widget.locator('.precision-results'))).exponent).toBe(-10);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open({ props: { ...PROPS, exponent: -7 } });
    await opened.widget.locator('[data-prediction="losing-recipe"] button[data-value="acos"]').click();
    return opened;
  }, NAME);
});
