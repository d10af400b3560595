import { describe, expect, it } from 'vitest';
import { deg, expectClose, itFitsBothSizesAndLanguages, json, lastSaved, widgetTestbed } from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The axis-angle-pairs widget alone on its page: the student forms a second pair (θ′, u′), guesses whether it is the
// same rotation, then sees both matrices and their distance; every number is compared with the core in node.

const NAME = 'axis-angle-pairs';
const PROPS = { axis: [1, 2, 2], angle: 60 };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

/** forms the pair `op`, answers `guess`, and returns the widget's values */
async function tryPair(widget, op, guess) {
  await widget.locator(`[data-op="${op}"]`).click();
  const prediction = widget.locator('[data-prediction="same-rotation"]');
  expect(await widget.locator('.revealed').isVisible(), 'hidden before the guess').toBe(false);
  await prediction.locator(`button[data-value="${guess}"]`).click();
  expect(await widget.locator('.revealed').isVisible()).toBe(true);
  return {
    values: await json(widget.locator('.revealed')),
    correct: await prediction.getAttribute('data-correct'),
  };
}

describe('the axis-angle-pairs widget', () => {
  it('shows the core’s R(θ, u) and, after each guess, the second pair’s matrix and the distance between them', async () => {
    const { page, errors, widget } = await open();
    const start = await json(widget.locator('.revealed'));
    expectClose(start.matrix, core.matrixFromAxisAngle([1, 2, 2], deg(60)));
    expectClose(start.axis, [1 / 3, 2 / 3, 2 / 3]);

    const cases = [
      // op, the honest guess, the second pair, same rotation?
      ['flipBoth', 'same', [-60, [-1, -2, -2]], true],
      ['flipAxis', 'same', [60, [-1, -2, -2]], false],
      ['addTurn', 'same', [420, [1, 2, 2]], true],
      ['subtractTurn', 'different', [-300, [1, 2, 2]], true],
    ];
    for (const [op, guess, [angle2, axis2], same] of cases) {
      const { values, correct } = await tryPair(widget, op, guess);
      expect(values.second.angle).toBe(angle2);
      expect(values.second.axis).toEqual(axis2);
      const R2 = core.matrixFromAxisAngle(axis2, deg(angle2));
      expectClose(values.second.matrix, R2);
      expect(values.distance).toBeCloseTo(core.geodesicAngleMatrices(start.matrix, R2), 12);
      expect(values.same, op).toBe(same);
      expect(correct, op).toBe(String((guess === 'same') === same));
    }
    // R(θ, −u) is the inverse: 2θ = 120° away
    await widget.locator('[data-op="flipAxis"]').click();
    await widget.locator('[data-prediction="same-rotation"] button[data-value="different"]').click();
    expect(await widget.locator('[data-readout="distance"]').textContent()).toContain('120,000°');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('at θ = 180° and θ = 0, flipping the axis alone keeps the rotation', async () => {
    const { page, errors, widget } = await open();
    for (const preset of ['180', '0']) {
      await widget.locator(`[data-preset="${preset}"]`).click();
      const { values, correct } = await tryPair(widget, 'flipAxis', 'same');
      expect(values.same, `θ = ${preset}`).toBe(true);
      expect(values.distance).toBeLessThan(1e-9);
      expect(correct).toBe('true');
      // the half turn is 2uuᵀ − I
      if (preset === '180') {
        const u = [1 / 3, 2 / 3, 2 / 3];
        const expected = [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => 2 * u[r] * u[c] - (r === c ? 1 : 0)));
        expectClose(values.matrix, expected, 12);
      }
    }
    expect(await lastSaved(page)).toEqual({ axis: [1, 2, 2], angle: 0 });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('refuses the zero axis with a message and keeps the last good one', async () => {
    const { page, errors, widget } = await open({ props: { axis: [0, 0, 1], angle: 30 } });
    const start = await json(widget.locator('.revealed'));
    await widget.locator('[data-angle="axis-z"] input[type=text]').fill('0');
    expect(await widget.locator('.axis-input-error').textContent()).toContain('n’est pas un axe');
    expect((await json(widget.locator('.revealed'))).matrix).toEqual(start.matrix);
    await widget.locator('[data-angle="axis-x"] input[type=text]').fill('1');
    const moved = await json(widget.locator('.revealed'));
    expectClose(moved.matrix, core.matrixFromAxisAngle([1, 0, 0], deg(30)));
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-op="flipBoth"]').click();
    await opened.widget.locator('[data-prediction="same-rotation"] button[data-value="same"]').click();
    return opened;
  }, NAME);
});
