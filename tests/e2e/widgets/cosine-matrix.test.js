import { describe, expect, it } from 'vitest';
import {
  deg,
  expectClose,
  expectPictureChange,
  field,
  fr,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The cosine-matrix widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'cosine-matrix';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = {};
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('step 3, cosine-form: cosine-matrix', () => {
  it('30° about k₀: focusing entries shows i₀·i₁ = cos 30°, i₀·j₁ = cos 120° = −0.5, k₀·k₁ = 1 (the core’s entries)', async () => {
    const { page, errors, widget, canvas } = await open();
    // frame 1 starts turned by 30° about k₀ (an elementary turn: no Euler angles in lesson 1)
    expect(await widget.locator('.turn-axis select').inputValue()).toBe('z');
    expect(await field(widget, 'turn').inputValue()).toBe('30');
    const R = core.rotationZ(deg(30));
    expectClose(await json(widget.locator('table.matrix')), R);
    const readout = widget.locator('[data-readout="cosine"]');
    const cells = widget.locator('table.matrix td');

    await cells.nth(0).focus();
    expect(await readout.textContent()).toBe(`Ligne 1, colonne 1\u202f: i₀ · i₁ = cos 30,0° = ${fr(R[0])}`);
    expect(fr(R[0])).toBe('0,866');

    await expectPictureChange(canvas, () => page.keyboard.press('ArrowRight'), 'entry (1, 2) chosen');
    expect(await cells.nth(1).evaluate((cell) => cell === document.activeElement)).toBe(true);
    const entry = JSON.parse(await readout.getAttribute('data-entry'));
    expect(entry).toMatchObject({ r: 0, c: 1 });
    expect(entry.value).toBeCloseTo(R[1], 12);
    expect(entry.degrees).toBeCloseTo(120, 9);
    expect(await readout.textContent()).toBe('Ligne 1, colonne 2\u202f: i₀ · j₁ = cos 120,0° = −0,500');

    await cells.nth(8).hover();
    expect(await readout.textContent()).toBe('Ligne 3, colonne 3\u202f: k₀ · k₁ = cos 0,0° = 1,000');
    await cells.nth(3).click();
    expect(await readout.textContent()).toBe(`Ligne 2, colonne 1\u202f: j₀ · i₁ = cos 60,0° = ${fr(R[3])}`);
    expect(await widget.locator('[data-readout="rows"]').textContent()).toContain('j₀ dans le repère 1');

    // a general rotation, chained: another axis keeps R′ = Rz(30°) and turns about i₀, then about j₀; every entry is
    // the cosine of the angle the core finds between the two axes
    await widget.locator('.turn-axis select').selectOption('x');
    await field(widget, 'turn').fill('40');
    await widget.locator('.turn-axis select').selectOption('y');
    await field(widget, 'turn').fill('-25');
    const G = core.matMul(core.rotationY(deg(-25)), core.matMul(core.rotationX(deg(40)), R));
    expectClose(await json(widget.locator('table.matrix')), G);
    expect(await lastSaved(page)).toMatchObject({ axis: 'y', angleDeg: -25 });
    await cells.nth(5).focus();
    const general = JSON.parse(await readout.getAttribute('data-entry'));
    expect(general.value).toBeCloseTo(G[5], 12);
    expect(Math.cos(deg(general.degrees))).toBeCloseTo(G[5], 9);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('cosine-matrix with Euler angles, for a later lesson', () => {
  it('control "euler" turns frame 1 by the sequence’s three angles, as the core builds them', async () => {
    const { page, errors, widget } = await open({
      props: { control: 'euler', sequence: 'ZYX', kind: 'intrinsic', angles: [30, 40, -25] },
    });
    expect(await widget.locator('.turn-axis').count()).toBe(0);
    const E = core.matrixFromEuler('ZYX', 'intrinsic', [deg(30), deg(40), deg(-25)]);
    expectClose(await json(widget.locator('table.matrix')), E);
    await field(widget, 'angle-2').fill('10');
    expectClose(
      await json(widget.locator('table.matrix')),
      core.matrixFromEuler('ZYX', 'intrinsic', [deg(30), deg(10), deg(-25)]),
    );
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
