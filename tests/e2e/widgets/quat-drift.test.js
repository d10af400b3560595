import { describe, expect, it } from 'vitest';
import { itFitsBothSizesAndLanguages, json, lastSaved, widgetTestbed } from './kit.js';
import { diffUpToSign, mul, qaxis, transpose } from '../../core/reference.js';

// The quat-drift widget alone on its page: a small rotation composed 10⁵ times in float, the drift plotted, and the
// drifted matrix renormalised two ways; the defects recomputed in node from the widget's matrices, without the core.

const NAME = 'quat-drift';
const PROPS = { axis: [1, 2, 2], stepDeg: 0.5, steps: 100000, renormaliseEvery: 0 };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const values = (widget) => json(widget.locator('.drift-results'));
const prediction = (widget) => widget.locator('[data-prediction="slide-normalisation"]');
const u = [1 / 3, 2 / 3, 2 / 3];
const rad = (d) => (d * Math.PI) / 180;

/** ‖mᵀm − I‖_F, by the reference's own products */
function defect(m) {
  const p = mul(transpose(m), m);
  return Math.hypot(...p.map((x, i) => x - (i % 4 === 0 ? 1 : 0)));
}

describe('the quat-drift widget', () => {
  it('samples the drift along the way; the slide’s R(RᵀR)^(1/2) doubles the defect, R(RᵀR)^(−1/2) removes it', async () => {
    const { page, errors, widget } = await open();
    expect(await widget.locator('.drift-results').isVisible()).toBe(false);
    await prediction(widget).locator('button[data-value="worse"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('true');
    const v = await values(widget);
    const { drift } = v;
    // sampled every ⌈10⁵/100⌉ = 1000 steps, to the last
    expect(drift.steps.at(-1)).toBe(100000);
    for (const n of drift.steps) expect(n % 1000).toBe(0);
    expect(drift.steps.length).toBeGreaterThanOrEqual(100);
    expect(drift.quatNormError).toHaveLength(drift.steps.length);
    // the float result is still near the exact rotation by 10⁵ × 0.5°, and it has drifted off a rotation
    expect(diffUpToSign(drift.quat, qaxis(u, rad(0.5 * 100000)))).toBeLessThan(1e-2);
    const asIs = defect(drift.matrix);
    expect(asIs).toBeGreaterThan(1e-6);
    expect(drift.matrixDefect.at(-1)).toBeCloseTo(asIs, 9);
    expect(v.defects.asIs).toBeCloseTo(asIs, 9);
    // the polar factor is a rotation to rounding; the slide's power 1/2 gives (RᵀR)², about twice the defect
    expect(defect(v.nearest)).toBeLessThan(1e-12);
    expect(defect(v.slide) / asIs).toBeGreaterThan(1.8);
    expect(defect(v.slide) / asIs).toBeLessThan(2.2);
    expect(v.answer).toBe('worse');
    // the quaternion: its norm drifted, and one division brings it back
    const norm = Math.hypot(...drift.quat);
    expect(drift.quatNormError.at(-1)).toBeCloseTo(norm - 1, 6);
    expect(v.defects.quatDivided).toBeLessThan(1e-15);
    expect(await widget.locator('.drift-plot polyline').count()).toBe(2);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('renormalising every 100 compositions keeps both near float rounding; the choices are saved', async () => {
    const { page, errors, widget } = await open();
    const before = (await values(widget)).drift;
    await widget.locator('[data-control="every"]').selectOption('100');
    const { drift } = await values(widget);
    expect(Math.max(...drift.quatNormError.map(Math.abs))).toBeLessThan(1e-6);
    expect(Math.max(...drift.matrixDefect)).toBeLessThan(1e-6);
    expect(drift.matrixDefect.at(-1)).toBeLessThan(before.matrixDefect.at(-1));
    await widget.locator('[data-control="steps"]').selectOption('1000');
    expect((await values(widget)).drift.steps.at(-1)).toBe(1000);
    expect(await lastSaved(page)).toEqual({
      axis: [1, 2, 2],
      stepDeg: 0.5,
      steps: 1000,
      renormaliseEvery: 100,
      done: false,
    });
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await prediction(opened.widget).locator('button[data-value="worse"]').click();
    return opened;
  }, NAME);
});
