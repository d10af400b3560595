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

// The roll-pitch-yaw widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'roll-pitch-yaw';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = {};
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('step 4, roll-pitch-yaw', () => {
  it('is Rz(Φ) Ry(Θ) Rx(Ψ) from the core, and rolling leaves the nose column alone', async () => {
    const { page, errors, widget, canvas } = await open();
    const matrix = widget.locator('table.matrix');
    await setAngle(widget, 'yaw', 90);
    const before = await canvasPixels(canvas);
    const nose = (m) => [m[0], m[3], m[6]];
    const start = await json(matrix);
    await widget.locator('[data-angle="roll"] input[type=range]').focus();
    for (let i = 0; i < 3; i++) await page.keyboard.press('PageUp');
    const [roll, pitch, yaw] = (await anglesOf(widget, ['roll', 'pitch', 'yaw'])).map(deg);
    const R = core.matrixFromEuler('XYZ', 'extrinsic', [roll, pitch, yaw]);
    expectClose(await json(matrix), R);
    expectClose(
      R,
      core.matMul(core.rotationZ(yaw), core.matMul(core.rotationY(pitch), core.rotationX(roll))),
    );
    expectClose(nose(await json(matrix)), nose(start));
    expect(await widget.locator('[data-readout=same]').textContent()).toMatch(/même matrice/);
    await pictureChanges(canvas, before);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
