import { describe, expect, it } from 'vitest';
import { expectClose, itFitsBothSizesAndLanguages, json, lastSaved, widgetTestbed } from './kit.js';
import { diffUpToSign, matrixOfQuat, maxDiff, qaxis } from '../../core/reference.js';

// The quat-conversions widget alone on its page: q → R → q three ways and q → (θ, u) two ways, every readout
// compared with a computation in node that does not use the core (tests/core/reference.js).

const NAME = 'quat-conversions';
// an axis whose largest component is unique, so that Shepperd's branch is one letter
const AXIS = [1, 2, 3];
const PROPS = { axis: AXIS, angleDeg: 120 };
const u = AXIS.map((c) => c / Math.hypot(...AXIS));
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const values = (widget) => json(widget.locator('.conv-results'));
const prediction = (widget) => widget.locator('[data-prediction="unstable-formula"]');
const rad = (d) => (d * Math.PI) / 180;

/** the reference's quaternion and matrix of the rotation by `degrees` about u, and the slide's w of that matrix */
function truth(degrees) {
  const q = qaxis(u, rad(degrees));
  const m = matrixOfQuat(q);
  return { q, m, slideW: Math.sqrt(1 + m[0] ** 2 + m[4] ** 2 + m[8] ** 2) / 2 };
}

describe('the quat-conversions widget', () => {
  it('hides the results until the guess; at 120° the two right formulas give ±q and the slide’s w does not', async () => {
    const { page, errors, widget } = await open();
    expect(await widget.locator('.conv-results').isVisible()).toBe(false);
    let v = await values(widget);
    const { q, m, slideW } = truth(120);
    expectClose(v.q, q, 14);
    expectClose(v.matrix, m, 14);
    expect(v.trace).toBeCloseTo(m[0] + m[4] + m[8], 14);
    expect(v.toQuat.trace.error).toBeLessThan(1e-14);
    expect(v.toQuat.branch.error).toBeLessThan(1e-14);
    expect(diffUpToSign(v.toQuat.branch.q, q)).toBeLessThan(1e-14);
    // the erratum: the slide's w is not |cos 60°| = 0.5
    expect(Math.abs(v.toQuat.slide.q[0])).toBeCloseTo(slideW, 14);
    expect(Math.abs(slideW - 0.5)).toBeGreaterThan(0.05);
    expect(v.toQuat.slide.error).toBeGreaterThan(0.05);
    // Shepperd divides by the largest component of q: here z
    expect(v.branch).toBe('z');
    expect(v.answer).toBeNull();

    await prediction(widget).locator('button[data-value="trace"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('true');
    expect(await widget.locator('.conv-results').isVisible()).toBe(true);
    v = await values(widget);
    expect(v.answer).toBe('trace');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('towards 180° the trace formula’s error grows while Shepperd’s branch stays exact', async () => {
    const { page, errors, widget } = await open();
    await prediction(widget).locator('button[data-value="branch"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('false');
    const traceErrors = [];
    for (const [index, degrees] of [
      [1, 179],
      [2, 179.999],
      [3, 180 - 1e-6],
    ]) {
      await widget.locator(`[data-preset="${index}"]`).click();
      const v = await values(widget);
      const { q } = truth(degrees);
      expect(v.angleDeg).toBe(degrees);
      expect(v.trace + 1).toBeCloseTo(4 * q[0] ** 2, 10);
      expect(diffUpToSign(v.toQuat.branch.q, q), `Shepperd at ${degrees}°`).toBeLessThan(1e-14);
      // a refusal or a non-finite result (1 + tr R rounded below 0) is the worst error of all
      traceErrors.push(v.toQuat.trace.error ?? Infinity);
    }
    // each step closer to the half turn costs the trace formula digits: 10⁻⁶° short of it, ~√ε is left
    expect(traceErrors[1]).toBeGreaterThan(traceErrors[0]);
    expect(traceErrors[2]).toBeGreaterThan(traceErrors[1]);
    expect(traceErrors[2]).toBeGreaterThan(1e-10);

    await widget.locator('[data-preset="4"]').click();
    const v = await values(widget);
    // at 180° 1 + tr R rounds to 0: the core refuses to divide by 4w = 0, and the widget says so in words
    expect(v.toQuat.trace.error).toBeNull();
    expect(v.toQuat.trace.refused).toContain('quatFromMatrixByTrace');
    expect(await widget.locator('[data-formula="trace"] [data-cell="q"]').textContent()).toContain(
      'refusé par le cœur',
    );
    expect(diffUpToSign(v.toQuat.branch.q, [0, ...u])).toBeLessThan(1e-15);
    expect(await lastSaved(page)).toEqual({ axis: AXIS, angleDeg: 180, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('back to (θ, u): for w < 0 acos(w² − |v|²) gives another rotation, 2 atan2(|v|, w) the right one', async () => {
    const { page, errors, widget } = await open();
    await prediction(widget).locator('button[data-value="trace"]').click();
    await widget.locator('[data-preset="5"]').click();
    const v = await values(widget);
    const { q, m } = truth(270);
    expect(q[0]).toBeLessThan(0);
    expectClose(v.unitAxis, u, 14);
    expect(v.angles.acos).toBeCloseTo(Math.acos(q[0] ** 2 - (q[1] ** 2 + q[2] ** 2 + q[3] ** 2)), 12);
    expect(v.angles.acos).toBeCloseTo(rad(90), 12);
    expect(v.angles.atan2).toBeCloseTo(rad(270), 12);
    expect(v.residuals.atan2).toBeLessThan(1e-14);
    // R(90°, u) is not R(270°, u): the slide's reading turns the other way
    expect(v.residuals.acos).toBeGreaterThan(1);
    expect(maxDiff(v.matrix, m)).toBeLessThan(1e-14);

    // typed: 60°, where both readings agree
    await widget.locator('[data-angle="theta"] input[type=text]').fill('60');
    const w = await values(widget);
    expect(w.angles.acos).toBeCloseTo(rad(60), 12);
    expect(w.residuals.acos).toBeLessThan(1e-14);
    // a word instead of a number: a message, nothing changes
    await widget.locator('[data-angle="theta"] input[type=text]').fill('abc');
    expect((await values(widget)).angleDeg).toBe(60);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await prediction(opened.widget).locator('button[data-value="trace"]').click();
    await opened.widget.locator('[data-preset="3"]').click();
    return opened;
  }, NAME);
});
