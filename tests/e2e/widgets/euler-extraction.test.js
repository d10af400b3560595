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
  expectSameAngles,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The euler-extraction widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'euler-extraction';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = { sequence: 'ZYZ', kind: 'intrinsic' };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('step 7, angles-from-matrix: reading the angles back', () => {
  it('shows both solutions away from the lock and moves along the family at the lock', async () => {
    const { page, errors, widget, canvas } = await open();
    const readback = widget.locator('.readback');
    const M = (angles) => core.matrixFromEuler('ZYZ', 'intrinsic', angles.map(deg));
    expectSameAngles(core, await json(readback, 'data-angles'), [30, 45, 60]);

    const before = await canvasPixels(canvas);
    await setAngle(widget, 'angle-2', -45);
    const read = core.eulerFromMatrix('ZYZ', 'intrinsic', M([30, -45, 60]));
    expectClose(await json(readback, 'data-angles'), read.angles);
    expectClose(await json(readback, 'data-alternative'), read.alternative);
    expectSameAngles(core, read.angles, [-150, 45, -120]);
    expectSameAngles(core, read.alternative, [30, -45, 60]);
    expect(await widget.locator('[data-readout=angles]').textContent()).toBe('(−150° ; 45° ; −120°)');
    expect(await widget.locator('[data-solution=alternative]').isVisible()).toBe(true);
    await pictureChanges(canvas, before);

    // at the lock: (30°, 0, 40°) reads (70°, 0, 0) and the family slider keeps the matrix
    await setAngle(widget, 'angle-2', 0);
    await setAngle(widget, 'angle-3', 40);
    expect(await readback.getAttribute('data-gimbal-lock')).toBe('true');
    expectSameAngles(core, await json(readback, 'data-angles'), [70, 0, 0]);
    const family = widget.locator('.family');
    expect(await family.isVisible()).toBe(true);
    await widget.locator('[data-angle="free"] input[type=range]').focus();
    for (let i = 0; i < 25; i++) await page.keyboard.press('ArrowRight');
    const member = await json(family, 'data-angles');
    expectSameAngles(core, member, [45, 0, 25]);
    expect(
      core.geodesicAngleMatrices(core.matrixFromEuler('ZYZ', 'intrinsic', member), M([30, 0, 40])),
    ).toBeLessThan(1e-12);
    expect(Number(await family.getAttribute('data-error'))).toBeLessThan(1e-12);

    // ZYX at Θ = 90°: (30°, 90°, 40°) reads back as (−10°, 90°, 0)
    await widget.locator('select[name=sequence]').selectOption('ZYX');
    await setAngle(widget, 'angle-2', 90);
    await setAngle(widget, 'angle-1', 30);
    expectSameAngles(core, await json(readback, 'data-angles'), [-10, 90, 0]);

    // a random rotation: a new matrix, read back by the core
    const shown = await json(widget.locator('table.matrix'));
    await widget.locator('button.random').click();
    const random = await anglesOf(widget);
    const matrix = await json(widget.locator('table.matrix'));
    expect(matrix).not.toEqual(shown);
    expectClose(matrix, core.matrixFromEuler('ZYX', 'intrinsic', random.map(deg)));
    expectClose(
      await json(readback, 'data-angles'),
      core.eulerFromMatrix('ZYX', 'intrinsic', core.matrixFromEuler('ZYX', 'intrinsic', random.map(deg)))
        .angles,
    );
    await widget.locator('select[name=sequence]').selectOption('ZYZ');
    await setAngle(widget, 'angle-1', 30);
    await setAngle(widget, 'angle-2', 0);
    await setAngle(widget, 'angle-3', 40);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
