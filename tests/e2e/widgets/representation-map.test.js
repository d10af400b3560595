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

// The representation-map widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'representation-map';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = {
  pointers: {
    matrix: [{ lesson: 'frames-cosine' }],
    euler: [
      { step: 'gimbal-lock', text: { fr: 'le blocage de cardan', en: 'gimbal lock' } },
      { step: 'angles-from-matrix', text: { fr: 'relire les angles', en: 'reading the angles back' } },
    ],
    vector: [{ lesson: 'rodrigues' }, { lesson: 'rotation-space' }],
    'axis-angle': [{ lesson: 'rodrigues' }],
    quaternion: [{ lesson: 'quaternions' }],
  },
};
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('step 1, redundancy: the representation map', () => {
  it('shows one rotation in every representation, all from the core, and follows the sliders', async () => {
    const { page, errors, widget, canvas } = await open();
    const before = await canvasPixels(canvas);
    await widget.locator('[data-angle="angle-1"] input[type=range]').focus();
    for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowRight');
    const angles = (await anglesOf(widget)).map(deg);
    const R = core.matrixFromEuler('ZYZ', 'intrinsic', angles);
    expectClose(await json(widget.locator('[data-card=matrix] table.matrix')), R);
    expectClose(
      await json(widget.locator('[data-readout=euler]')),
      core.eulerFromMatrix('ZYZ', 'intrinsic', R).angles,
    );
    expectClose(await json(widget.locator('[data-readout=vector]')), core.rotationVectorFromMatrix(R));
    expectClose(await json(widget.locator('[data-readout=quaternion]')), core.quatFromMatrix(R));
    const axisAngle = await json(widget.locator('[data-readout="axis-angle"]'));
    expectClose(axisAngle.axis, core.axisAngleFromMatrix(R).axis);
    expect(axisAngle.angle).toBeCloseTo(core.axisAngleFromMatrix(R).angle, 12);
    const counts = await widget.locator('.card-count').allTextContents();
    expect(counts[0]).toMatch(/9 nombres − 6 contraintes = 3 degrés de liberté/);
    expect(counts.map((c) => c.match(/^\d/)[0])).toEqual(['9', '3', '3', '4', '4']);
    await pictureChanges(canvas, before);

    // θ = 0 puts the Euler card at its singularity
    await setAngle(widget, 'angle-2', 0);
    expect(await widget.locator('[data-card=euler]').getAttribute('class')).toMatch(/singular/);
    expect(await widget.locator('[data-card=quaternion] .lesson-pointer').textContent()).toMatch(
      /Quaternions/,
    );
    await setAngle(widget, 'angle-2', 45);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
