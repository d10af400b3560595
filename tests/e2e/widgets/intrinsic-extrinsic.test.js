import { describe, expect, it } from 'vitest';
import { afterPendingFrames, canvasPixels, waitForFrameAfter } from '../browser.js';
import {
  anglesOf,
  deg,
  expectClose,
  itFitsBothSizesAndLanguages,
  json,
  pictureChanges,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The intrinsic-extrinsic widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'intrinsic-extrinsic';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = { sequence: 'ZYX', angleNames: 'abc' };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('step 3, intrinsic-extrinsic: the same product both ways', () => {
  it('steps both readings from the keyboard and ends in the same orientation', async () => {
    const { page, errors, widget } = await open();
    const [a, b, c] = (await anglesOf(widget)).map(deg);
    const left = widget.locator('[data-side=intrinsic] table.matrix');
    const right = widget.locator('[data-side=extrinsic] table.matrix');
    const canvases = widget.locator('canvas');
    await waitForFrameAfter(canvases.nth(1), 0);
    const player = widget.locator('.step-player');
    const idle = [await canvasPixels(canvases.nth(0)), await canvasPixels(canvases.nth(1))];

    // one step, from the keyboard: intrinsic turned about z by a, extrinsic about the fixed x by c
    await widget.locator('button[data-action=forward]').focus();
    await page.keyboard.press('Enter');
    await page.waitForFunction((el) => el.dataset.progress === '1', await player.elementHandle());
    expectClose(await json(left), core.rotationZ(a));
    expectClose(await json(right), core.rotationX(c));
    const between = widget.locator('[data-readout=between]');
    expect(await between.getAttribute('data-same')).toBe('false');
    await pictureChanges(canvases.nth(0), idle[0]);
    await pictureChanges(canvases.nth(1), idle[1]);

    // the second step: intrinsic multiplies on the right, extrinsic on the left
    await page.keyboard.press('Enter');
    await page.waitForFunction((el) => el.dataset.progress === '2', await player.elementHandle());
    expectClose(await json(left), core.matMul(core.rotationZ(a), core.rotationY(b)));
    expectClose(await json(right), core.matMul(core.rotationY(b), core.rotationX(c)));

    // play to the end: the same orientation, the core's matrix of intrinsic ZYX (a, b, c)
    await widget.locator('button[data-action=play]').click();
    await page.waitForFunction(
      (el) => el.dataset.progress === '3' && el.dataset.playing === 'false',
      await player.elementHandle(),
    );
    const final = core.matrixFromEuler('ZYX', 'intrinsic', [a, b, c]);
    expectClose(await json(left), final);
    expectClose(await json(right), final);
    expectClose(final, core.matrixFromEuler('XYZ', 'extrinsic', [c, b, a]));
    expect(await between.getAttribute('data-same')).toBe('true');

    // pause in the middle of a step, then nothing is drawn while idle
    await widget.locator('button[data-action=start]').click();
    await widget.locator('button[data-action=play]').click();
    // pause as soon as the motion has moved (a fixed wait could end before it starts on a loaded machine)
    await page.waitForFunction((el) => Number(el.dataset.progress) > 0, await player.elementHandle());
    await widget.locator('button[data-action=play]').click();
    const paused = Number(await player.getAttribute('data-progress'));
    expect(paused).toBeGreaterThan(0);
    expect(paused).toBeLessThan(3);
    await afterPendingFrames(page); // the frame already asked for by the last step of the motion
    const still = await canvasPixels(canvases.nth(0));
    await page.waitForTimeout(400);
    expect((await canvasPixels(canvases.nth(0))).frames, 'no frames while paused').toBe(still.frames);
    expect(errors).toEqual([]);
    await widget.locator('button[data-action=forward]').click();
    await page.waitForFunction((el) => el.dataset.playing === 'false', await player.elementHandle());
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
