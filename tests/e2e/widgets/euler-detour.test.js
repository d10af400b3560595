import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import { itFitsBothSizesAndLanguages, json, lastSaved, pixelsAfter, setAngle, widgetTestbed } from './kit.js';
import { PI, diffUpToSign, qaxis, qmul } from '../../core/reference.js';

// The euler-detour widget alone on its page: the linear interpolation of three intrinsic ZYX angles beside SLERP
// between the same two orientations. Every number is recomputed here from the textbook formulas of
// tests/core/reference.js (quaternions of elementary turns, their product, the slerp sine formula), not the core.

const NAME = 'euler-detour';
const bed = widgetTestbed(NAME, {});
const open = bed.open;
const rad = (d) => (d * PI) / 180;
const dot = (a, b) => a.reduce((sum, c, i) => sum + c * b[i], 0);
/** the angle of the rotation from a to b: 2 acos |a·b| */
const rotationAngle = (a, b) => 2 * Math.acos(Math.min(1, Math.abs(dot(a, b))));
/** intrinsic ZYX: q = q_z(ψ) q_y(θ) q_x(φ) */
const zyx = ([psi, theta, phi]) =>
  qmul(qmul(qaxis([0, 0, 1], rad(psi)), qaxis([0, 1, 0], rad(theta))), qaxis([1, 0, 0], rad(phi)));
const lerpAngles = (a, b, s) => a.map((x, i) => (1 - s) * x + s * b[i]);
/** the length of the angles' path from 0 to `upTo` in `steps` equal steps */
function eulerLength(a, b, upTo, steps) {
  let length = 0;
  for (let k = 1; k <= steps; k++)
    length += rotationAngle(
      zyx(lerpAngles(a, b, (upTo * (k - 1)) / steps)),
      zyx(lerpAngles(a, b, (upTo * k) / steps)),
    );
  return length;
}
/** slerp by the sine formula, after the sign check */
function slerp(q0, q1In, s) {
  const q1 = dot(q0, q1In) < 0 ? q1In.map((c) => -c) : q1In;
  const omega = Math.acos(Math.min(1, dot(q0, q1)));
  if (omega < 1e-9) return q0;
  const a = Math.sin((1 - s) * omega) / Math.sin(omega);
  const b = Math.sin(s * omega) / Math.sin(omega);
  return q0.map((c, i) => a * c + b * q1[i]);
}

const values = (widget) => json(widget.locator('.detour-lengths'));
const setT = (widget, percent) => widget.locator('[data-input="t"]').fill(String(percent));

function expectReference(v) {
  const q0 = zyx(v.angles0);
  const q1 = zyx(v.angles1);
  expect(diffUpToSign(v.q0, q0)).toBeLessThan(1e-12);
  expect(diffUpToSign(v.q1, q1)).toBeLessThan(1e-12);
  expect(diffUpToSign(v.qEuler, zyx(lerpAngles(v.angles0, v.angles1, v.t)))).toBeLessThan(1e-12);
  expect(diffUpToSign(v.qSlerp, slerp(q0, q1, v.t))).toBeLessThan(1e-9);
  expect(v.distance).toBeCloseTo(rotationAngle(q0, q1), 7);
  expect(v.eulerLength).toBeCloseTo(eulerLength(v.angles0, v.angles1, 1, v.steps), 6);
  expect(v.eulerSoFar).toBeCloseTo(
    eulerLength(v.angles0, v.angles1, v.t, Math.max(1, Math.ceil(v.steps * v.t))),
    6,
  );
  expect(v.slerpSoFar).toBeCloseTo(v.t * rotationAngle(q0, q1), 6); // constant speed
  expect(v.gap).toBeCloseTo(rotationAngle(zyx(lerpAngles(v.angles0, v.angles1, v.t)), slerp(q0, q1, v.t)), 6);
}

describe('the euler-detour widget', () => {
  it('hides the lengths until the student guesses; at pitch 60° the angles turn the body by 347.7° for 60°', async () => {
    const { page, errors, widget, canvas } = await open();
    const lengths = widget.locator('.detour-lengths');
    const prediction = widget.locator('[data-prediction="shorter-path"]');
    expect(await lengths.isVisible()).toBe(false);
    await prediction.locator('button[data-value="slerp"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await lengths.isVisible()).toBe(true);
    let v = await values(widget);
    expect(v.angles0).toEqual([-90, 60, 90]);
    expectReference(v);
    expect((v.distance * 180) / PI).toBeCloseTo(60, 9);
    expect((v.eulerLength * 180) / PI).toBeCloseTo(347.7, 1);
    expect(await widget.locator('[data-readout="euler"]').textContent()).toContain('347,7°');

    const before = await canvasPixels(canvas);
    await setT(widget, 25);
    v = await values(widget);
    expect(v.t).toBe(0.25);
    expectReference(v);
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'the bodies move').not.toBe(before.digest);
    expect(await lastSaved(page)).toEqual({
      angles0: [-90, 60, 90],
      angles1: [90, 60, -90],
      t: 0.25,
      done: true,
    });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('near the lock the angles make nearly a full turn for 20°; far from it, the paths are close; a typed angle counts', async () => {
    const { page, errors, widget } = await open();
    await widget.locator('[data-prediction="shorter-path"] button[data-value="same"]').click();
    expect(await widget.locator('[data-prediction="shorter-path"]').getAttribute('data-correct')).toBe(
      'false',
    );
    await widget.locator('[data-preset="lock"]').click();
    let v = await values(widget);
    expect(v.angles0).toEqual([-90, 80, 90]);
    expectReference(v);
    expect((v.distance * 180) / PI).toBeCloseTo(20, 9);
    expect((v.eulerLength * 180) / PI).toBeCloseTo(358.6, 1);

    await widget.locator('[data-preset="far"]').click();
    v = await values(widget);
    expectReference(v);
    expect(v.eulerLength).toBeGreaterThan(v.distance);
    expect(v.eulerLength / v.distance).toBeLessThan(1.2);

    // the start's yaw typed in its field: the same two orientations when both ends are equal, so nothing turns
    await setAngle(widget, 'angle-1', 60);
    await widget.locator('[data-end="0"] [data-angle="angle-3"] input[type=text]').fill('50');
    v = await values(widget);
    expect(v.angles0).toEqual([60, 10, 50]);
    expectReference(v);
    expect(v.distance).toBeLessThan(1e-7);
    expect(v.eulerLength).toBeLessThan(1e-7);
    expect(v.answer).toBe('same');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="shorter-path"] button[data-value="euler"]').click();
    return opened;
  }, NAME);
});
