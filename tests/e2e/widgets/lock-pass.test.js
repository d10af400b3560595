import { describe, expect, it } from 'vitest';
import {
  deg,
  expectPictureChange,
  expectSameAngles,
  field,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The lock-pass widget alone on its page (web/widget.html), driven as a student would. The path is rebuilt here from
// elementary rotations of the core (not from the widget's lock-path.js): for ZYZ the body is Ry(d)·Rx(s), for ZYX
// Ry(90° − d)·Rz(s), s = ω (t − 3 s); the peak rate of φ is then ω / sin d (d/ds atan2(−sin s, sin d cos s) at s = 0).

const NAME = 'lock-pass';
const PROPS = { sequence: 'ZYZ', closestDeg: 5, speedDeg: 30 };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

const nowAngles = (widget) => json(widget.locator('[data-readout="now"]'));
const peakOf = async (widget) =>
  Number(await widget.locator('[data-readout="peak"]').getAttribute('data-peak'));
const setTime = (widget, index) => widget.locator('[data-input="time"]').fill(String(index));

describe('step gimbal-lock, euler-angles: lock-pass', () => {
  it('hides the plots until the guess; φ and ψ race at ω / sin d while the body turns at ω', async () => {
    const { page, errors, widget, canvas } = await open();
    const plots = widget.locator('.lock-plots');
    expect(await plots.getAttribute('data-reveal')).toBe('hidden');
    await expect.poll(() => plots.isVisible()).toBe(false);

    // t = 0: s = −90°, the body is Ry(5°)·Rx(−90°); the widget's angles are the core's, up to whole turns
    expectSameAngles(
      core,
      await nowAngles(widget),
      core
        .eulerFromMatrix('ZYZ', 'intrinsic', core.matMul(core.rotationY(deg(5)), core.rotationX(deg(-90))))
        .angles.map((a) => (a * 180) / Math.PI),
    );
    // halfway (sample 600 of 1200; samples are 5 ms apart), the closest approach: θ = d exactly
    await expectPictureChange(canvas, () => setTime(widget, 600), 't = 3 s');
    const [, theta] = await nowAngles(widget);
    expect(theta).toBeCloseTo(deg(5), 9);

    await widget.locator('.prediction-choice[data-value="fast"]').click();
    expect(await plots.getAttribute('data-reveal')).toBe('shown');
    expect(await widget.locator('.prediction').getAttribute('data-correct')).toBe('true');
    expect(await peakOf(widget)).toBeCloseTo(30 / Math.sin(deg(5)), -1);
    expect(Math.abs((await peakOf(widget)) / (30 / Math.sin(deg(5))) - 1)).toBeLessThan(0.005);
    expect(await widget.locator('[data-plot="rates"] polyline').count()).toBe(3);

    // ten times closer to the lock, about ten times faster (sin 5° / sin 0.5° = 9.97)
    const far = await peakOf(widget);
    await field(widget, 'closest').fill('0,5');
    await expect.poll(() => peakOf(widget)).toBeGreaterThan(9 * far);
    expect(Math.abs((await peakOf(widget)) / (30 / Math.sin(deg(0.5))) - 1)).toBeLessThan(0.05);

    // through the lock: φ jumps by about half a turn between two samples
    await field(widget, 'closest').fill('0');
    await expect.poll(() => peakOf(widget)).toBeGreaterThan(150 / 0.01);
    expect(await widget.locator('[data-readout="peak"]').textContent()).toContain('demi-tour');
    expect(await lastSaved(page)).toMatchObject({ sequence: 'ZYZ', closestDeg: 0, time: 600 });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('ZYX (Tait–Bryan): the lock is at θ = 90°, the path comes within d of it, the body as the core turns it', async () => {
    const { page, errors, widget } = await open({ props: { ...PROPS, predict: false } });
    await widget.locator('[data-choice="sequence"]').selectOption('ZYX');
    await setTime(widget, 600);
    const [, theta] = await nowAngles(widget);
    expect(theta).toBeCloseTo(deg(85), 9);
    await setTime(widget, 800); // s = 30°
    const body = core.matMul(core.rotationY(deg(85)), core.rotationZ(deg(30)));
    expectSameAngles(
      core,
      await nowAngles(widget),
      core.eulerFromMatrix('ZYX', 'intrinsic', body).angles.map((a) => (a * 180) / Math.PI),
    );
    expect(await widget.locator('.lock-plots').getAttribute('data-reveal')).toBe('shown');
    expect(await peakOf(widget)).toBeGreaterThan(5 * 30);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
