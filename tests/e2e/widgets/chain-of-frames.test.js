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
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The chain-of-frames widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'chain-of-frames';
/** the props the lesson gives it: its defaults, frame 1 = Rz(90°) in frame 0, frame 2 = Rx(90°) in frame 1, p² = (1, 2, 0) */
const PROPS = {};
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

const R01 = core.rotationZ(deg(90));
const R12 = core.rotationX(deg(90));

describe('step 7, compose-frames: chain-of-frames', () => {
  it('asks where k₂ points before showing frame 2; the wrong order is named; then ⁰R₂ = ⁰R₁ ¹R₂ and p⁰ show', async () => {
    const { page, errors, widget, canvas } = await open();
    const R02 = widget.locator('.matrix-view').nth(2);
    await expect.poll(() => R02.isHidden()).toBe(true);
    expect(await widget.locator('[data-readout="p0"]').isHidden()).toBe(true);
    expect(await field(widget, 'theta-1').isDisabled()).toBe(true);
    expect(await widget.locator('.chain-question').textContent()).toContain('où pointe k₂');
    expectClose(await json(widget.locator('table.matrix').nth(0)), R01);
    expectClose(await json(widget.locator('table.matrix').nth(1)), R12);

    // ¹R₂ ⁰R₁ (0, 0, 1) = −j₀: the guess of the product in the wrong order
    expectClose(core.matApply(core.matMul(R12, R01), [0, 0, 1]), [0, -1, 0]);
    await expectPictureChange(
      canvas,
      () => widget.locator('.chain-guess[data-guess="-y"]').click(),
      'frame 2 and P appear',
    );
    const verdict = widget.locator('[data-readout="verdict"]');
    expect(await verdict.getAttribute('data-correct')).toBe('false');
    expect(await verdict.textContent()).toContain('mauvais ordre');
    expect(await verdict.textContent()).toContain('= i₀');
    expectClose(await json(verdict), core.matApply(core.matMul(R01, R12), [0, 0, 1]));
    expect(await R02.isVisible()).toBe(true);
    const product = core.matMul(R01, R12);
    expectClose(await json(widget.locator('table.matrix').nth(2)), product);
    expectClose(product, core.matrixFromFrameAxes([0, 1, 0], [0, 0, 1], [1, 0, 0]));
    expectClose(await json(widget.locator('[data-readout="p1"]')), [1, 0, 2]);
    expectClose(await json(widget.locator('[data-readout="p0"]')), [0, 1, 2]);
    expect(await field(widget, 'theta-1').isDisabled()).toBe(false);
    expect(await widget.locator('.chain-guess').first().isDisabled()).toBe(true);
    expect((await lastSaved(page)).guess).toBe('-y');
    // a sideways drag of frame 2's body adds to θ₂ (0.5° a pixel), as the slider would
    const box = await canvas.boundingBox();
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + 40, cy, { steps: 4 });
    await page.mouse.up();
    await expect.poll(async () => Number(await field(widget, 'theta-2').inputValue())).toBe(110);
    expectClose(
      await json(widget.locator('table.matrix').nth(2)),
      core.matMul(R01, core.rotationX(deg(110))),
    );

    expect(errors).toEqual([]);
    await page.close();
  });

  it('a right guess; then any turns: the product matches frame 2’s axes, the other order does not', async () => {
    const { page, errors, widget, canvas } = await open();
    await widget.locator('.chain-guess[data-guess="x"]').click();
    const verdict = widget.locator('[data-readout="verdict"]');
    await expect.poll(() => verdict.getAttribute('data-correct')).toBe('true');
    expect(await verdict.textContent()).toContain('Juste');

    await expectPictureChange(canvas, () => field(widget, 'theta-1').fill('30'), 'θ₁ = 30°');
    await expectPictureChange(
      canvas,
      () => widget.locator('select[data-axis="2"]').selectOption('y'),
      'about j₁',
    );
    await field(widget, 'theta-2').fill('-60');
    const A = core.rotationZ(deg(30));
    const B = core.rotationY(deg(-60));
    const product = core.matMul(A, B);
    expectClose(await json(widget.locator('table.matrix').nth(2)), product);
    const check = widget.locator('[data-readout="check"]');
    expect(Number(await check.getAttribute('data-gap'))).toBeCloseTo(0, 9);
    const reversed = (core.geodesicAngleMatrices(core.matMul(B, A), product) * 180) / Math.PI;
    expect(reversed).toBeGreaterThan(1);
    expect(Number(await check.getAttribute('data-reversed'))).toBeCloseTo(reversed, 9);

    for (const [i, value] of ['2', '-1', '0,5'].entries()) await field(widget, `p2-${i + 1}`).fill(value);
    const p2 = [2, -1, 0.5];
    const p1 = core.matApply(B, p2);
    expectClose(await json(widget.locator('[data-readout="p1"]')), p1);
    expectClose(await json(widget.locator('[data-readout="p0"]')), core.matApply(A, p1));
    expectClose(await json(widget.locator('[data-readout="p0"]')), core.matApply(product, p2));

    // about the same axis twice, the turns commute and the widget says so
    await widget.locator('select[data-axis="1"]').selectOption('y');
    await expect.poll(() => check.getAttribute('data-reversed')).toBe('0');
    expect(await check.textContent()).toContain('commutent');
    await checkSizes(page, widget, `${NAME}-revealed`);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a prediction made is kept: reopened with it saved, frame 2 shows at once; bad text changes nothing', async () => {
    const { page, errors, widget } = await open({ saved: { guess: 'x', angle1Deg: 45 } });
    expect(await widget.locator('[data-readout="verdict"]').getAttribute('data-correct')).toBe('true');
    expectClose(
      await json(widget.locator('table.matrix').nth(2)),
      core.matMul(core.rotationZ(deg(45)), core.rotationX(deg(90))),
    );
    const before = await json(widget.locator('[data-readout="p0"]'));
    await field(widget, 'p2-1').fill('abc');
    await expect.poll(() => widget.locator('[data-angle="p2-1"] .angle-error').textContent()).not.toBe('');
    expectClose(await json(widget.locator('[data-readout="p0"]')), before);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('skipping the prediction shows the answer; without an axis answer (props) nothing is asked', async () => {
    const { page, errors, widget } = await open();
    await widget.locator('.chain-skip').click();
    const verdict = widget.locator('[data-readout="verdict"]');
    await expect.poll(() => verdict.textContent()).toMatch(/Réponse\s:\sk₂/);
    expect(await widget.locator('.matrix-view').nth(2).isVisible()).toBe(true);
    await page.close();

    const other = await open({ props: { angle1Deg: 30 } });
    expect(await other.widget.locator('.chain-predict').isHidden()).toBe(true);
    expect(await other.widget.locator('.matrix-view').nth(2).isVisible()).toBe(true);
    expect([...errors, ...other.errors]).toEqual([]);
    await other.page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
