import { describe, expect, it } from 'vitest';
import {
  deg,
  expectClose,
  expectPictureChange,
  field,
  itFitsBothSizesAndLanguages,
  json,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The order-matters widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'order-matters';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = { first: 'Y', second: 'X', angleDeg: 90 };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('step 6, elementary-rotations: order-matters', () => {
  it('Ry(90°)Rx(90°) sends i₀ to −k₀, Rx(90°)Ry(90°) sends it to j₀ (core.matMul); the angle is the student’s', async () => {
    const { page, errors, widget, canvas } = await open();
    const [left, right] = [widget.locator('[data-side="left"]'), widget.locator('[data-side="right"]')];
    const Rx = core.rotationX(deg(90));
    const Ry = core.rotationY(deg(90));
    expectClose(await json(left.locator('table')), core.matMul(Ry, Rx));
    expectClose(await json(right.locator('table')), core.matMul(Rx, Ry));
    expectClose(await json(left.locator('[data-readout="image"]')), [0, 0, -1]);
    expectClose(await json(right.locator('[data-readout="image"]')), [0, 1, 0]);
    expect(await left.locator('[data-readout="image"]').textContent()).toBe(
      'D’abord x, puis y\u202f: i₀ ↦ (0,000 ; 0,000 ; −1,000)',
    );
    const apart = Number(await widget.locator('[data-readout="difference"]').getAttribute('data-degrees'));
    expect(apart).toBeCloseTo(
      (core.geodesicAngleMatrices(core.matMul(Ry, Rx), core.matMul(Rx, Ry)) * 180) / Math.PI,
      9,
    );

    await expectPictureChange(canvas, () => field(widget, 'theta').fill('45'), 'θ = 45°');
    const [Ax, Ay] = [core.rotationX(deg(45)), core.rotationY(deg(45))];
    expectClose(await json(left.locator('table')), core.matMul(Ay, Ax));
    await expectPictureChange(
      canvas,
      () => widget.locator('.stages input[value="1"]').check(),
      'after the first rotation only',
    );
    await widget.locator('[data-choice="first"]').selectOption('Z');
    expectClose(await json(left.locator('table')), core.matMul(core.rotationZ(deg(45)), Ax));
    await field(widget, 'theta').fill('0,01');
    expect(await widget.locator('[data-readout="difference"]').textContent()).toContain('diffèrent');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
