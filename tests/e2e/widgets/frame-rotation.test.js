import { describe, expect, it } from 'vitest';
import { canvasPixels, openPage, screenshot, waitForFrameAfter } from '../browser.js';
import {
  anglesOf,
  deg,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  setAngle,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The frame-rotation widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'frame-rotation';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = { axisLetters: 'ijk' };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('the frame-rotation widget', () => {
  it('turns frame 1 from the keyboard: the readout is the core matrix of the angles, and the picture changes', async () => {
    const { page, errors, widget, canvas } = await open();
    const matrix = widget.locator('table.matrix');
    const first = widget.locator('[data-angle="angle-1"]');
    const start = await json(matrix);
    const before = await canvasPixels(canvas);

    await first.locator('input[type=range]').focus();
    const startDegrees = Number(await first.locator('input[type=text]').inputValue());
    for (let i = 0; i < 15; i++) await page.keyboard.press('ArrowRight');
    expect(Number(await first.locator('input[type=text]').inputValue())).toBe(startDegrees + 15);

    const after = await json(matrix);
    expect(after).not.toEqual(start);
    const angles = await widget
      .locator('input[type=text]')
      .evaluateAll((inputs) => inputs.map((i) => Number(i.value.replace(',', '.'))));
    const expected = core.matrixFromEuler('ZYX', 'intrinsic', angles.map(deg));
    after.forEach((value, i) => expect(value).toBeCloseTo(expected[i], 12));
    // the first column is frame 1's x axis in frame 0: the core's image of x₀
    const x1 = core.matApply(expected, [1, 0, 0]);
    [after[0], after[3], after[6]].forEach((value, i) => expect(value).toBeCloseTo(x1[i], 12));
    const shown = await matrix.locator('td').first().textContent();
    expect(shown).toBe(after[0].toFixed(3).replace('.', ',').replace('-', '−'));

    const moved = await pixelsAfter(canvas, before);
    expect(moved.digest).not.toBe(before.digest);
    expect(errors).toEqual([]);
    await screenshot(page, 'frame-rotation-1280x720');
    await page.close();
  });

  it('turns frame 1 by dragging the body', async () => {
    const { page, errors, widget, canvas } = await open();
    const field = widget.locator('[data-angle="angle-1"] input[type=text]');
    const startDegrees = Number(await field.inputValue());
    const start = await json(widget.locator('table.matrix'));
    const box = await canvas.boundingBox();
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + 40, cy, { steps: 4 });
    await page.mouse.up();
    expect(Number((await field.inputValue()).replace(',', '.'))).toBeCloseTo(startDegrees + 20, 5);
    expect(await json(widget.locator('table.matrix'))).not.toEqual(start);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('answers bad input in a numeric field with a message, never a crash, and keeps the last good value', async () => {
    const { page, errors, widget } = await open();
    const angle = widget.locator('[data-angle="angle-2"]');
    const field = angle.locator('input[type=text]');
    const message = angle.locator('.angle-error');
    const matrix = widget.locator('table.matrix');
    const start = await json(matrix);

    for (const [text, expected] of [
      ['abc', /«\u202fabc\u202f» n’est pas un nombre/],
      ['NaN', /«\u202fNaN\u202f» n’est pas un nombre/],
      ['', /Entrez un angle/],
      ['500', /entre -180° et 180°/],
    ]) {
      await field.fill(text);
      await field.press('Enter');
      expect(await message.textContent()).toMatch(expected);
      expect(await field.getAttribute('aria-invalid')).toBe('true');
      expect(await json(matrix)).toEqual(start);
    }
    await field.fill('-45,5');
    expect(await message.isVisible()).toBe(false);
    expect(await field.getAttribute('aria-invalid')).toBeNull();
    expect(await json(matrix)).not.toEqual(start);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('renders on demand: no frame while nothing moves, none while off-screen, one when back', async () => {
    const { page, widget, canvas } = await open();
    const idle = await canvasPixels(canvas);
    await page.waitForTimeout(400);
    expect((await canvasPixels(canvas)).frames).toBe(idle.frames);

    // the widget page holds the widget alone: room below it to scroll it out of view
    await page.evaluate(() => {
      const spacer = document.createElement('div');
      spacer.style.height = '3000px';
      document.body.append(spacer);
      window.scrollTo(0, document.body.scrollHeight);
    });
    await page.waitForTimeout(200);
    await widget.locator('[data-angle="angle-3"] input[type=text]').fill('77');
    await page.waitForTimeout(300);
    expect((await canvasPixels(canvas)).frames, 'drew while off-screen').toBe(idle.frames);

    await widget.scrollIntoViewIfNeeded();
    await waitForFrameAfter(canvas, idle.frames);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});

describe('the widget host, through the frame-rotation widget', () => {
  it('restores the saved angles, ignores saved ones that do not fit, and fills in the defaults', async () => {
    const restored = await open({ saved: { angles: [10, -20, 35] } });
    expect(await anglesOf(restored.widget)).toEqual([10, -20, 35]);
    await restored.page.close();
    const ignored = await open({ saved: { angles: [10, 'x', 35] } });
    expect(await anglesOf(ignored.widget), 'the default angles (props.js)').toEqual([30, 20, 10]);
    await setAngle(ignored.widget, 'angle-1', 12);
    expect(await lastSaved(ignored.page)).toEqual({ angles: [12, 20, 10] });
    expect(ignored.errors).toEqual([]);
    await ignored.page.close();
  });

  it('answers props that do not fit with a message that names them, and mounts nothing', async () => {
    const { page } = await openPage(bed.context);
    const props = JSON.stringify({ sequence: 'QQQ', colour: 'red' });
    await page.goto(`${bed.baseUrl}widget.html?name=${NAME}&props=${encodeURIComponent(props)}`);
    await page.waitForSelector('main[data-ready="error"]');
    const message = await page.locator('[role=alert]').textContent();
    expect(message).toContain('prop “sequence” does not fit');
    expect(message).toContain('unknown prop “colour”');
    expect(await page.locator('.widget').count()).toBe(0);
    await page.close();
  });
});
