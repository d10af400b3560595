import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  deg,
  expectClose,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  setAngle,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The axis-angle-composition widget alone on its page: guess where the axis of R₂R₁ lies, then read it; every number
// is compared with the rotation core in node, and the Gibbs composition with the core's Gibbs vector.

const NAME = 'axis-angle-composition';
const PROPS = { axis1: [1, 0, 0], angle1: 90, axis2: [0, 1, 0], angle2: 90 };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const values = (widget) => json(widget.locator('.revealed'));
const prediction = (widget) => widget.locator('[data-prediction="composed-axis"]');

function expectComposition(v, [axis1, angle1], [axis2, angle2]) {
  const R1 = core.matrixFromAxisAngle(axis1, deg(angle1));
  const R2 = core.matrixFromAxisAngle(axis2, deg(angle2));
  expectClose(v.R21, core.matMul(R2, R1));
  expectClose(v.R12, core.matMul(R1, R2));
  const composed = core.axisAngleFromMatrix(core.matMul(R2, R1));
  expectClose(v.composed.axis, composed.axis);
  expect(v.composed.angle).toBeCloseTo(composed.angle, 12);
}

describe('the axis-angle-composition widget', () => {
  it('Rx(90°) then Ry(90°): 120° about (1, 1, −1)/√3, out of the plane of x and y; the guess “between” is wrong', async () => {
    const { page, errors, widget, canvas } = await open();
    expect(await widget.locator('.revealed').isVisible()).toBe(false);
    const v = await values(widget);
    expectComposition(v, [[1, 0, 0], 90], [[0, 1, 0], 90]);
    expect(v.composed.angle).toBeCloseTo(deg(120), 12);
    expectClose(
      v.composed.axis,
      [1, 1, -1].map((c) => c / Math.sqrt(3)),
    );
    expect(v.places).toEqual(['out']);
    // the other order, Rx(90°) Ry(90°): 120° about (1, 1, 1)/√3 (the previous lesson’s example)
    expectClose(
      v.other.axis,
      [1, 1, 1].map((c) => c / Math.sqrt(3)),
    );
    // Gibbs: (g₂ + g₁ + g₂ × g₁)/(1 − g₂·g₁) is the core's Gibbs vector of R₂R₁, here (1, 1, −1)
    expectClose(v.gibbs.core, core.gibbsVectorFromQuat(core.quatFromMatrix(v.R21)));
    expectClose(v.gibbs.formula, v.gibbs.core, 12);
    expectClose(v.gibbs.core, [1, 1, -1], 12);

    const before = await canvasPixels(canvas);
    await prediction(widget).locator('button[data-value="plane"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('false');
    expect(await widget.locator('[data-readout="result"]').textContent()).toContain('120,00°');
    expect((await pixelsAfter(canvas, before)).digest, 'the composed axis is drawn').not.toBe(before.digest);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('two half turns whose axes are 60° apart make 120° about their common perpendicular', async () => {
    const { page, errors, widget } = await open();
    await widget.locator('[data-preset="halves"]').click();
    const v = await values(widget);
    expectComposition(v, [[1, 0, 0], 180], [[1, Math.sqrt(3), 0], 180]);
    expect(v.composed.angle).toBeCloseTo(deg(120), 12);
    expectClose(v.composed.axis, [0, 0, 1], 12);
    expect(v.gibbs.formula).toBeNull();
    await prediction(widget).locator('button[data-value="out"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('true');
    expect(await widget.locator('[data-readout="gibbs"]').textContent()).toContain('infini');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('about one axis the angles add and the axis stays; typed angles follow the core', async () => {
    const { page, errors, widget } = await open();
    await widget.locator('[data-preset="sameAxis"]').click();
    let v = await values(widget);
    expect(v.composed.angle).toBeCloseTo(deg(120), 12);
    expectClose(v.composed.axis, [1 / 3, 2 / 3, 2 / 3], 12);
    expect(v.places).toEqual(['u1', 'u2']);
    await prediction(widget).locator('button[data-value="u2"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('true');

    await setAngle(widget, 'theta2', -30);
    v = await values(widget);
    expectComposition(v, [[1, 2, 2], 50], [[1, 2, 2], -30]);
    expect(v.composed.angle).toBeCloseTo(deg(20), 12);
    expect(await lastSaved(page)).toEqual({ axis1: [1, 2, 2], angle1: 50, axis2: [1, 2, 2], angle2: -30 });
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await prediction(opened.widget).locator('button[data-value="out"]').click();
    return opened;
  }, NAME);
});
