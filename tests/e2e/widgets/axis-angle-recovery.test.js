import { describe, expect, it } from 'vitest';
import { expectClose, itFitsBothSizesAndLanguages, json, lastSaved, widgetTestbed } from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The axis-angle-recovery widget alone on its page: both recipes from the core on presets built by the core and on a
// typed matrix; the readouts compared with the core in node, the errors with the true angles.

const NAME = 'axis-angle-recovery';
const PROPS = { axis: [1, 2, 2], preset: 'generic' };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const values = (widget) => json(widget.locator('.recovery-results'));
const prediction = (widget) => widget.locator('[data-prediction="worse-recipe"]');
const u = [1 / 3, 2 / 3, 2 / 3];

function expectReadings(v) {
  const trace = core.axisAngleByTrace(v.matrix);
  const atan2 = core.axisAngleByAtan2(v.matrix);
  expect(v.readings.trace.angle).toBe(trace.angle);
  expect(v.readings.trace.axisDefined).toBe(trace.axisDefined);
  expectClose(v.readings.trace.axis, trace.axis);
  expect(v.readings.atan2.angle).toBe(atan2.angle);
  expectClose(v.readings.atan2.axis, atan2.axis);
}

describe('the axis-angle-recovery widget', () => {
  it('hides the results until the guess; at 60° both recipes agree with the truth', async () => {
    const { page, errors, widget } = await open();
    expect(await widget.locator('.recovery-results').isVisible()).toBe(false);
    const v = await values(widget);
    expectClose(v.matrix, core.matrixFromAxisAngle([1, 2, 2], Math.PI / 3));
    expectReadings(v);
    expect(v.readings.trace.error).toBeLessThan(1e-14);
    expect(v.readings.atan2.error).toBeLessThan(1e-14);
    expectClose(v.readings.atan2.axis, u);
    await prediction(widget).locator('button[data-value="trace"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('true');
    expect(await widget.locator('.recovery-results').isVisible()).toBe(true);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('near 0 and near π the acos recipe loses digits and atan2 does not; at π the naive axis is undefined', async () => {
    const { page, errors, widget } = await open();
    await prediction(widget).locator('button[data-value="same"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('false');

    await widget.locator('[data-preset="tiny"]').click();
    let v = await values(widget);
    expectReadings(v);
    expect(v.truth).toBe(1e-7);
    // the lesson says "off by about 1 %" at 10⁻⁷ rad
    expect(v.readings.trace.error).toBeGreaterThan(1e-3);
    expect(v.readings.trace.error).toBeLessThan(5e-2);
    expect(v.readings.atan2.error).toBeLessThan(1e-12);

    await widget.locator('[data-preset="nearHalf"]').click();
    v = await values(widget);
    expectReadings(v);
    expect(v.readings.trace.error).toBeGreaterThan(1e-16);
    expect(Math.abs(v.readings.trace.angle - v.truth)).toBeGreaterThan(1e-10);
    expect(Math.abs(v.readings.atan2.angle - v.truth)).toBeLessThan(1e-12);
    expect(v.readings.atan2.residual).toBeLessThan(1e-12);

    await widget.locator('[data-preset="half"]').click();
    v = await values(widget);
    expectReadings(v);
    expect(v.readings.trace.axisDefined).toBe(false);
    expect(await widget.locator('[data-recipe="trace"] [data-cell="axis"]').textContent()).toContain(
      'non défini',
    );
    // either sign of the axis is right at π
    const a = v.readings.atan2.axis;
    expect(Math.abs(a[0] * u[0] + a[1] * u[1] + a[2] * u[2])).toBeCloseTo(1, 12);
    expect(v.readings.atan2.residual).toBeLessThan(1e-12);
    expect(await lastSaved(page)).toEqual({ axis: [1, 2, 2], preset: 'half' });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('reads a typed matrix, says when it is not a rotation, and never crashes on bad text', async () => {
    const { page, errors, widget } = await open();
    const field = (r, c) => widget.locator(`.matrix-input input[data-r="${r}"][data-c="${c}"]`);
    // Rz(90°), typed
    const Rz = [0, -1, 0, 1, 0, 0, 0, 0, 1];
    for (let i = 0; i < 9; i++) await field(Math.floor(i / 3), i % 3).fill(String(Rz[i]));
    let v = await values(widget);
    expect(v.truth).toBeNull();
    expectClose(v.matrix, Rz);
    expectReadings(v);
    expect(v.readings.atan2.angle).toBeCloseTo(Math.PI / 2, 14);
    expectClose(v.readings.atan2.axis, [0, 0, 1]);
    expect(await widget.locator('[data-readout="defect"]').isVisible()).toBe(false);

    await field(2, 2).fill('2');
    // not a rotation: the core refuses to read it, the widget says so and keeps the last rotation read
    expect(core.rotationDefect([0, -1, 0, 1, 0, 0, 0, 0, 2]).isRotation).toBe(false);
    expect(await widget.locator('[data-readout="defect"]').textContent()).toContain('n’est pas une rotation');
    expect((await values(widget)).matrix).toEqual(Rz);
    await field(0, 0).fill('abc');
    expect(await widget.locator('.matrix-input-error').textContent()).toContain('abc');
    await field(0, 0).fill('0');
    await field(2, 2).fill('1');
    expect(await widget.locator('[data-readout="defect"]').isVisible()).toBe(false);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await prediction(opened.widget).locator('button[data-value="trace"]').click();
    return opened;
  }, NAME);
});
