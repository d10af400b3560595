import { describe, expect, it } from 'vitest';
import { PerspectiveCamera, Vector3 } from 'three';
import { canvasPixels, waitForFrameAfter } from '../browser.js';
import { expectPictureChange, field, itFitsBothSizesAndLanguages, widgetTestbed } from './kit.js';

// The point-in-frame widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'point-in-frame';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = {};
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

/** Where the point of point-in-frame is on screen: the widget's camera, rebuilt here with three.js. */
function screenPoint(box, p, cameraPosition) {
  const camera = new PerspectiveCamera(44, box.width / box.height, 0.05, 50);
  camera.up.set(0, 0, 1);
  camera.position.set(...cameraPosition);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  const ndc = new Vector3(...p).project(camera);
  return [box.x + ((ndc.x + 1) / 2) * box.width, box.y + ((1 - ndc.y) / 2) * box.height];
}

describe('step 1, points-frames: point-in-frame', () => {
  it('reads v = v1 x + v2 y + v3 z as the fields and the slider move it; v3 = 0 puts it in the (x, y) plane', async () => {
    const { page, errors, widget, canvas } = await open();
    const combination = widget.locator('[data-readout="combination"]');
    expect(await combination.textContent()).toBe('v = 0,60 x + 1,40 y + 0,90 z = (0,60 ; 1,40 ; 0,90)');

    await expectPictureChange(canvas, () => field(widget, 'v3').fill('0'), 'v3 = 0');
    expect(await combination.textContent()).toBe('v = 0,60 x + 1,40 y + 0,00 z = (0,60 ; 1,40 ; 0,00)');
    await field(widget, 'v1').fill('-0,5');
    expect(await combination.textContent()).toContain('v = −0,50 x + 1,40 y');
    expect(await widget.locator('[data-readout="dots"]').textContent()).toContain('v₁ = v · x = −0,50');

    await widget.locator('[data-angle="v2"] input[type=range]').focus();
    for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowLeft');
    expect(await field(widget, 'v2').inputValue()).toBe('1,20');

    await field(widget, 'v2').fill('abc');
    expect(await widget.locator('[data-angle="v2"] .angle-error').textContent()).toContain(
      '«\u202fabc\u202f» n’est pas un nombre',
    );
    await field(widget, 'v2').fill('9');
    expect(await widget.locator('[data-angle="v2"] .angle-error').textContent()).toContain('entre -2 et 2');
    expect(await combination.textContent()).toContain('+ 1,20 y');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('drags the point in its horizontal plane: v1 and v2 change, v3 does not', async () => {
    const { page, errors, widget, canvas } = await open();
    const box = await canvas.boundingBox();
    const [x, y] = screenPoint(box, [0.6, 1.4, 0.9], [3.2, 2.4, 2.0]);
    const before = await canvasPixels(canvas);
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x - 30, y + 10, { steps: 4 });
    await page.mouse.up();
    await waitForFrameAfter(canvas, before.frames);
    const v1 = Number((await field(widget, 'v1').inputValue()).replace(',', '.'));
    const v2 = Number((await field(widget, 'v2').inputValue()).replace(',', '.'));
    expect([v1, v2], 'dragged').not.toEqual([0.6, 1.4]);
    expect(await field(widget, 'v3').inputValue()).toBe('0,90');
    expect((await canvasPixels(canvas)).digest).not.toBe(before.digest);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
