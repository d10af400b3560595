import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  anglesOf,
  deg,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  setAngle,
  widgetTestbed,
} from './kit.js';
import { diffUpToSign, eulerMatrix, mul, qaxis, qmul, transpose } from '../../core/reference.js';

// The rotation-distance widget alone on its page: two triples of Euler angles, the distance of their rotations and
// the naive distance of the triples. Every number is checked against the textbook formulas of tests/core/reference.js.

const NAME = 'rotation-distance';
const PROPS = { sequence: 'ZYX', kind: 'intrinsic', angles1: [170, 20, 30], angles2: [-170, 20, 30] };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const UNIT = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };

/** the quaternion of an Euler triple: q_A q_B q_C intrinsic, q_C q_B q_A extrinsic */
function eulerQuat(seq, kind, degrees) {
  const factors = [...seq].map((axis, i) => qaxis(UNIT[axis], deg(degrees[i])));
  if (kind === 'extrinsic') factors.reverse();
  return factors.reduce((a, b) => qmul(a, b));
}
/** the rotation angle between two unit quaternions from the chord |a ∓ b| = 2 sin(α/2) */
function rotationAngleOf(a, b) {
  const chord = Math.min(...[1, -1].map((s) => Math.hypot(...a.map((c, i) => c - s * b[i]))));
  return 4 * Math.asin(Math.min(1, chord / 2));
}
/** the angle of R₁ᵀR₂ from its trace: cos θ = (tr − 1)/2 */
function relativeAngle(seq, kind, a1, a2) {
  const m = mul(transpose(eulerMatrix(seq, kind, a1.map(deg))), eulerMatrix(seq, kind, a2.map(deg)));
  return Math.acos(Math.max(-1, Math.min(1, (m[0] + m[4] + m[8] - 1) / 2)));
}

async function expectReference(widget, { sequence, kind } = PROPS) {
  const v = await json(widget.locator('.distance-s3'));
  const boxes = [widget.locator('[data-body="1"]'), widget.locator('[data-body="2"]')];
  const [a1, a2] = [await anglesOf(boxes[0]), await anglesOf(boxes[1])];
  expect(v.angles1).toEqual(a1);
  expect(v.angles2).toEqual(a2);
  expect(diffUpToSign(v.q1, eulerQuat(sequence, kind, a1))).toBeLessThan(1e-12);
  expect(diffUpToSign(v.q2, eulerQuat(sequence, kind, a2))).toBeLessThan(1e-12);
  const angle = relativeAngle(sequence, kind, a1, a2);
  expect(v.geodesic).toBeCloseTo(angle, 9);
  expect(v.relative).toBeCloseTo(angle, 9);
  expect(2 * Math.acos(Math.abs(v.dot))).toBeCloseTo(angle, 7);
  expect(v.naive).toBeCloseTo(Math.hypot(...a1.map((a, i) => a - a2[i])), 12);
  // the arc drawn is half the rotations' angle, towards q₂ or −q₂
  expect(Math.abs(v.arc)).toBeCloseTo(angle / 2, 7);
  return v;
}

describe('the rotation-distance widget', () => {
  it('hides the distance until the student guesses; either side of ±180° the triples are 340° apart, the rotations 20°', async () => {
    const { page, errors, widget, canvas } = await open();
    const s3 = widget.locator('.distance-s3');
    const prediction = widget.locator('[data-prediction="close-or-far"]');
    expect(await s3.isVisible()).toBe(false);
    expect(await prediction.locator('legend').textContent()).toContain('340,0°');
    await prediction.locator('button[data-value="near"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await s3.isVisible()).toBe(true);
    const v = await expectReference(widget);
    expect(v.geodesic / deg(1)).toBeCloseTo(20, 9);
    expect(await widget.locator('[data-readout="ratio"]').textContent()).toContain('17,0');

    // along the geodesic: slerp's rotation at t is t·d from R₁ and (1 − t)·d from R₂
    let before = await canvasPixels(canvas);
    await widget.locator('[data-input="along"]').fill('25');
    const at = await json(s3);
    expect(at.along).toBe(0.25);
    const q1 = eulerQuat('ZYX', 'intrinsic', [170, 20, 30]);
    expect(rotationAngleOf(q1, at.qt)).toBeCloseTo(0.25 * deg(20), 9);
    expect(at.fromFirst).toBeCloseTo(0.25 * deg(20), 9);
    expect(at.toSecond).toBeCloseTo(0.75 * deg(20), 9);
    expect(await widget.locator('[data-input="along"]').getAttribute('aria-valuetext')).toBe('25');
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'the body between appears').not.toBe(before.digest);

    before = await canvasPixels(canvas);
    await setAngle(widget.locator('[data-body="2"]'), 'angle-2', -35);
    await expectReference(widget);
    // the field may have scrolled the scene away, and a scene off screen does not draw: bring it back
    await canvas.scrollIntoViewIfNeeded();
    expect((await pixelsAfter(canvas, before)).digest, 'the second body turns').not.toBe(before.digest);
    expect(await lastSaved(page)).toEqual({ angles1: [170, 20, 30], angles2: [-170, -35, 30], done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('near the lock two triples 85° apart are 2° apart as rotations; a new example asks again', async () => {
    for (const [sequence, kind] of [
      ['ZYX', 'intrinsic'],
      ['ZYZ', 'extrinsic'],
    ]) {
      const { page, errors, widget } = await open({ props: { ...PROPS, sequence, kind } });
      const prediction = widget.locator('[data-prediction="close-or-far"]');
      await prediction.locator('button[data-value="far"]').click();
      expect(await prediction.getAttribute('data-correct')).toBe('false');
      await widget.locator('[data-preset="lock"]').click();
      expect(await prediction.getAttribute('data-state')).toBe('open');
      expect(await widget.locator('.distance-s3').isVisible()).toBe(false);
      await prediction.locator('button[data-value="near"]').click();
      expect(await prediction.getAttribute('data-correct')).toBe('true');
      const v = await expectReference(widget, { sequence, kind });
      expect(v.naive).toBeCloseTo(Math.hypot(60, 0, 60), 9);
      expect(v.geodesic / deg(1)).toBeLessThan(2.1);
      // truly far apart: the rotations too
      await widget.locator('[data-preset="far"]').click();
      await prediction.locator('button[data-value="far"]').click();
      expect(await prediction.getAttribute('data-correct')).toBe('true');
      expect((await expectReference(widget, { sequence, kind })).geodesic / deg(1)).toBeGreaterThan(30);
      expect(errors).toEqual([]);
      await page.close();
    }
  });

  it('says so when the two triples give the same rotation', async () => {
    // ZYX: (a, b, c) and (a + 180°, 180° − b, c + 180°) are the same rotation
    const { page, errors, widget } = await open({
      props: { ...PROPS, angles1: [30, 20, 10], angles2: [-150, 160, -170] },
    });
    await widget.locator('[data-prediction="close-or-far"] button[data-value="near"]').click();
    const v = await expectReference(widget);
    expect(v.geodesic).toBeLessThan(1e-7);
    expect(await widget.locator('[data-readout="ratio"]').textContent()).toContain('même rotation');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="close-or-far"] button[data-value="near"]').click();
    return opened;
  }, NAME);
});
