import { describe, expect, it } from 'vitest';
import {
  checkSizes,
  deg,
  expectClose,
  expectPictureChange,
  field,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  widgetTestbed,
} from './kit.js';
import { canvasPixels } from '../browser.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The active-passive widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'active-passive';
/** the props the lesson gives it: its defaults, R = Rz(90°) and v = (1, 1, 0) */
const PROPS = {};
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

const R = core.rotationZ(deg(90));

describe('step 4, change-of-frame: active-passive', () => {
  it('asks for the passive coordinates first; R v (the active answer) is named; then frame 1 and Rᵀ v show', async () => {
    const { page, errors, widget } = await open();
    const passive = widget.locator('[data-readout="passive"]');
    await expect.poll(() => passive.isHidden()).toBe(true);
    expect(await field(widget, 'theta').isDisabled()).toBe(true);
    expectClose(await json(widget.locator('table.matrix')), R);
    expectClose(await json(widget.locator('[data-readout="active"]')), core.matApply(R, [1, 1, 0]));
    expectClose(core.matApply(R, [1, 1, 0]), [-1, 1, 0]);
    expect(await widget.locator('.ap-choice').allTextContents()).toEqual([
      '(1 ; 1 ; 0)',
      '(−1 ; 1 ; 0)',
      '(−1 ; −1 ; 0)',
      '(1 ; −1 ; 0)',
    ]);

    const passiveCanvas = widget.locator('.ap-side[data-side="passive"] canvas');
    await expectPictureChange(
      passiveCanvas,
      () => widget.locator('.ap-choice[data-choice="active"]').click(),
      'frame 1 appears on the right',
    );
    const verdict = widget.locator('[data-readout="verdict"]');
    expect(await verdict.getAttribute('data-correct')).toBe('false');
    expect(await verdict.textContent()).toContain('la lecture active');
    const passiveCoordinates = core.matApply(core.matTranspose(R), [1, 1, 0]);
    expectClose(passiveCoordinates, [1, -1, 0]);
    expectClose(await json(verdict), passiveCoordinates);
    expect(await passive.isVisible()).toBe(true);
    expectClose(await json(passive), passiveCoordinates);
    expect(await field(widget, 'theta').isDisabled()).toBe(false);
    expect((await lastSaved(page)).guess).toBe('active');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a right guess; then any rotation and vector: R v on the left, Rᵀ v on the right, Rᵀ = R(−θ)', async () => {
    const { page, errors, widget, canvas } = await open();
    await widget.locator('.ap-choice[data-choice="passive"]').click();
    const verdict = widget.locator('[data-readout="verdict"]');
    await expect.poll(() => verdict.getAttribute('data-correct')).toBe('true');
    expect(await verdict.textContent()).toContain('Juste');

    await expectPictureChange(canvas, () => field(widget, 'theta').fill('-40'), 'θ = −40°');
    await widget.locator('.ap-axis select').selectOption('x');
    for (const [i, value] of ['0,5', '1', '-1,5'].entries()) await field(widget, `v-${i + 1}`).fill(value);
    const M = core.rotationX(deg(-40));
    const v = [0.5, 1, -1.5];
    expectClose(await json(widget.locator('table.matrix')), M);
    expectClose(await json(widget.locator('[data-readout="active"]')), core.matApply(M, v));
    expectClose(
      await json(widget.locator('[data-readout="passive"]')),
      core.matApply(core.matTranspose(M), v),
    );
    expectClose(
      await json(widget.locator('[data-readout="passive"]')),
      core.matApply(core.rotationX(deg(40)), v),
    );
    expect(Number(await widget.locator('[data-readout="inverse"]').getAttribute('data-gap'))).toBeCloseTo(
      0,
      9,
    );
    expect(await widget.locator('[data-readout="inverse"]').textContent()).toContain('Rx(40°)');
    const passiveCanvas = widget.locator('.ap-side[data-side="passive"] canvas');
    const pixels = await canvasPixels(passiveCanvas);
    expect(pixels.drawn / (pixels.width * pixels.height)).toBeGreaterThan(0.01);
    await checkSizes(page, widget, `${NAME}-revealed`);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('keeps a prediction made and the last rotation; skipping shows the answer; other props ask nothing', async () => {
    const { page, errors, widget } = await open({ saved: { guess: 'passive', angleDeg: 30, axis: 'y' } });
    expect(await widget.locator('[data-readout="verdict"]').getAttribute('data-correct')).toBe('true');
    expectClose(await json(widget.locator('table.matrix')), core.rotationY(deg(30)));
    await page.close();

    const skipped = await open();
    await skipped.widget.locator('.ap-skip').click();
    await expect
      .poll(() => skipped.widget.locator('[data-readout="verdict"]').textContent())
      .toMatch(/Réponse\s:\sv¹ = Rᵀ v = \(1 ; −1 ; 0\)/);
    await skipped.page.close();

    // v along the rotation's axis, R v = v: the four choices are not distinct, so nothing is asked
    const other = await open({ props: { vector: [0, 0, 1] } });
    expect(await other.widget.locator('.ap-predict').isHidden()).toBe(true);
    expect(await other.widget.locator('[data-readout="passive"]').isVisible()).toBe(true);
    expect([...errors, ...skipped.errors, ...other.errors]).toEqual([]);
    await other.page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
