import { describe, expect, it } from 'vitest';
import { expectPictureChange, fr, itFitsBothSizesAndLanguages, widgetTestbed } from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The frame-handedness widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'frame-handedness';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = {};
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('step 1, points-frames: frame-handedness', () => {
  it('flips one axis: x × y (from the core) points against z, the frame reads left-handed; two flips: right-handed', async () => {
    const { page, errors, widget, canvas } = await open();
    const handedness = widget.locator('[data-readout="handedness"]');
    const cross = widget.locator('[data-readout="cross"]');
    expect(await handedness.getAttribute('data-handed')).toBe('right');
    expect(await handedness.textContent()).toContain('direct');
    expect(await cross.textContent()).toBe('x × y = (0 ; 0 ; 1) = z');

    await expectPictureChange(canvas, () => widget.locator('input[data-axis="z"]').check(), 'flip z');
    const z = [0, 0, -1];
    const crossXY = core.matApply(core.crossMatrix([1, 0, 0]), [0, 1, 0]);
    const det = core.matDeterminant(core.matrixFromFrameAxes([1, 0, 0], [0, 1, 0], z));
    expect(det).toBeCloseTo(-1, 12);
    expect(await cross.textContent()).toBe(`x × y = (0 ; 0 ; ${fr(crossXY[2], 0)}) = −z`);
    expect(await handedness.getAttribute('data-handed')).toBe('left');
    expect(await handedness.textContent()).toBe(`Repère indirect (main gauche)\u202f: det = ${fr(det, 0)}`);
    expect(await widget.locator('[data-readout="flips"]').textContent()).toContain('miroir');

    // a second flip, from the keyboard: right-handed again (a half-turn about the third axis, x)
    await widget.locator('input[data-axis="y"]').focus();
    await page.keyboard.press('Space');
    expect(await widget.locator('input[data-axis="y"]').isChecked()).toBe(true);
    expect(await handedness.getAttribute('data-handed')).toBe('right');
    expect(await widget.locator('[data-readout="flips"]').textContent()).toContain('demi-tour autour de x');
    expect(await cross.textContent()).toBe('x × y = (0 ; 0 ; −1) = z');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
