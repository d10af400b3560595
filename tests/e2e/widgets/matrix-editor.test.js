import { describe, expect, it } from 'vitest';
import { expectPictureChange, itFitsBothSizesAndLanguages, widgetTestbed } from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The matrix-editor widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'matrix-editor';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = {};
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('step 7, is-rotation: matrix-editor', () => {
  it('presets and typed matrices: the core’s verdict, defect and determinant; bad text gets a message', async () => {
    const { page, errors, widget, canvas } = await open();
    const verdict = widget.locator('[data-readout="verdict"]');
    const orthogonality = widget.locator('[data-readout="orthogonality"]');
    const determinant = widget.locator('[data-readout="determinant"]');
    const number = async (locator) => Number(await locator.getAttribute('data-value'));
    expect(await verdict.getAttribute('data-kind')).toBe('rotation');

    const cases = [
      ['reflection', [1, 0, 0, 0, 1, 0, 0, 0, -1], 'reflection'],
      ['shear', [1, 0.5, 0, 0, 1, 0, 0, 0, 1], 'other'],
      ['scaling', [2, 0, 0, 0, 2, 0, 0, 0, 2], 'other'],
      ['rotation', [0, 0, 1, 1, 0, 0, 0, 1, 0], 'rotation'],
    ];
    for (const [preset, m, kind] of cases) {
      await expectPictureChange(canvas, () => widget.locator(`[data-preset="${preset}"]`).click(), preset);
      const defect = core.rotationDefect(m);
      expect(await verdict.getAttribute('data-kind'), preset).toBe(kind);
      expect(await number(orthogonality)).toBeCloseTo(defect.orthogonality, 12);
      expect(await number(determinant)).toBeCloseTo(defect.determinant, 12);
    }
    expect(await number(widget.locator('[data-readout="orthogonality"]'))).toBeCloseTo(0, 12);
    expect(await widget.locator('[data-readout="explain"]').textContent()).toContain('120,0°');

    // the lesson's numbers: 0.75 for the shear, 3√3 for 2I
    await widget.locator('[data-preset="shear"]').click();
    expect(await orthogonality.textContent()).toContain('0,750');
    await widget.locator('[data-preset="scaling"]').click();
    expect(await orthogonality.textContent()).toContain('5,196');
    expect(await determinant.textContent()).toBe('det M = 8,0000');

    // typing: a decimal comma is a number; bad text is refused with a message and the matrix kept
    const cell = (r, c) => widget.locator(`.matrix-grid input[data-r="${r}"][data-c="${c}"]`);
    await widget.locator('[data-preset="identity"]').click();
    await cell(0, 1).fill('0,01');
    const perturbed = [1, 0.01, 0, 0, 1, 0, 0, 0, 1];
    expect(await number(orthogonality)).toBeCloseTo(core.rotationDefect(perturbed).orthogonality, 12);
    expect(await verdict.getAttribute('data-kind')).toBe('other');
    await cell(2, 2).fill('abc');
    const message = widget.locator('.matrix-input-error');
    expect(await message.textContent()).toMatch(
      /^Ligne 3, colonne 3\u202f: «\u202fabc\u202f» n’est pas un nombre\u202f: mot inconnu/,
    );
    expect(await cell(2, 2).getAttribute('aria-invalid')).toBe('true');
    expect(await number(orthogonality)).toBeCloseTo(core.rotationDefect(perturbed).orthogonality, 12);
    await cell(2, 2).fill('');
    expect(await message.textContent()).toContain('case vide');
    // the core's reader, as in the exercises: a thousands separator is refused, √3/2 is a number
    await cell(2, 2).fill('1 000');
    expect(await message.textContent()).toContain(
      'Ligne 3, colonne 3\u202f: «\u202f1 000\u202f»\u202f: un séparateur de milliers',
    );
    await cell(2, 2).fill('√3/2');
    expect(await message.textContent()).toBe('');
    expect(await number(determinant)).toBeCloseTo(
      core.matDeterminant([1, 0.01, 0, 0, 1, 0, 0, 0, Math.sqrt(3) / 2]),
      4,
    );
    await cell(2, 2).fill('-1.0');
    expect(await message.isVisible()).toBe(false);
    expect(await number(determinant)).toBeCloseTo(core.matDeterminant([1, 0.01, 0, 0, 1, 0, 0, 0, -1]), 12);

    // the nearest rotation (for det < 0 the nearest rotation, not the mirror)
    await widget.locator('[data-action="nearest"]').click();
    expect(await verdict.getAttribute('data-kind')).toBe('rotation');
    const nearest = core.nearestRotation([1, 0.01, 0, 0, 1, 0, 0, 0, -1]);
    expect(Number((await cell(0, 0).inputValue()).replace(',', '.'))).toBeCloseTo(nearest[0], 5);

    // a singular matrix: a message, no crash
    await widget.locator('[data-preset="identity"]').click();
    await cell(0, 0).fill('0');
    expect(await verdict.getAttribute('data-kind')).toBe('singular');
    await widget.locator('[data-action="nearest"]').click();
    expect(await widget.locator('[data-readout="action"]').textContent()).toContain('singulière');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
