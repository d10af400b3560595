import { describe, expect, it } from 'vitest';
import {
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

// The inverse-transpose widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'inverse-transpose';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = {};
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('step 5, inverse-transpose: inverse-transpose', () => {
  it('swapping the frames shows ¹R₀ = ⁰R₁ᵀ, and ⁰R₁ᵀ ⁰R₁ stays I whatever the turn', async () => {
    const { page, errors, widget, canvas } = await open();
    // frame 1 starts turned by 30° about k₀ (an elementary turn: no Euler angles in lesson 1)
    const R = core.rotationZ(deg(30));
    expectClose(await json(widget.locator('[data-matrix="direct"] table')), R);
    expect(await widget.locator('[data-matrix="inverse"]').isVisible()).toBe(false);

    const swap = widget.locator('button.swap');
    await expectPictureChange(canvas, () => swap.click(), 'swap the frames');
    expect(await swap.getAttribute('aria-pressed')).toBe('true');
    expect(await widget.locator('[data-matrix="inverse"]').isVisible()).toBe(true);
    expect(await widget.locator('[data-matrix="direct"]').isVisible()).toBe(false);
    const inverse = await json(widget.locator('[data-matrix="inverse"] table'));
    expectClose(inverse, core.matTranspose(R));
    expectClose(inverse, core.rotationZ(deg(-30)));

    // chain a turn about j₀ by the keyboard, then one about i₀ typed: ⁰R₁ = Rx(−70°) Ry(25°) Rz(30°)
    await widget.locator('.turn-axis select').selectOption('y');
    await widget.locator('[data-angle="turn"] input[type=range]').focus();
    for (let i = 0; i < 25; i++) await page.keyboard.press('ArrowRight');
    await widget.locator('.turn-axis select').selectOption('x');
    await field(widget, 'turn').fill('-70');
    const G = core.matMul(core.rotationX(deg(-70)), core.matMul(core.rotationY(deg(25)), R));
    expectClose(await json(widget.locator('[data-matrix="inverse"] table')), core.matTranspose(G));
    const product = await json(widget.locator('[data-matrix="product"] table'));
    expectClose(product, core.matMul(core.matTranspose(G), G));
    expectClose(product, [1, 0, 0, 0, 1, 0, 0, 0, 1], 12);
    expect(await widget.locator('[data-matrix="product"] td').first().textContent()).toBe('1,000');
    expect(await widget.locator('[data-readout="defect"]').textContent()).toMatch(/‖⁰R₁ᵀ ⁰R₁ − I‖ = \d/);

    await page.keyboard.press('Tab'); // keyboard reaches the swap button back
    await swap.focus();
    await page.keyboard.press('Enter');
    expect(await swap.getAttribute('aria-pressed')).toBe('false');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('inverse-transpose: dragging the body', () => {
  it('a sideways drag turns frame 1 about the chosen axis, as the θ slider does; the saved state is the turn', async () => {
    const { page, errors, widget, canvas } = await open();
    const box = await canvas.boundingBox();
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + 40, cy, { steps: 4 });
    await page.mouse.up();
    // half a degree a pixel: 30° + 20°
    expect(Number((await field(widget, 'turn').inputValue()).replace(',', '.'))).toBeCloseTo(50, 5);
    expectClose(await json(widget.locator('[data-matrix="direct"] table')), core.rotationZ(deg(50)));
    expect(await lastSaved(page)).toMatchObject({ axis: 'z', angleDeg: 50, swapped: false });
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('inverse-transpose with Euler angles, for a later lesson', () => {
  it('control "euler" turns frame 1 by the sequence’s angles; the transpose still undoes it', async () => {
    const angles = [30, 25, -70];
    const { page, errors, widget } = await open({ props: { control: 'euler', angles } });
    expect(await widget.locator('.turn-axis').count()).toBe(0);
    const E = core.matrixFromEuler('ZYX', 'intrinsic', angles.map(deg));
    expectClose(await json(widget.locator('[data-matrix="direct"] table')), E);
    expectClose(
      await json(widget.locator('[data-matrix="product"] table')),
      core.matMul(core.matTranspose(E), E),
    );
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
