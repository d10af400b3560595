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
import { PI, qaxis, qmul } from '../../core/reference.js';

// The shortest-path widget alone on its page: q₀ and ±q₁, mix (q₁ as given) and slerp (sign checked) side by side.
// Every number is checked against the textbook formulas below and tests/core/reference.js, not the core.

const NAME = 'shortest-path';
const ANGLES0 = [-20, 10, 0];
const ANGLES1 = [70, -10, 30];
const bed = widgetTestbed(NAME, { sequence: 'ZYX', kind: 'intrinsic', angles0: ANGLES0, angles1: ANGLES1 });
const open = bed.open;

const AXES = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
/** intrinsic ZYX (a, b, c): q_z(a) q_y(b) q_x(c) */
const quatZYX = (angles) =>
  [...'ZYX'].map((axis, i) => qaxis(AXES[axis], deg(angles[i]))).reduce((a, b) => qmul(a, b));
const dot = (a, b) => a.reduce((sum, c, i) => sum + c * b[i], 0);
/** the sine formula with no sign check (GLM's mix): q₀ sin((1−t)Ω)/sin Ω + q₁ sin(tΩ)/sin Ω, Ω = acos(q₀·q₁) */
const mix = (q0, q1, t) => {
  const omega = Math.acos(dot(q0, q1));
  const a = Math.sin((1 - t) * omega) / Math.sin(omega);
  const b = Math.sin(t * omega) / Math.sin(omega);
  return q0.map((c, i) => a * c + b * q1[i]);
};
/** the same after the check: q₁ negated when q₀·q₁ < 0 */
const slerp = (q0, q1, t) => mix(q0, dot(q0, q1) < 0 ? q1.map((c) => -c) : q1, t);
/** the angle turned from q₀ to q on the path, 2 acos(q₀·q) in [0, 2π] */
const turned = (q0, q) => 2 * Math.acos(Math.max(-1, Math.min(1, dot(q0, q))));

const values = (widget) => json(widget.locator('.path-result'));
const setT = (widget, t) => widget.locator('[data-input="t"]').fill(String(Math.round(t * 100)));

/** the checks every state passes */
function expectReference(v) {
  const q0 = quatZYX(v.angles0);
  const given = quatZYX(v.angles1);
  const q1 = v.flipped ? given.map((c) => -c) : given;
  expectClose(v.q0, q0);
  expectClose(v.q1, q1);
  expect(v.dot).toBeCloseTo(dot(q0, q1), 12);
  expect(v.sameError).toBeLessThan(1e-15);
  const theta = 2 * Math.acos(Math.abs(dot(q0, q1)));
  expect(v.theta).toBeCloseTo(theta, 9);
  expect(v.slerpTotal).toBeCloseTo(theta, 9);
  expect(v.mixTotal).toBeCloseTo(turned(q0, q1), 9);
  expect(v.answer).toBe(dot(q0, q1) < 0 ? 'long' : 'short');
  return { q0, q1, theta };
}

describe('the shortest-path widget', () => {
  it('hides the paths until the student guesses; with q₀·q₁ < 0, mix turns the long way, 360° − θ, and slerp θ', async () => {
    const { page, errors, widget, canvas } = await open();
    const result = widget.locator('.path-result');
    expect(await result.isVisible()).toBe(false);
    // the live dot product is shown before the guess: it is what the guess should be made from
    const dotLine = widget.locator('[data-readout="dot"]');
    expect(await dotLine.getAttribute('data-sign')).toBe('negative');
    expect(await dotLine.textContent()).toContain('< 0');

    await widget.locator('[data-prediction="which-way"] button[data-value="long"]').click();
    expect(await widget.locator('[data-prediction="which-way"]').getAttribute('data-correct')).toBe('true');
    expect(await result.isVisible()).toBe(true);
    let v = await values(widget);
    const { q0, q1, theta } = expectReference(v);
    expect(dot(q0, q1)).toBeLessThan(0);
    expect(v.mixTotal + v.slerpTotal, 'θ and 360° − θ').toBeCloseTo(2 * PI, 9);
    expect(v.mixTotal).toBeGreaterThan(PI);

    const before = await canvasPixels(canvas);
    await setT(widget, 0.5);
    v = await values(widget);
    expectClose(v.mixNow, mix(q0, q1, 0.5));
    expectClose(v.slerpNow, slerp(q0, q1, 0.5));
    expect(v.mixTurned).toBeCloseTo(0.5 * (2 * PI - theta), 9);
    expect(v.slerpTurned).toBeCloseTo(0.5 * theta, 9);
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'the bodies turn').not.toBe(before.digest);

    // at t = 1 both bodies sit on the same orientation, reached the two ways round
    await setT(widget, 1);
    v = await values(widget);
    expectClose(v.mixNow, q1, 9);
    expectClose(
      v.slerpNow,
      q1.map((c) => -c),
      9,
    );
    const mixText = await widget.locator('[data-readout="mix"]').textContent();
    expect(mixText).toContain(`${(360 - (theta * 180) / PI).toFixed(1).replace('.', ',')}°`);
    expect(await widget.locator('[data-readout="sum"]').textContent()).toContain('360,0°');
    expect(await lastSaved(page)).toEqual({ angles1: ANGLES1, flipped: true, t: 1, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('flips the sign of q₁: the same matrix, q₀·q₁ ≥ 0, and mix and slerp then follow one arc', async () => {
    const { page, errors, widget } = await open();
    const flip = widget.locator('[data-action="flip"]');
    expect(await flip.getAttribute('aria-pressed')).toBe('true');
    await flip.click();
    expect(await flip.getAttribute('aria-pressed')).toBe('false');
    expect(await widget.locator('[data-readout="dot"]').getAttribute('data-sign')).toBe('positive');
    await widget.locator('[data-prediction="which-way"] button[data-value="long"]').click();
    expect(await widget.locator('[data-prediction="which-way"]').getAttribute('data-correct')).toBe('false');
    await setT(widget, 0.3);
    let v = await values(widget);
    const { q0, q1, theta } = expectReference(v);
    expect(v.flipped).toBe(false);
    expectClose(v.mixNow, mix(q0, q1, 0.3));
    expectClose(v.slerpNow, v.mixNow);
    expect(v.mixTurned).toBeCloseTo(0.3 * theta, 9);

    // moving q₁ moves the dot product with it
    await setAngle(widget.locator('[data-body="1"]'), 'angle-1', 150);
    v = await values(widget);
    expect(v.angles1).toEqual([150, -10, 30]);
    expectReference(v);
    const text = await widget.locator('[data-readout="dot"]').textContent();
    expect(text).toContain(v.dot.toFixed(4).replace('.', ',').replace('-', '−'));
    expect(errors).toEqual([]);
    await page.close();
  });

  it('says there is nothing to interpolate when q₁ = −q₀, and carries the step’s goal back on return', async () => {
    const goal = { fr: 'Voir les deux chemins.', en: 'See both paths.' };
    let { page, errors, widget } = await open({
      props: { angles0: ANGLES0, angles1: ANGLES0, flipped: true, goal },
    });
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('false');
    await widget.locator('[data-prediction="which-way"] button[data-value="short"]').click();
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('true');
    const v = await values(widget);
    expect(v.dot).toBeCloseTo(-1, 12);
    expect(v.theta).toBeLessThan(1e-7);
    expect(await widget.locator('[data-readout="mix"]').textContent()).toContain('q₁ = ±q₀');
    expect(errors).toEqual([]);
    await page.close();
    ({ page, errors, widget } = await open({
      props: { goal },
      saved: { angles1: [10, 20, 30], flipped: false, t: 0.4, done: true },
    }));
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('true');
    const restored = await values(widget);
    expect(restored.angles1).toEqual([10, 20, 30]);
    expect(restored.flipped).toBe(false);
    expect(restored.t).toBe(0.4);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('plays t from 0 to 1', async () => {
    const { page, errors, widget } = await open({ props: { predict: false, t: 0.9 } });
    expect(await widget.locator('.path-result').isVisible()).toBe(true);
    await widget.locator('[data-action="play"]').click();
    await expect.poll(async () => (await values(widget)).t, { timeout: 20_000 }).toBe(1);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open({ props: { t: 0.4 } });
    await opened.widget.locator('[data-prediction="which-way"] button[data-value="long"]').click();
    await opened.canvas.scrollIntoViewIfNeeded(); // the screenshots start with the scene drawn
    return opened;
  }, NAME);
});
