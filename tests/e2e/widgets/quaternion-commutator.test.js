import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  deg,
  expectClose,
  field,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  widgetTestbed,
} from './kit.js';
import { matrixOfQuat, mul, qaxis, transpose } from '../../core/reference.js';

// The quaternion-commutator widget alone on its page: one body turned by q₁q₂, one by q₂q₁, the three parts of the
// product and the angle between the results. Every number is checked against the product formula
// [w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₁ × v₂] written out here and against the rotation matrices of tests/core/reference.js.

const NAME = 'quaternion-commutator';
const PROPS = { angle1: 90, angle2: 90, axis1: [1, 0, 0], axis2: [0, 1, 0] };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

const unit = (v) => v.map((c) => c / Math.hypot(...v));
const dot = (a, b) => a.reduce((s, c, i) => s + c * b[i], 0);
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
/** the angle of R₁ᵀR₂ from its trace */
const angleBetween = (R1, R2) => {
  const m = mul(transpose(R1), R2);
  return Math.acos(Math.max(-1, Math.min(1, (m[0] + m[4] + m[8] - 1) / 2)));
};

async function expectReference(widget) {
  const v = await json(widget.locator('.commutator-result'));
  const [q1, q2] = [0, 1].map((i) => qaxis(unit(v.axes[i]), deg(v.angles[i])));
  expectClose(v.q1, q1, 12);
  expectClose(v.q2, q2, 12);
  const [w1, v1, w2, v2] = [q1[0], q1.slice(1), q2[0], q2.slice(1)];
  const scalar = w1 * w2 - dot(v1, v2);
  const symmetric = v2.map((c, i) => w1 * c + w2 * v1[i]);
  const c12 = cross(v1, v2);
  expect(v.scalar).toBeCloseTo(scalar, 12);
  expectClose(v.symmetric, symmetric, 12);
  expectClose(v.cross, c12, 12);
  expectClose(v.q12, [scalar, ...symmetric.map((c, i) => c + c12[i])], 12);
  expectClose(v.q21, [scalar, ...symmetric.map((c, i) => c - c12[i])], 12);
  expect(v.angle).toBeCloseTo(angleBetween(matrixOfQuat(v.q12), matrixOfQuat(v.q21)), 7);
  return v;
}

describe('the quaternion-commutator widget', () => {
  it('hides the second order until the guess; quarter turns about x and y end 120° apart, the cross part flips sign', async () => {
    const { page, errors, widget, canvas } = await open();
    const result = widget.locator('.commutator-result');
    const prediction = widget.locator('[data-prediction="same-orientation"]');
    expect(await result.isVisible()).toBe(false);
    const before = await canvasPixels(canvas);
    await prediction.locator('button[data-value="different"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await result.isVisible()).toBe(true);
    await canvas.scrollIntoViewIfNeeded();
    expect((await pixelsAfter(canvas, before)).digest, 'the second body appears').not.toBe(before.digest);
    const v = await expectReference(widget);
    // the prose's example: q₁q₂ = [½, (½, ½, ½)], q₂q₁ = [½, (½, ½, −½)], 120° apart
    expectClose(v.q12, [0.5, 0.5, 0.5, 0.5], 12);
    expectClose(v.q21, [0.5, 0.5, 0.5, -0.5], 12);
    expect(v.angle).toBeCloseTo(deg(120), 9);
    expect(await widget.locator('[data-readout="angle"]').textContent()).toContain('120,00°');

    await field(widget, 'theta-2').fill('-45');
    await field(widget, 'axis2-z').fill('1');
    expect((await expectReference(widget)).angles).toEqual([90, -45]);
    expect(await lastSaved(page)).toEqual({
      angle1: 90,
      angle2: -45,
      axis1: [1, 0, 0],
      axis2: [0, 1, 1],
      done: true,
    });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('one axis: both orders give one quaternion; half turns i and j: opposite quaternions, one rotation', async () => {
    const { page, errors, widget } = await open();
    const prediction = widget.locator('[data-prediction="same-orientation"]');
    await widget.locator('[data-preset="same-axis"]').click();
    await prediction.locator('button[data-value="same"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    let v = await expectReference(widget);
    expectClose(v.cross, [0, 0, 0], 12);
    expect(v.angle).toBeLessThan(1e-9);
    expect(await widget.locator('[data-readout="remark"]').textContent()).toContain('même quaternion');

    await widget.locator('[data-preset="half"]').click();
    expect(await prediction.getAttribute('data-state')).toBe('open');
    await prediction.locator('button[data-value="different"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    v = await expectReference(widget);
    expectClose(v.q12, [0, 0, 0, 1], 12); // i j = k
    expectClose(v.q21, [0, 0, 0, -1], 12); // j i = −k
    expect(v.angle).toBeLessThan(1e-7);
    expect(await widget.locator('[data-readout="remark"]').textContent()).toContain('opposés');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget
      .locator('[data-prediction="same-orientation"] button[data-value="different"]')
      .click();
    return opened;
  }, NAME);
});
