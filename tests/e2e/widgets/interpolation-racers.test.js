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
import { PI, qaxis } from '../../core/reference.js';

// The interpolation-racers widget alone on its page: LERP, NLERP and SLERP from 1 to a turn about z. Every number is
// recomputed here from the definitions (the chord, its normalization, the sine formula) and from the closed form of
// NLERP's angular speed, 2 sin Ω / |LERP(t)|² with cos Ω = q₀·q₁ (tests/core/reference.js, not the core).

const NAME = 'interpolation-racers';
const bed = widgetTestbed(NAME, {});
const open = bed.open;
const Z = [0, 0, 1];
const ONE = [1, 0, 0, 0];
const rad = (d) => (d * PI) / 180;
const dot = (a, b) => a.reduce((sum, c, i) => sum + c * b[i], 0);
const lerp = (a, b, s) => a.map((c, i) => (1 - s) * c + s * b[i]);
const norm = (q) => Math.hypot(...q);

function expectReference(v) {
  const theta = rad(v.angleDeg);
  const q1 = qaxis(Z, theta);
  const omega = theta / 2;
  const l = lerp(ONE, q1, v.t);
  expectClose(v.q1, q1);
  expectClose(v.lerp, l);
  expect(v.norm).toBeCloseTo(norm(l), 12);
  expectClose(
    v.nlerp,
    l.map((c) => c / norm(l)),
  );
  const a = Math.sin((1 - v.t) * omega) / Math.sin(omega);
  const b = Math.sin(v.t * omega) / Math.sin(omega);
  expectClose(
    v.slerp,
    lerp(ONE, q1, 0).map((c, i) => a * c + b * q1[i]),
  );
  // the speeds at the sample nearest t, rad per unit t
  const s = Math.round(v.t * 100) / 100;
  const nlerpSpeed = (u) => (2 * Math.sin(omega)) / dot(lerp(ONE, q1, u), lerp(ONE, q1, u));
  expect(v.speedsAtT.nlerp).toBeCloseTo(nlerpSpeed(s), 6);
  expect(v.speedsAtT.lerp).toBeCloseTo(nlerpSpeed(s), 6); // the same rotations as NLERP
  expect(v.speedsAtT.slerp).toBeCloseTo(theta, 6);
  expect(v.slerpMin).toBeCloseTo(theta, 6);
  expect(v.slerpMax).toBeCloseTo(theta, 6);
  expect(v.nlerpMin).toBeCloseTo(2 * Math.sin(omega), 6);
  expect(v.nlerpMax).toBeCloseTo((2 * Math.sin(omega)) / Math.cos(omega / 2) ** 2, 6);
  expect(v.lerpNormMin).toBeCloseTo(Math.cos(omega / 2), 12);
  // NLERP's rotation is at angle atan2(t sin Ω, 1 − t + t cos Ω) on the arc, SLERP's at tΩ: twice the difference apart
  const nlerpArc = Math.atan2(v.t * Math.sin(omega), 1 - v.t + v.t * Math.cos(omega));
  expect(v.gap).toBeCloseTo(2 * Math.abs(nlerpArc - v.t * omega), 7);
  expect(v.ratioAt180).toBeCloseTo(2, 6);
}

// The stereographic projection from −1 (lesson 4), written from its definition p = (x, y, z)/(1 + w).
const stereographic = (q) => q.slice(1).map((c) => c / (1 + q[0]));
const expectPoint = (actual, expected) => expected.forEach((c, i) => expect(actual[i]).toBeCloseTo(c, 9));

/** The projected picture against the definitions: the arc's end, every tick, LERP's norms, the racers' points. */
function expectProjection(drawn, v) {
  const theta = rad(v.angleDeg);
  const omega = theta / 2;
  const q1 = qaxis(Z, theta);
  expectPoint(drawn.end, stereographic(q1));
  // on this arc from 1 a point at the angle α on S³ projects to tan(α/2) along the axis: q₁ to tan(θ/4)
  expect(Math.hypot(...drawn.end)).toBeCloseTo(Math.tan(theta / 4), 12);
  const nlerpAt = (s) => {
    const l = lerp(ONE, q1, s);
    return l.map((c) => c / norm(l));
  };
  const nlerpAngle = (s) => Math.atan2(s * Math.sin(omega), 1 - s + s * Math.cos(omega));
  for (let i = 0; i <= 10; i++) {
    const s = i / 10;
    expectPoint(drawn.ticks.slerp[i], stereographic(qaxis(Z, s * theta)));
    expectPoint(drawn.ticks.nlerp[i], stereographic(nlerpAt(s)));
    // LERP's point divided by its norm is NLERP's: its bead sits on NLERP's tick, at its norm
    expectPoint(drawn.ticks.lerp[i], stereographic(nlerpAt(s)));
    expect(drawn.ticks.lerpNorms[i]).toBeCloseTo(norm(lerp(ONE, q1, s)), 12);
  }
  for (let i = 0; i < 10; i++) {
    expect(drawn.ticks.steps.slerp[i]).toBeCloseTo(theta / 10, 9);
    expect(drawn.ticks.steps.nlerp[i]).toBeCloseTo(2 * (nlerpAngle((i + 1) / 10) - nlerpAngle(i / 10)), 9);
  }
  expectPoint(drawn.current.slerp, stereographic(qaxis(Z, v.t * theta)));
  expectPoint(drawn.current.nlerp, stereographic(nlerpAt(v.t)));
  expectPoint(drawn.current.lerp, stereographic(nlerpAt(v.t)));
  expect(drawn.lerpNorm).toBeCloseTo(norm(lerp(ONE, q1, v.t)), 12);
}

describe('the interpolation-racers widget', () => {
  it('hides the numbers until the student guesses; at 180° NLERP runs from 114.6 to 229.2°/t, ratio 2', async () => {
    const { page, errors, widget, canvas } = await open({ props: { angle: 180, t: 0.5 } });
    const numbers = widget.locator('.racers-numbers');
    const prediction = widget.locator('[data-prediction="nlerp-ratio"]');
    expect(await numbers.isVisible()).toBe(false);
    await prediction.locator('button[data-value="two"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await numbers.isVisible()).toBe(true);
    let v = await json(numbers);
    expectReference(v);
    expect(v.norm).toBeCloseTo(Math.SQRT1_2, 12);
    expect(v.nlerpMax / v.nlerpMin).toBeCloseTo(2, 6);
    const ratio = await widget.locator('[data-readout="ratio"]').textContent();
    expect(ratio).toContain('114,6');
    expect(ratio).toContain('229,2');
    expect(ratio).toContain('180,0');
    expect(await widget.locator('[data-readout="norm"]').textContent()).toContain('0,7071');
    // the chord sags to the middle of the disc's radius 1/√2, the points L, N, S on the slice
    const points = JSON.parse(await widget.locator('[data-circle="slice"]').getAttribute('data-points'));
    const L = points.find((p) => p.name === 'L').at;
    expect(Math.hypot(...L)).toBeCloseTo(Math.SQRT1_2, 12);
    expect(await widget.locator('[data-plot="speed"] [data-series="nlerp"]').count()).toBe(1);
    const projection = widget.locator('.racers-projection');
    expectProjection(await json(projection), v);
    // at 180° SLERP's ticks are 18° apart, NLERP's 12.68° at the ends and 22.62° in the middle; |q| sags to 0.7071
    const ticks = await widget.locator('[data-readout="ticks"]').textContent();
    for (const text of ['18,00°', '12,68°', '22,62°', '0,7071']) expect(ticks).toContain(text);

    const projectionCanvas = projection.locator('canvas');
    await projectionCanvas.scrollIntoViewIfNeeded();
    const projectionBefore = await pixelsAfter(projectionCanvas, { frames: 0 });
    expect(projectionBefore.drawn, 'the projection is drawn').toBeGreaterThan(2000);
    await canvas.scrollIntoViewIfNeeded();
    const before = await canvasPixels(canvas);
    await widget.locator('[data-input="t"]').fill('20');
    v = await json(numbers);
    expect(v.t).toBe(0.2);
    expectReference(v);
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'the racers move').not.toBe(before.digest);
    expectProjection(await json(projection), v);
    await projectionCanvas.scrollIntoViewIfNeeded();
    expect(
      (await pixelsAfter(projectionCanvas, projectionBefore)).digest,
      'the projected racers move',
    ).not.toBe(projectionBefore.digest);
    expect(await lastSaved(page)).toEqual({ angle: 180, t: 0.2, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('at 90° the ratio is 1.17; a wrong guess is told so', async () => {
    const { page, errors, widget } = await open({ props: { angle: 120, t: 0.3 } });
    await widget.locator('[data-prediction="nlerp-ratio"] button[data-value="one"]').click();
    expect(await widget.locator('[data-prediction="nlerp-ratio"]').getAttribute('data-correct')).toBe(
      'false',
    );
    expectReference(await json(widget.locator('.racers-numbers')));
    await field(widget, 'theta').fill('90');
    const v = await json(widget.locator('.racers-numbers'));
    expect(v.angleDeg).toBe(90);
    expectReference(v);
    expect(v.nlerpMax / v.nlerpMin).toBeCloseTo(1 / Math.cos(rad(22.5)) ** 2, 6);
    expect(await widget.locator('[data-readout="ratio"]').textContent()).toContain('1,172');
    expectProjection(await json(widget.locator('.racers-projection')), v);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open({ props: { angle: 180, t: 0.5 } });
    await opened.widget.locator('[data-prediction="nlerp-ratio"] button[data-value="sqrt2"]').click();
    // back to the racers, so that the resizes find them on screen and the screenshots show them drawn
    await opened.canvas.scrollIntoViewIfNeeded();
    return opened;
  }, NAME);
});
