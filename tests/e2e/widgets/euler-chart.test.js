import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  deg,
  expectClose,
  field,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  widgetTestbed,
} from './kit.js';
import { qaxis, qmul } from '../../core/reference.js';

// The euler-chart widget alone on its page: Euler angles as coordinates on the ball of rotations. The loop of a
// circle of triples and the surface of a fixed middle angle are recomputed here from textbook quaternions.

const NAME = 'euler-chart';
const PROPS = { sequence: 'ZYZ', kind: 'intrinsic', distanceDeg: 30, outer: [40, 20] };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const UNIT = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
const LOOP = 361;

function eulerQuat(seq, kind, degrees) {
  const factors = [...seq].map((axis, i) => qaxis(UNIT[axis], deg(degrees[i])));
  if (kind === 'extrinsic') factors.reverse();
  return factors.reduce((a, b) => qmul(a, b));
}
/** θu/π of a unit quaternion, θ ∈ [0, π] */
function ballPlace(q) {
  const s = Math.hypot(q[1], q[2], q[3]);
  const sign = q[0] < 0 ? -1 : 1;
  const theta = 2 * Math.atan2(s, Math.abs(q[0]));
  return s === 0 ? [0, 0, 0] : [1, 2, 3].map((i) => (sign * q[i] * theta) / (s * Math.PI));
}
/** the rotation angle between two unit quaternions from the chord |a ∓ b| = 2 sin(α/2), precise near 0 */
function rotationAngle(a, b) {
  const chord = Math.min(...[1, -1].map((s) => Math.hypot(...a.map((c, i) => c - s * b[i]))));
  return 4 * Math.asin(Math.min(1, chord / 2));
}

async function expectReference(widget, { sequence, kind, outer } = PROPS) {
  const v = await json(widget.locator('.chart-results'));
  const family = (tDeg) => [outer[0] + tDeg, v.middle, outer[1] + v.sign * tDeg];
  const loop = Array.from({ length: LOOP }, (_, k) =>
    eulerQuat(sequence, kind, family((360 * k) / (LOOP - 1))),
  );
  v.loop.forEach((place, k) => expectClose(place, ballPlace(loop[k]), 12));
  const spread = Math.max(...loop.map((q) => rotationAngle(loop[0], q)));
  expect(v.spread).toBeCloseTo(spread, 7);
  for (let j = 0; j < 6; j++) {
    const q = eulerQuat(sequence, kind, [-180, v.middle, -180 + (360 * j) / v.grid]);
    expectClose(v.surface.slice(3 * j, 3 * j + 3), ballPlace(q), 12);
  }
  return v;
}

describe('the euler-chart widget', () => {
  it('hides the loop’s size until the guess; at the lock the circle of triples is one rotation', async () => {
    const { page, errors, widget, canvas } = await open();
    const results = widget.locator('.chart-results');
    const prediction = widget.locator('[data-prediction="loop-at-lock"]');
    expect(await results.isVisible()).toBe(false);
    let v = await expectReference(widget);
    // ZYZ: the lock is θ = 0, where Rz(φ)Rz(ψ) depends on φ + ψ only: the circle keeps φ + ψ
    expect(v.middle).toBe(30);
    expect(v.sign).toBe(-1);
    expect(v.spread / deg(1)).toBeGreaterThan(20);
    await prediction.locator('button[data-value="point"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await results.isVisible()).toBe(true);
    expect(await widget.locator('[data-readout="collapsed"]').isVisible()).toBe(false);

    const before = await canvasPixels(canvas);
    await field(widget, 'distance').fill('0');
    v = await expectReference(widget);
    expect(v.spread).toBeLessThan(1e-9);
    // the surface is the line of the turns about z
    for (let j = 0; j < 6; j++) expectClose(v.surface.slice(3 * j, 3 * j + 2), [0, 0], 12);
    expect(await widget.locator('[data-readout="collapsed"]').isVisible()).toBe(true);
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'the surface collapses').not.toBe(before.digest);
    expect(await lastSaved(page)).toEqual({ distanceDeg: 0, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('finds the lock of a Tait–Bryan sequence at 90°; "it keeps its size" is judged wrong', async () => {
    const props = { sequence: 'ZYX', kind: 'intrinsic', distanceDeg: 10, outer: [40, 20] };
    const { page, errors, widget } = await open({ props });
    const prediction = widget.locator('[data-prediction="loop-at-lock"]');
    await prediction.locator('button[data-value="same"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    let v = await expectReference(widget, props);
    expect(v.middle).toBe(80);
    // ZYX at θ = 90°: Rz(φ)Ry(90°)Rx(ψ) depends on φ − ψ only
    expect(v.sign).toBe(1);
    await field(widget, 'distance').fill('0');
    v = await expectReference(widget, props);
    expect(v.spread).toBeLessThan(1e-9);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="loop-at-lock"] button[data-value="point"]').click();
    return opened;
  }, NAME);
});
