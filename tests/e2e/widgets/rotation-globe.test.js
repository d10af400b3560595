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
  setAngle,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The rotation-globe widget alone on its page: the slide's globe (North pole the identity, parallels of equal angle,
// meridians of axes) from the points (x, y, w) of q for axes of the plane z = 0. The student guesses where the full
// turn lands, then sees −q and the South pole as the identity. Every readout is compared with the core in node.

const NAME = 'rotation-globe';
const GOAL = { fr: 'Lire l’image de la diapositive.', en: 'Read the slide’s picture.' };
const PROPS = { angle: 90, azimuth: 0, goal: GOAL };
const core = await loadRotationCore();
const TALL = { width: 1280, height: 1500 };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

const valueOf = async (widget, name) => Number((await field(widget, name).inputValue()).replace(',', '.'));

/** checks the widget's values against the core for the angle and azimuth its fields show */
async function expectCoreValues(widget) {
  const values = await json(widget.locator('.revealed'));
  const [angle, azimuth] = [await valueOf(widget, 'theta'), await valueOf(widget, 'azimuth')];
  const u = core.matApply(core.rotationZ(deg(azimuth)), [1, 0, 0]);
  expectClose(values.axis, u);
  const q = core.quatFromAxisAngle(u, deg(angle));
  expectClose(values.q, q);
  expectClose(values.point, [q[1], q[2], q[0]]);
  // independent of the core: the point is on the unit sphere, at θ/2 from the North pole, and q has no z
  expect(Math.hypot(...values.point)).toBeCloseTo(1, 12);
  expect(values.polar).toBeCloseTo(deg(angle) / 2, 12);
  expect(Math.acos(Math.max(-1, Math.min(1, values.point[2])))).toBeCloseTo(deg(angle) / 2, 7);
  expect(values.q[3]).toBe(0);
  expectClose(
    values.minusQ,
    q.map((c) => -c),
  );
  expect(values.gapTwin).toBeCloseTo(0, 12);
  expect(values.other).toBeCloseTo(2 * Math.PI - deg(angle), 12);
  return values;
}

describe('the rotation-globe widget', () => {
  it('puts 90° about x at (0.7071, 0, 0.7071), 45° from the North pole; hides −q until the guess', async () => {
    const { page, errors, widget } = await open();
    expect(await widget.locator('.revealed').isVisible()).toBe(false);
    const values = await expectCoreValues(widget);
    expectClose(values.point, [Math.SQRT1_2, 0, Math.SQRT1_2], 12);
    const text = await widget.locator('[data-readout="point"]').textContent();
    expect(text).toContain('45,00°');
    expect(text).toContain('90,00°');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the full turn lands on the South pole, the identity again: the right guess is praised, −q shown', async () => {
    // a tall window, so that the scene stays on screen (and draws) while the fields below it are used
    const { page, errors, widget } = await open({ viewport: TALL });
    const canvas = widget.locator('canvas').nth(1);
    const prediction = widget.locator('[data-prediction="full-turn"]');
    const before = await canvasPixels(canvas);
    await prediction.locator('button[data-value="south"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await widget.locator('.revealed').isVisible()).toBe(true);
    const after = await pixelsAfter(canvas, before);
    expect(after.digest, '−q is drawn').not.toBe(before.digest);
    let values = await expectCoreValues(widget);
    expectClose(values.full, [-1, 0, 0, 0], 12);
    expect(values.gapFull).toBeCloseTo(0, 12);
    expect(await widget.locator('[data-readout="south"]').textContent()).toContain('0,00°');
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('false');

    // 270° about x: the point (−0.7071, 0.7071, 0) in (w, x, y), the same rotation as 90° about −x at the opposite point
    await setAngle(widget, 'theta', 270);
    values = await expectCoreValues(widget);
    expectClose(values.q, [-Math.SQRT1_2, Math.SQRT1_2, 0, 0], 12);
    expectClose(values.minusQ, core.quatFromAxisAngle([-1, 0, 0], deg(90)), 12);
    expect(await widget.locator('[data-readout="twin"]').textContent()).toContain('90,00°');
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('true');
    expect(await lastSaved(page)).toEqual({ angle: 270, azimuth: 0, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a wrong guess is said to be wrong; another axis moves the point along another meridian', async () => {
    const { page, errors, widget } = await open();
    const prediction = widget.locator('[data-prediction="full-turn"]');
    await prediction.locator('button[data-value="north"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    await setAngle(widget, 'azimuth', 60);
    await setAngle(widget, 'theta', 180);
    const values = await expectCoreValues(widget);
    // a half turn is on the equator: w = 0
    expect(values.point[2]).toBeCloseTo(0, 12);
    expectClose(values.point.slice(0, 2), [0.5, Math.sqrt(3) / 2], 12);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="full-turn"] button[data-value="south"]').click();
    await setAngle(opened.widget, 'theta', 250);
    return opened;
  }, NAME);
});
