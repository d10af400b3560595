import { describe, expect, it } from 'vitest';
import { Quaternion } from 'three';
import { canvasPixels } from '../browser.js';
import {
  deg,
  expectClose,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  widgetTestbed,
} from './kit.js';
import { qaxis, qmul } from '../../core/reference.js';

// The turn-towards widget alone on its page: q ← slerp(q, target, f) each frame, with f = k·dt or 1 − e^(−k·dt).
// Its numbers are checked against the closed forms (1 − f)ⁿ θ₀ and e^(−kt) θ₀, against the textbook slerp below
// and against the installed three.js's own Quaternion.slerp run here in node; none of it is the core.

const NAME = 'turn-towards';
const START = [0, 0, 0];
const TARGET = [120, 30, -20];
const bed = widgetTestbed(NAME, { start: START, target: TARGET, rate: 4, fps: 30, time: 0.5 });
const open = bed.open;

const AXES = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
const quatZYX = (angles) =>
  [...'ZYX'].map((axis, i) => qaxis(AXES[axis], deg(angles[i]))).reduce((a, b) => qmul(a, b));
const dot = (a, b) => a.reduce((sum, c, i) => sum + c * b[i], 0);
const Q0 = quatZYX(START);
const QT = quatZYX(TARGET);
/** the angle of the rotation from q₀ to the target, 2 acos |q₀·q_T| */
const THETA0 = 2 * Math.acos(Math.abs(dot(Q0, QT)));
/** the sine formula on the short arc */
const slerp = (a, b0, t) => {
  const b = dot(a, b0) < 0 ? b0.map((c) => -c) : b0;
  const omega = Math.acos(Math.min(1, dot(a, b)));
  return a.map((c, i) => (Math.sin((1 - t) * omega) * c + Math.sin(t * omega) * b[i]) / Math.sin(omega));
};
/** a three.js game loop: head.quaternion.slerp(target, f), once per frame */
const threeLoop = (f, frames) => {
  const q = new Quaternion(Q0[1], Q0[2], Q0[3], Q0[0]);
  const goal = new Quaternion(QT[1], QT[2], QT[3], QT[0]);
  for (let n = 0; n < frames; n++) q.slerp(goal, f);
  return [q.w, q.x, q.y, q.z];
};
const frames = (time, fps) => Math.floor(time * fps + 1e-9);

const values = (widget) => json(widget.locator('.turn-result'));

/** the checks every state passes */
function expectReference(v) {
  const { rate: k, fps, time } = v;
  expect(v.theta0).toBeCloseTo(THETA0, 12);
  expect(v.frames).toBe(frames(time, fps));
  expect(v.factors.naive).toBeCloseTo(k / fps, 15);
  expect(v.factors.damped).toBeCloseTo(1 - Math.exp(-k / fps), 15);
  for (const f of [30, 144]) {
    const n = frames(time, f);
    expect(v.left[f].naive, `naive at ${f} fps`).toBeCloseTo(THETA0 * (1 - k / f) ** n, 9);
    expect(v.left[f].damped, `damped at ${f} fps`).toBeCloseTo(THETA0 * Math.exp((-k * n) / f), 9);
  }
  // the damped turn after n frames is one slerp by 1 − e^(−k n dt); the naive one by 1 − (1 − k dt)ⁿ
  expectClose(v.coreDamped, slerp(Q0, QT, 1 - Math.exp((-k * v.frames) / fps)), 9);
  expectClose(v.coreNaive, slerp(Q0, QT, 1 - (1 - k / fps) ** v.frames), 9);
  // the heads are what three.js's own slerp gives, here as in the page
  expectClose(v.threeNaive, threeLoop(k / fps, v.frames), 12);
  expectClose(v.threeDamped, threeLoop(1 - Math.exp(-k / fps), v.frames), 12);
  // three.js's slerp is the sine formula until q·target ≥ 0.9995, where it lerps and normalizes instead
  const lastStepFrom = (f) => THETA0 * (1 - f) ** Math.max(0, v.frames - 1);
  const lerped =
    v.frames > 0 &&
    Math.min(lastStepFrom(k / fps), lastStepFrom(1 - Math.exp(-k / fps))) < 2 * Math.acos(0.9995);
  expect(v.threeLerped).toBe(lerped);
  expect(v.threeVsCore).toBeLessThan(lerped ? 1e-6 : 1e-12);
  expect(v.continuous).toBeCloseTo(THETA0 * Math.exp(-k * time), 9);
}

describe('the turn-towards widget', () => {
  it('hides the results until the student guesses; the naive turn is ahead at 30 fps, the damped one the same', async () => {
    const { page, errors, widget } = await open();
    const result = widget.locator('.turn-result');
    expect(await result.isVisible()).toBe(false);
    await widget.locator('[data-prediction="frame-rate"] button[data-value="ahead30"]').click();
    expect(await widget.locator('[data-prediction="frame-rate"]').getAttribute('data-correct')).toBe('true');
    expect(await result.isVisible()).toBe(true);
    const v = await values(widget);
    expectReference(v);
    expect(v.answer).toBe('ahead30');
    expect(v.left[30].naive).toBeLessThan(v.left[144].naive);
    expect(v.dampedGap).toBeLessThan(1e-9);
    expect(v.threeLerped).toBe(false);
    // the table prints the angles left, French style
    const cell = widget.locator('[data-row="144"] [data-cell="naive"]');
    expect(await cell.textContent()).toBe(
      `${((v.left[144].naive * 180) / Math.PI).toFixed(2).replace('.', ',')}°`,
    );
    // the plot: frame by frame from the core, 2 s at each rate
    const points = (series) =>
      widget.locator(`[data-plot="angle-left"] [data-series="${series}"]`).getAttribute('points');
    expect((await points('naive-144')).split(' ')).toHaveLength(frames(2, 144) + 1);
    expect((await points('damped-30')).split(' ')).toHaveLength(frames(2, 30) + 1);
    const gaps = widget.locator('[data-plot="gap"] [data-series]');
    expect(await gaps.count()).toBe(4);
    expect(await lastSaved(page)).toEqual({ rate: 4, fps: 30, time: 0.5, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('switches the frame rate and the time: the heads move by frames, the damped angle left never depends on the rate', async () => {
    const { page, errors, widget, canvas } = await open({
      props: { start: START, target: TARGET, rate: 4, fps: 30, time: 0.5, predict: false },
    });
    let before = await canvasPixels(canvas);
    await widget.locator('input[name="fps"][value="144"]').check();
    let v = await values(widget);
    expect(v.fps).toBe(144);
    expect(v.frames).toBe(72);
    expectReference(v);
    expect(await widget.locator('[data-readout="factors"]').textContent()).toContain('1/144');
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'the naive head sits elsewhere').not.toBe(
      before.digest,
    );

    before = await canvasPixels(canvas);
    await widget.locator('[data-input="time"]').fill('1.5');
    v = await values(widget);
    expect(v.time).toBe(1.5);
    expectReference(v);
    expect(v.naiveGap).toBeGreaterThan(1e-3);
    expect(v.dampedGap).toBeLessThan(1e-9);
    // 1.5 s at k = 4: within 3.6° of the target, where three.js's slerp is NLERP, and the page says so
    expect(v.threeLerped).toBe(true);
    expect(v.threeVsCore).toBeGreaterThan(1e-12);
    expect(await widget.locator('[data-readout="nlerp"]').textContent()).toContain('NLERP');
    await canvas.scrollIntoViewIfNeeded();
    expect((await pixelsAfter(canvas, before)).digest, 'the heads turn on').not.toBe(before.digest);

    await widget.locator('input[name="fps"][value="60"]').check();
    await widget.locator('[data-input="rate"]').fill('8');
    v = await values(widget);
    expect(v.rate).toBe(8);
    expect(v.fps).toBe(60);
    expectReference(v);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('carries the step’s goal and comes back as the student left it', async () => {
    const goal = { fr: 'Tourner sans dépendre de la cadence.', en: 'Turn whatever the frame rate.' };
    const { page, errors, widget } = await open({
      props: { goal },
      saved: { rate: 2, fps: 144, time: 1.25, done: true },
    });
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('true');
    // the guess is asked again, but the student's settings are back
    await widget.locator('[data-prediction="frame-rate"] button[data-value="same"]').click();
    const v = await values(widget);
    expect([v.rate, v.fps, v.time]).toEqual([2, 144, 1.25]);
    expectReference(v);
    expect(await widget.locator('[data-prediction="frame-rate"]').getAttribute('data-correct')).toBe('false');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('plays the clock to 2 s', async () => {
    const { page, errors, widget } = await open({ props: { predict: false, time: 1.8 } });
    await widget.locator('[data-action="play"]').click();
    await expect.poll(async () => (await values(widget)).time, { timeout: 20_000 }).toBe(2);
    expectReference(await values(widget));
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="frame-rate"] button[data-value="ahead30"]').click();
    await opened.canvas.scrollIntoViewIfNeeded(); // the screenshots start with the scene drawn
    return opened;
  }, NAME);
});
