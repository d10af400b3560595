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
import { qaxis, qconj, qmul } from '../../core/reference.js';

// The quaternion-rotation widget alone on its page: p′ = q p q*, the scalar part of q p, −q, and the rotation about
// a point c. Every number is checked against the textbook products of tests/core/reference.js (not the core) and,
// for the rotation itself, against the rotation matrix of Rodrigues' formula written out here.

const NAME = 'quaternion-rotation';
const PROPS = { angleDeg: 90, axis: [0, 0, 1], point: [1, 0, 1], center: [1, 0, 0], aboutCenter: false };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

const unit = (v) => v.map((c) => c / Math.hypot(...v));
const dot = (a, b) => a.reduce((s, c, i) => s + c * b[i], 0);
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
/** Rodrigues: v cos θ + (u × v) sin θ + u (u·v)(1 − cos θ), u unit */
const rodrigues = (u, theta, v) => {
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  const uxv = cross(u, v);
  return v.map((x, i) => x * c + uxv[i] * s + u[i] * dot(u, v) * (1 - c));
};

const values = (widget) => json(widget.locator('.qrot-negated'));

async function expectReference(widget) {
  const v = await values(widget);
  const u = unit(v.axis);
  const q = qaxis(u, deg(v.angleDeg));
  expectClose(v.q, q, 12);
  expectClose(v.u, u, 12);
  const origin = v.aboutCenter ? v.center : [0, 0, 0];
  const arm = v.point.map((c, i) => c - origin[i]);
  const qp = qmul(q, [0, ...arm]);
  expectClose(v.qp, qp, 12);
  // the scalar part of q p is −sin(θ/2) u·(p − c): zero only for an arm orthogonal to the axis
  expect(v.qp[0]).toBeCloseTo(-Math.sin(deg(v.angleDeg) / 2) * dot(u, arm), 12);
  expectClose(v.qpq, qmul(qp, qconj(q)), 12);
  expect(v.qpq[0]).toBeCloseTo(0, 12);
  const image = rodrigues(u, deg(v.angleDeg), arm).map((c, i) => c + origin[i]);
  expectClose(v.image, image, 12);
  expectClose(v.direct, image, 12);
  expectClose(
    v.minusQ,
    q.map((c) => -c),
    12,
  );
  expectClose(v.minusImage, image, 12);
  return v;
}

describe('the quaternion-rotation widget', () => {
  it('turns p by q p q*, shows the scalar part of q p, hides −q until the guess, then shows it sends p to the same point', async () => {
    const { page, errors, widget, canvas } = await open();
    const hidden = widget.locator('.qrot-negated');
    expect(await hidden.isVisible()).toBe(false);
    let v = await expectReference(widget);
    // the prose's example: p = (1, 0, 1), a quarter turn about z: q p = [−0.7071, (0.7071, 0.7071, 0.7071)], p′ = (0, 1, 1)
    expectClose(v.qp, [-Math.SQRT1_2, Math.SQRT1_2, Math.SQRT1_2, Math.SQRT1_2], 12);
    expectClose(v.image, [0, 1, 1], 12);
    expect(await widget.locator('[data-readout="qp"]').textContent()).toContain('−0,7071');

    const prediction = widget.locator('[data-prediction="minus-q"]');
    await prediction.locator('button[data-value="opposite"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    expect(await hidden.isVisible()).toBe(true);
    await prediction.locator('.prediction-again').click();
    await prediction.locator('button[data-value="same"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    await widget.locator('[data-input="negated"]').check();
    expect((await values(widget)).negated).toBe(true);
    expect(await widget.locator('[data-readout="negated"]').textContent()).toContain('0,0000');

    // a new angle and a non-unit axis: the core normalises it
    const before = await canvasPixels(canvas);
    await field(widget, 'theta').fill('-130');
    await field(widget, 'axis-x').fill('1');
    await field(widget, 'axis-y').fill('2');
    v = await expectReference(widget);
    expect(v.angleDeg).toBe(-130);
    expectClose(v.axis, [1, 2, 1], 12);
    await canvas.scrollIntoViewIfNeeded();
    expect((await pixelsAfter(canvas, before)).digest, 'p′ moves').not.toBe(before.digest);
    expect(await lastSaved(page)).toMatchObject({
      angleDeg: -130,
      axis: [1, 2, 1],
      negated: true,
      done: true,
    });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('turns about a point c: c + q (p − c) q*, c stays in place; a zero axis is refused with a message', async () => {
    const { page, errors, widget } = await open({ props: { ...PROPS, point: [2, 0, 0] } });
    await widget.locator('[data-input="about-center"]').check();
    let v = await expectReference(widget);
    expectClose(v.image, [1, 1, 0], 12); // the prose's example
    await field(widget, 'p-x').fill('1'); // p = c
    v = await expectReference(widget);
    expectClose(v.image, [1, 0, 0], 12);
    for (const c of ['x', 'y', 'z']) await field(widget, `axis-${c}`).fill('0');
    expect(await widget.locator('.axis-input-error').isVisible()).toBe(true);
    v = await expectReference(widget);
    expectClose(v.axis, [0, 0, 1], 12); // the last good axis stays
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="minus-q"] button[data-value="same"]').click();
    return opened;
  }, NAME);
});
