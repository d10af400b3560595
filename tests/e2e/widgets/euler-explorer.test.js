import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  anglesOf,
  deg,
  expectClose,
  itFitsBothSizesAndLanguages,
  json,
  pictureChanges,
  setAngle,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The euler-explorer widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'euler-explorer';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = { sequence: 'ZYZ', kind: 'intrinsic' };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('step 2, euler-sequences: the Euler explorer', () => {
  it('gives the prose’s ZYZ matrix, and any sequence and kind the student picks', async () => {
    const { page, errors, widget, canvas } = await open();
    const matrix = widget.locator('table.matrix');
    const prose = [-0.1268, -0.7803, 0.6124, 0.9268, 0.1268, 0.3536, -0.3536, 0.6124, 0.7071];
    expectClose(await json(matrix), prose, 4);
    // the third column does not depend on ψ: it is marked, and moving ψ leaves it as it was
    expect(await matrix.locator('td.independent-column').count()).toBe(3);
    expect(await matrix.locator('td[data-c="2"].independent-column').count()).toBe(3);
    const column = (m) => [m[2], m[5], m[8]];
    const start = await json(matrix);
    await widget.locator('[data-angle="angle-3"] input[type=range]').focus();
    await page.keyboard.press('PageUp');
    expectClose(column(await json(matrix)), column(start));

    for (const [sequence, kind] of [
      ['XYZ', 'intrinsic'],
      ['XYZ', 'extrinsic'],
      ['YXY', 'extrinsic'],
    ]) {
      const before = await canvasPixels(canvas);
      await widget.locator('select[name=sequence]').selectOption(sequence);
      await widget.locator(`input[type=radio][value=${kind}]`).check();
      await setAngle(widget, 'angle-1', 25);
      await setAngle(widget, 'angle-2', -40);
      const angles = await anglesOf(widget);
      expectClose(await json(matrix), core.matrixFromEuler(sequence, kind, angles.map(deg)));
      expect(await widget.locator('fieldset.angles legend').textContent()).toContain(sequence);
      await pictureChanges(canvas, before);
    }
    expect(errors).toEqual([]);
    await widget.locator('select[name=sequence]').selectOption('ZYZ');
    await widget.locator('input[type=radio][value=intrinsic]').check();
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
