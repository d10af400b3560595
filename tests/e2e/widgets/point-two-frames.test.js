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

// The point-two-frames widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'point-two-frames';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = { point1: [1, 2, 3] };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('step 4, change-of-frame: point-two-frames', () => {
  it('the frame of step 2 and p¹ = (1, 2, 3) give p⁰ = (3, 1, 2); turning frame 1 changes p¹, not p⁰', async () => {
    const { page, errors, widget, canvas } = await open();
    await expectPictureChange(canvas, () => widget.locator('button.preset').click(), 'preset frame');
    const R = core.matrixFromFrameAxes([0, 1, 0], [0, 0, 1], [1, 0, 0]);
    expectClose(await json(widget.locator('table.matrix')), R);
    for (const [i, value] of ['1', '2', '3'].entries()) await field(widget, `p1-${i + 1}`).fill(value);
    const p0 = await json(widget.locator('[data-readout="p0"]'));
    expectClose(p0, core.matApply(R, [1, 2, 3]));
    expectClose(p0, [3, 1, 2]);
    expect(await widget.locator('[data-readout="p0"]').textContent()).toContain('(3,000 ; 1,000 ; 2,000)');
    expect(await field(widget, 'p0-1').inputValue()).toBe('3');

    // the preset is kept as R′; a turn of 45° about k₀ after it: ⁰R₁ = Rz(45°) R′ (no Euler angles in lesson 1)
    await field(widget, 'turn').fill('45');
    const R2 = core.matMul(core.rotationZ(deg(45)), R);
    expectClose(await json(widget.locator('[data-readout="p0"]')), p0);
    const p1 = await json(widget.locator('[data-readout="p1"]'));
    expectClose(p1, core.matApply(core.matTranspose(R2), p0));
    expect(p1[0]).not.toBeCloseTo(1, 3);

    // and back: typing p⁰ gives p¹ = ⁰R₁ᵀ p⁰
    await field(widget, 'p0-2').fill('-1,5');
    const typed = [p0[0], -1.5, p0[2]];
    expectClose(
      await json(widget.locator('[data-readout="p1"]')),
      core.matApply(core.matTranspose(R2), typed),
    );
    await widget.locator('input[type=radio][value="frame0"]').check();
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('point-two-frames with Euler angles, for a later lesson', () => {
  it('control "euler": the preset is read back as Euler angles, and p⁰ = (3, 1, 2) again', async () => {
    const { page, errors, widget } = await open({ props: { ...PROPS, control: 'euler' } });
    expect(await widget.locator('.turn-axis').count()).toBe(0);
    await widget.locator('button.preset').click();
    const R = core.matrixFromFrameAxes([0, 1, 0], [0, 0, 1], [1, 0, 0]);
    expectClose(await json(widget.locator('table.matrix')), R);
    for (const [i, value] of ['1', '2', '3'].entries()) await field(widget, `p1-${i + 1}`).fill(value);
    expectClose(await json(widget.locator('[data-readout="p0"]')), [3, 1, 2]);
    await field(widget, 'angle-1').fill('45');
    const R2 = core.matrixFromEuler('ZYX', 'intrinsic', [deg(45), 0, deg(90)]);
    expectClose(await json(widget.locator('table.matrix')), R2);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
