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
import { PI, Rx, matrixOfQuat, mul, transpose } from '../../core/reference.js';

// The matrix-average widget alone on its page: R₁ = I, R₂ a twist of θ about x. The average, its determinant and its
// distance to the orthogonal matrices are recomputed here from Rx (tests/core/reference.js); the dual-quaternion blend
// of two rotations about one axis is the normalized weighted sum of their quaternions, a turn of
// 2 atan2((1 − w) sin(θ/2), w + (1 − w) cos(θ/2)) about that axis.

const NAME = 'matrix-average';
const bed = widgetTestbed(NAME, {});
const open = bed.open;
const rad = (d) => (d * PI) / 180;
const det3 = (m) =>
  m[0] * (m[4] * m[8] - m[5] * m[7]) -
  m[1] * (m[3] * m[8] - m[5] * m[6]) +
  m[2] * (m[3] * m[7] - m[4] * m[6]);
const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

function expectReference(v) {
  const theta = rad(v.angleDeg);
  const w = v.w;
  const M = Rx(theta).map((c, i) => w * IDENTITY[i] + (1 - w) * c);
  expectClose(v.average, M);
  expect(v.det).toBeCloseTo(det3(M), 12);
  // the closed form: det = w² + 2w(1 − w) cos θ + (1 − w)²
  expect(v.det).toBeCloseTo(w * w + 2 * w * (1 - w) * Math.cos(theta) + (1 - w) ** 2, 12);
  const defect = mul(transpose(M), M).map((c, i) => c - IDENTITY[i]);
  expect(v.orthogonalityError).toBeCloseTo(Math.hypot(...defect), 12);
  expectClose(
    v.lengths,
    [0, 1, 2].map((c) => Math.hypot(M[c], M[3 + c], M[6 + c])),
  );
  const half = theta / 2;
  const sum = [w + (1 - w) * Math.cos(half), (1 - w) * Math.sin(half), 0, 0];
  const q = sum.map((c) => c / Math.hypot(...sum));
  expectClose(v.dlbQuat, q);
  expectClose(v.dlb, matrixOfQuat(q));
  expect(v.dlbDet).toBeCloseTo(1, 12);
  expect(v.dlbError).toBeLessThan(1e-12);
  expect(v.dlbAngle).toBeCloseTo(2 * Math.atan2((1 - w) * Math.sin(half), w + (1 - w) * Math.cos(half)), 12);
  expect(Math.abs(v.detAtHalfTurn)).toBeLessThan(1e-12);
  expect(v.answer).toBe('zero');
}

describe('the matrix-average widget', () => {
  it('hides the numbers until the guess; the half-turn at w = ½ flattens the average to a line, DLB stays a rotation', async () => {
    const { page, errors, widget, canvas } = await open();
    const numbers = widget.locator('.average-numbers');
    const prediction = widget.locator('[data-prediction="half-turn-det"]');
    expect(await numbers.isVisible()).toBe(false);
    await prediction.locator('button[data-value="zero"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await numbers.isVisible()).toBe(true);
    let v = await json(numbers);
    expect(v.angleDeg).toBe(120);
    expectReference(v);
    expect(v.det).toBeCloseTo(0.25, 12); // ¼ + ½ cos 120° + ¼

    const before = await canvasPixels(canvas);
    await field(widget, 'twist').fill('180');
    v = await json(numbers);
    expect(v.angleDeg).toBe(180);
    expectReference(v);
    expectClose(v.lengths, [1, 0, 0]);
    expect(await widget.locator('[data-readout="lbs"]').textContent()).toContain('det M = 0,0000');
    expect(await widget.locator('[data-readout="dlb"]').textContent()).toContain('det = 1,0000');
    expect(await widget.locator('[data-readout="dlb"]').textContent()).toContain('90,00°');
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'the frames move').not.toBe(before.digest);

    await widget.locator('[data-input="w"]').fill('20');
    v = await json(numbers);
    expect(v.w).toBe(0.2);
    expectReference(v);
    expect(JSON.parse(await widget.locator('[data-matrix="lbs"] table').getAttribute('data-values'))).toEqual(
      v.average,
    );
    expect(await lastSaved(page)).toEqual({ angle: 180, w: 0.2, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a wrong guess is told so; at w = 1 the average is the first bone', async () => {
    const { page, errors, widget } = await open({ props: { angle: 90, w: 1 } });
    await widget.locator('[data-prediction="half-turn-det"] button[data-value="half"]').click();
    expect(await widget.locator('[data-prediction="half-turn-det"]').getAttribute('data-correct')).toBe(
      'false',
    );
    const v = await json(widget.locator('.average-numbers'));
    expectReference(v);
    expectClose(v.average, IDENTITY);
    expect(v.orthogonalityError).toBeCloseTo(0, 12);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open({ props: { angle: 180, w: 0.5 } });
    await opened.widget.locator('[data-prediction="half-turn-det"] button[data-value="zero"]').click();
    return opened;
  }, NAME);
});
