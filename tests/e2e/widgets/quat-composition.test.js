import { describe, expect, it } from 'vitest';
import { expectClose, field, itFitsBothSizesAndLanguages, json, lastSaved, widgetTestbed } from './kit.js';
import { matrixOfQuat, maxDiff, mul, qaxis, qmul, Rx, Rz } from '../../core/reference.js';

// The quat-composition widget alone on its page: q₂q₁ against R₂R₁ and the wrong order beside them, every readout
// compared with a computation in node that does not use the core (tests/core/reference.js).

const NAME = 'quat-composition';
const PROPS = { axis1: [1, 0, 0], angle1: 90, axis2: [0, 0, 1], angle2: 90 };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const values = (widget) => json(widget.locator('.compose-results'));
const prediction = (widget) => widget.locator('[data-prediction="composition-order"]');
const rad = (d) => (d * Math.PI) / 180;

describe('the quat-composition widget', () => {
  it('hides the products until the guess; q₂q₁ has the matrix R₂R₁, q₁q₂ does not', async () => {
    const { page, errors, widget } = await open();
    expect(await widget.locator('.compose-results').isVisible()).toBe(false);
    await prediction(widget).locator('button[data-value="q2q1"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('true');
    expect(await widget.locator('.compose-results').isVisible()).toBe(true);
    const v = await values(widget);
    const q1 = qaxis([1, 0, 0], rad(90));
    const q2 = qaxis([0, 0, 1], rad(90));
    const R2R1 = mul(Rz(rad(90)), Rx(rad(90)));
    expectClose(v.q1, q1, 14);
    expectClose(v.q2, q2, 14);
    expectClose(v.R2R1, R2R1, 14);
    expectClose(v.products.q2q1, qmul(q2, q1), 14);
    expectClose(v.products.q1q2, qmul(q1, q2), 14);
    expect(maxDiff(matrixOfQuat(v.products.q2q1), R2R1)).toBeLessThan(1e-14);
    expect(v.gaps.q2q1).toBeLessThan(1e-14);
    // Rx(90°)Rz(90°) is not Rz(90°)Rx(90°): an entry differs by 1
    expect(v.gaps.q1q2).toBeCloseTo(maxDiff(mul(Rx(rad(90)), Rz(rad(90))), R2R1), 12);
    expect(v.gaps.q1q2).toBeGreaterThan(0.5);
    // the two orders are 120° apart: q₂q₁ = [1/2, 1/2, 1/2, 1/2] and q₁q₂ = [1/2, 1/2, −1/2, 1/2]
    expect(v.between).toBeCloseTo(rad(120), 12);
    expect(v.answer).toBe('q2q1');
    expect(await widget.locator('[data-readout="difference"]').textContent()).toContain('120,0°');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('with parallel axes both orders agree; the typed rotations are saved', async () => {
    const { page, errors, widget } = await open();
    await prediction(widget).locator('button[data-value="q1q2"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('false');
    // q₂ about x too, by −30°
    await field(widget, 'axis2-x').fill('2');
    await field(widget, 'axis2-z').fill('0');
    await field(widget, 'angle2').fill('-30');
    const v = await values(widget);
    const expected = qmul(qaxis([1, 0, 0], rad(-30)), qaxis([1, 0, 0], rad(90)));
    expectClose(v.products.q2q1, expected, 14);
    expectClose(v.products.q1q2, expected, 14);
    expectClose(v.products.q2q1, qaxis([1, 0, 0], rad(60)), 14);
    expect(v.answer).toBe('both');
    expect(await widget.locator('[data-readout="difference"]').textContent()).toContain('parallèles');
    expect(await lastSaved(page)).toEqual({ axis1: [1, 0, 0], angle1: 90, axis2: [2, 0, 0], angle2: -30 });
    // the zero vector is no axis: a message, the last axis stays
    await field(widget, 'axis2-x').fill('0');
    expect(await widget.locator('[data-axis="axis2"] .axis-input-error').isVisible()).toBe(true);
    expectClose((await values(widget)).products.q2q1, expected, 14);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await prediction(opened.widget).locator('button[data-value="q2q1"]').click();
    return opened;
  }, NAME);
});
