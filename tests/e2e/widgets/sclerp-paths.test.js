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
import { PI, Rz, apply } from '../../core/reference.js';

// The sclerp-paths widget alone on its page: the first pose is (I, t₀), the second (Rz(θ), t₁). The motion from one
// to the other is a screw about a vertical line through c, where (I − Rz(θ)) c = t₁ − Rz(θ) t₀ across z, sliding by
// d = (t₁ − t₀)·z; ScLERP at t is the screw of tθ and t d, p ↦ Rz(tθ)(p − c) + c + t d z, applied to the first
// pose; SLERP + LERP turns by Rz(tθ) and moves the origin to (1 − t) t₀ + t t₁. All of it is written out here,
// independently of the core.

const NAME = 'sclerp-paths';
const bed = widgetTestbed(NAME, {});
const open = bed.open;
const rad = (d) => (d * PI) / 180;
const T0 = [-1.2, -0.4, -0.3];
const POINT = [0.4, 0, 0];
const add = (a, b) => a.map((c, i) => c + b[i]);
const sub = (a, b) => a.map((c, i) => c - b[i]);
const scale = (a, s) => a.map((c) => c * s);

/** the screw of the motion (I, t₀) → (Rz(θ), t₁): the foot c of its axis on z = 0, and its slide */
function screwOf(theta, t1) {
  const tau = sub(t1, apply(Rz(theta), T0));
  // (I − Rz(θ)) restricted to the plane z = 0, inverted by Cramer's rule
  const [a, b, c, d] = [1 - Math.cos(theta), Math.sin(theta), -Math.sin(theta), 1 - Math.cos(theta)];
  const det = a * d - b * c;
  return { foot: [(d * tau[0] - b * tau[1]) / det, (a * tau[1] - c * tau[0]) / det, 0], slide: tau[2] };
}

function expectReference(v) {
  const theta = rad(v.angle1);
  const s = v.t;
  const { foot, slide } = screwOf(theta, v.translation1);
  const turn = Rz(s * theta);
  const screwAt = (x) => add(add(apply(turn, sub(x, foot)), foot), [0, 0, s * slide]);
  expectClose(v.at.sclerp.origin, screwAt(T0), 10);
  expectClose(v.at.sclerp.point, screwAt(add(POINT, T0)), 10);
  const lerped = add(scale(T0, 1 - s), scale(v.translation1, s));
  expectClose(v.at.separate.origin, lerped, 10);
  expectClose(v.at.separate.point, add(apply(turn, POINT), lerped), 10);
  const gap = Math.hypot(...sub(screwAt(T0), lerped));
  expect(v.gap).toBeCloseTo(gap, 10);
  expect(v.originGap).toBeCloseTo(gap, 10); // one rotation at t for both: one gap for every point
  // the screw axis: vertical through c, the turn θ, the slide d
  expect(v.screw.angle).toBeCloseTo(Math.abs(theta), 10);
  expectClose(v.screw.direction, [0, 0, Math.sign(theta)], 10);
  expectClose(v.screw.point.slice(0, 2), foot.slice(0, 2), 10);
  expect(v.screw.slide).toBeCloseTo(Math.sign(theta) * slide, 10);
}

describe('the sclerp-paths widget', () => {
  it('hides the gaps until the guess; ScLERP screws about the axis, SLERP + LERP does not, they meet only at the ends', async () => {
    const { page, errors, widget, canvas } = await open();
    const numbers = widget.locator('.paths-numbers');
    const prediction = widget.locator('[data-prediction="paths-meet"]');
    expect(await numbers.isVisible()).toBe(false);
    expect(await widget.locator('[data-readout="axis"]').textContent()).toContain('150,0°');
    await prediction.locator('button[data-value="never"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await numbers.isVisible()).toBe(true);
    let v = await json(numbers);
    expect(v.verdict).toBe('never');
    expectReference(v);
    expect(v.leastInterior).toBeGreaterThan(1e-3);

    const before = await canvasPixels(canvas);
    for (const hundredths of [20, 90, 0]) {
      await widget.locator('[data-input="t"]').fill(String(hundredths));
      v = await json(numbers);
      expect(v.t).toBe(hundredths / 100);
      expectReference(v);
    }
    expect(v.gap).toBeCloseTo(0, 12); // the two paths leave from the same pose
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'the bodies move').not.toBe(before.digest);

    await field(widget, 'angle-1').fill('-90');
    await widget.locator('[data-input="t"]').fill('50');
    v = await json(numbers);
    expect(v.angle1).toBe(-90);
    expectReference(v);
    expect(await lastSaved(page)).toEqual({ angle1: -90, translation1: [1.2, 0.4, 0.5], t: 0.5, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('slid along the axis through the origin, the two paths are one helix; a wrong guess is told so', async () => {
    const { page, errors, widget } = await open({ props: { t: 0.3 } });
    await widget.locator('[data-preset="slide"]').click();
    await widget.locator('[data-prediction="paths-meet"] button[data-value="middle"]').click();
    expect(await widget.locator('[data-prediction="paths-meet"]').getAttribute('data-correct')).toBe('false');
    const v = await json(widget.locator('.paths-numbers'));
    expectClose(v.translation1, [-1.2, -0.4, 0.9], 12);
    expectReference(v);
    expect(v.verdict).toBe('always');
    expect(v.widestGap).toBeLessThan(1e-9);
    expectClose(v.at.sclerp.point, v.at.separate.point, 10);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="paths-meet"] button[data-value="never"]').click();
    return opened;
  }, NAME);
});
