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

// The gimbal-rig widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'gimbal-rig';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = {
  sequence: 'ZYZ',
  seeAlso: {
    text: {
      fr: 'La singularit\u00e9 est celle des angles, pas de l\u2019orientation : les quaternions n\u2019en ont pas. Voir',
      en: 'The singularity belongs to the angles, not to the orientation: quaternions have none. See',
    },
    pointers: [{ lesson: 'quaternions' }],
  },
};
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('step 6, gimbal-lock: the rig', () => {
  it('locks at θ = 0: coplanar rings, Rz(φ + ψ), φ and ψ the same motion, the read-back flags gimbalLock', async () => {
    const { page, errors, widget, canvas } = await open();
    const matrix = widget.locator('table.matrix');
    const readback = widget.locator('.readback');
    await setAngle(widget, 'angle-1', 30);
    await setAngle(widget, 'angle-3', 40);
    await setAngle(widget, 'angle-2', 40);
    expect(await widget.getAttribute('data-lock')).toBe('free');
    expect(await readback.getAttribute('data-gimbal-lock')).toBe('false');
    const before = await canvasPixels(canvas);

    await widget.locator('[data-angle="angle-2"] input[type=range]').focus();
    for (let i = 0; i < 40; i++) await page.keyboard.press('ArrowLeft');
    expect((await anglesOf(widget))[1]).toBe(0);
    expect(await widget.getAttribute('data-lock')).toBe('locked');
    expect(await readback.getAttribute('data-gimbal-lock')).toBe('true');
    expect(await widget.locator('[data-readout=gimbalLock]').textContent()).toBe('true');
    expectClose(await json(matrix), core.rotationZ(deg(70)));
    const read = core.eulerFromMatrix(
      'ZYZ',
      'intrinsic',
      core.matrixFromEuler('ZYZ', 'intrinsic', [30, 0, 40].map(deg)),
    );
    expectClose(await json(readback, 'data-angles'), read.angles);
    expectSameAngles(core, read.angles, [70, 0, 0]);
    expect(await widget.locator('[data-readout=collapsed]').textContent()).toMatch(/φ\s*\+\s*ψ/);
    await pictureChanges(canvas, before);

    // (30°, 0, 40°) and (50°, 0, 20°): φ and ψ make the same motion, only the sum counts
    const locked = await json(matrix);
    await setAngle(widget, 'angle-1', 50);
    await setAngle(widget, 'angle-3', 20);
    expectClose(await json(matrix), locked);

    // near the lock, a 0.2° nudge about x₀ makes φ and ψ jump (the prose's numbers)
    await setAngle(widget, 'angle-1', 30);
    await setAngle(widget, 'angle-3', 40);
    await setAngle(widget, 'angle-2', 0.1);
    expect(await widget.getAttribute('data-lock')).toBe('near');
    await widget.locator('input[name=nudge]').check();
    const nudged = core.eulerFromMatrix(
      'ZYZ',
      'intrinsic',
      core.matMul(core.rotationX(deg(0.2)), core.matrixFromEuler('ZYZ', 'intrinsic', [30, 0.1, 40].map(deg))),
    );
    expectClose(await json(readback, 'data-angles'), nudged.angles);
    expect(await widget.locator('[data-readout=angles]').textContent()).toBe('(−60° ; 0,17° ; 130°)');
    await widget.locator('input[name=nudge]').uncheck();

    // a Tait–Bryan rig locks at 90°
    await widget.locator('select[name=sequence]').selectOption('ZYX');
    await setAngle(widget, 'angle-2', 90);
    expect(await widget.getAttribute('data-lock')).toBe('locked');
    expect(await widget.locator('.pointer .lesson-pointer').textContent()).toMatch(/Quaternions/);
    await widget.locator('select[name=sequence]').selectOption('ZYZ');
    await setAngle(widget, 'angle-2', 0);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});

describe('the gimbal-rig in English', () => {
  it('names the lock in English, and shows the lesson’s closing pointer', async () => {
    const props = {
      ...PROPS,
      seeAlso: { text: { fr: 'Voir', en: 'See' }, pointers: [{ lesson: 'quaternions' }] },
    };
    const { page, errors, widget } = await open({ props, lang: 'en' });
    await setAngle(widget, 'angle-2', 0);
    expect(await widget.locator('[data-readout=lock]').textContent()).toMatch(
      /^Gimbal lock: the rings z and z″/,
    );
    expect(await widget.locator('[data-readout=pointer]').textContent()).toMatch(/^See Quaternions/);
    expect(errors).toEqual([]);
    await page.close();
  });
});
