import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  anglesOf,
  deg,
  expectClose,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  setAngle,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The rotation-axis widget alone on its page: the student guesses which marked point stays put, then sees the axis
// and the circles. Every readout is compared with the rotation core computed here in node.

const NAME = 'rotation-axis';
const PROPS = { sequence: 'ZYZ', kind: 'intrinsic', angles: [30, 45, 60] };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const norm = (v) => Math.hypot(...v);
const minus = (a, b) => a.map((c, i) => c - b[i]);

/** checks the widget's values against the core for the angles its fields show */
async function expectCoreValues(widget) {
  const values = await json(widget.locator('.revealed'));
  const R = core.matrixFromEuler('ZYZ', 'intrinsic', (await anglesOf(widget)).map(deg));
  expectClose(values.matrix, R);
  const { axis, angle } = core.axisAngleFromMatrix(R);
  expectClose(values.axis, axis);
  expect(values.angle).toBeCloseTo(angle, 12);
  values.points.forEach(({ point, image, distance, along }, i) => {
    expectClose(image, core.matApply(R, point));
    // every point keeps its distance to the axis and does not move along it; the one on the axis does not move
    expect(distance[0]).toBeCloseTo(norm(core.matApply(core.crossMatrix(axis), point)), 12);
    expect(distance[1]).toBeCloseTo(distance[0], 12);
    expect(along).toBeCloseTo(0, 12);
    if (i === values.onAxis) expect(norm(minus(image, point))).toBeLessThan(1e-12);
    else expect(norm(minus(image, point))).toBeGreaterThan(0.1);
  });
  return values;
}

describe('the rotation-axis widget', () => {
  it('hides the axis until the student guesses; the right guess is praised and the axis, images and circles appear', async () => {
    const { page, errors, widget, canvas } = await open();
    const revealed = widget.locator('.revealed');
    const prediction = widget.locator('[data-prediction="fixed-point"]');
    expect(await revealed.isVisible()).toBe(false);
    expect(await prediction.getAttribute('data-state')).toBe('open');
    const values = await expectCoreValues(widget);
    // the lesson's example: ZYZ (30°, 45°, 60°) is a turn of about 98.42° about (0.1308, 0.4882, 0.8629)
    expect(values.angle / deg(1)).toBeCloseTo(98.42, 2);
    expectClose(values.axis, [0.1308, 0.4882, 0.8629], 4);

    const before = await canvasPixels(canvas);
    await prediction.locator(`button[data-value="${values.onAxis}"]`).click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await revealed.isVisible()).toBe(true);
    expect(await revealed.locator('[data-readout="axis-angle"]').textContent()).toContain('98,42°');
    const after = await pixelsAfter(canvas, before);
    expect(after.digest, 'the axis and circles are drawn').not.toBe(before.digest);
    // the buttons are spent: a second click changes nothing
    expect(await prediction.locator('button.prediction-choice').first().isDisabled()).toBe(true);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('says so when the guess is wrong, and a new question hides the result and moves the axis point', async () => {
    const { page, errors, widget } = await open();
    const prediction = widget.locator('[data-prediction="fixed-point"]');
    const { onAxis } = await json(widget.locator('.revealed'));
    await prediction.locator(`button[data-value="${(onAxis + 1) % 3}"]`).click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    await prediction.locator('.prediction-again').click();
    expect(await prediction.getAttribute('data-state')).toBe('open');
    expect(await widget.locator('.revealed').isVisible()).toBe(false);
    const next = await expectCoreValues(widget);
    expect(next.onAxis).not.toBe(onAxis);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('follows the Euler angles and a drag of the body, every readout the core’s', async () => {
    const { page, errors, widget, canvas } = await open();
    await widget.locator('[data-prediction="fixed-point"] button[data-value="0"]').click();
    await setAngle(widget, 'angle-2', -70);
    await expectCoreValues(widget);
    expect(await lastSaved(page)).toEqual({ angles: [30, -70, 60] });

    const box = await canvas.boundingBox();
    const start = await anglesOf(widget);
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + 40, cy, { steps: 4 });
    await page.mouse.up();
    const moved = await anglesOf(widget);
    expect(moved[0]).not.toBe(start[0]);
    await expectCoreValues(widget);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('reads the identity as "every point stays, any axis"', async () => {
    const { page, errors, widget } = await open({ props: { ...PROPS, angles: [0, 0, 0] } });
    const prediction = widget.locator('[data-prediction="fixed-point"]');
    await prediction.locator('button[data-value="0"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await widget.locator('[data-readout="axis-angle"]').textContent()).toContain('n’importe quel axe');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="fixed-point"] button[data-value="1"]').click();
    return opened;
  }, NAME);
});
