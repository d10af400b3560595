import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  canvasPixels,
  gotoLesson,
  launchBrowser,
  openPage,
  screenshot,
  waitForFrameAfter,
} from './browser.js';
import { findWidget, lessonAddress } from './course.js';
import { loadRotationCore } from '../../web/core/rotation-core.js';

const baseUrl = inject('baseUrl');
let browser;
let core;
beforeAll(async () => {
  [browser, core] = await Promise.all([launchBrowser({ locale: 'fr-FR' }), loadRotationCore()]);
});
afterAll(() => browser?.close());

const deg = (d) => (d * Math.PI) / 180;
const readMatrix = async (locator) => JSON.parse(await locator.getAttribute('data-values'));

/** Opens the first lesson step that uses `name`, scrolled to it; returns the widget and its canvas. */
async function openWidget(name) {
  const place = findWidget(name);
  expect(place, `no ready lesson uses the widget ${name}`).not.toBeNull();
  const { page, errors } = await openPage(browser.context);
  await page.goto(baseUrl); // same origin, so that the saved state of earlier tests can be cleared
  await page.evaluate(() => localStorage.clear());
  await gotoLesson(page, lessonAddress(baseUrl, place.lessonId, place.stepId));
  const widget = page.locator(`#${place.stepId} .widget[data-widget="${name}"]`).nth(0);
  await widget.scrollIntoViewIfNeeded();
  const canvas = widget.locator('canvas');
  await waitForFrameAfter(canvas, 0);
  return { page, errors, widget, canvas };
}

/** Waits until the canvas has drawn a frame since `before` was read, then returns its pixels. */
async function pixelsAfter(canvas, before) {
  await waitForFrameAfter(canvas, before.frames);
  return canvasPixels(canvas);
}

describe('the frame-rotation widget', () => {
  it('turns frame 1 from the keyboard: the readout is the core matrix of the angles, and the picture changes', async () => {
    const { page, errors, widget, canvas } = await openWidget('frame-rotation');
    const matrix = widget.locator('table.matrix');
    const first = widget.locator('[data-angle="angle-1"]');
    const start = await readMatrix(matrix);
    const before = await canvasPixels(canvas);

    await first.locator('input[type=range]').focus();
    const startDegrees = Number(await first.locator('input[type=text]').inputValue());
    for (let i = 0; i < 15; i++) await page.keyboard.press('ArrowRight');
    expect(Number(await first.locator('input[type=text]').inputValue())).toBe(startDegrees + 15);

    const after = await readMatrix(matrix);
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
    const { page, errors, widget, canvas } = await openWidget('frame-rotation');
    const field = widget.locator('[data-angle="angle-1"] input[type=text]');
    const startDegrees = Number(await field.inputValue());
    const start = await readMatrix(widget.locator('table.matrix'));
    const box = await canvas.boundingBox();
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + 40, cy, { steps: 4 });
    await page.mouse.up();
    expect(Number((await field.inputValue()).replace(',', '.'))).toBeCloseTo(startDegrees + 20, 5);
    expect(await readMatrix(widget.locator('table.matrix'))).not.toEqual(start);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('answers bad input in a numeric field with a message, never a crash, and keeps the last good value', async () => {
    const { page, errors, widget } = await openWidget('frame-rotation');
    const angle = widget.locator('[data-angle="angle-2"]');
    const field = angle.locator('input[type=text]');
    const message = angle.locator('.angle-error');
    const matrix = widget.locator('table.matrix');
    const start = await readMatrix(matrix);

    for (const [text, expected] of [
      ['abc', /« abc » n’est pas un nombre/],
      ['NaN', /« NaN » n’est pas un nombre/],
      ['', /Entrez un angle/],
      ['500', /entre -180° et 180°/],
    ]) {
      await field.fill(text);
      await field.press('Enter');
      expect(await message.textContent()).toMatch(expected);
      expect(await field.getAttribute('aria-invalid')).toBe('true');
      expect(await readMatrix(matrix)).toEqual(start);
    }
    await field.fill('-45,5');
    expect(await message.isVisible()).toBe(false);
    expect(await field.getAttribute('aria-invalid')).toBeNull();
    expect(await readMatrix(matrix)).not.toEqual(start);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('renders on demand: no frame while nothing moves, none while off-screen, one when back', async () => {
    const { page, widget, canvas } = await openWidget('frame-rotation');
    const idle = await canvasPixels(canvas);
    await page.waitForTimeout(400);
    expect((await canvasPixels(canvas)).frames).toBe(idle.frames);

    await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
    await page.waitForTimeout(200);
    await widget.locator('[data-angle="angle-3"] input[type=text]').fill('77');
    await page.waitForTimeout(300);
    expect((await canvasPixels(canvas)).frames, 'drew while off-screen').toBe(idle.frames);

    await widget.scrollIntoViewIfNeeded();
    await waitForFrameAfter(canvas, idle.frames);
    await page.close();
  });
});

describe('the elementary-rotations widget', () => {
  it('gives Rx, Ry, Rz from the core, one slider each, and draws the one moved', async () => {
    const { page, errors, widget, canvas } = await openWidget('elementary-rotations');
    for (const axis of ['x', 'y', 'z']) {
      const panel = widget.locator(`.elementary-panel[data-axis="${axis}"]`);
      const before = await canvasPixels(canvas);
      await panel.locator('input[type=text]').fill('');
      await panel.locator('input[type=text]').fill('75');
      const shown = await readMatrix(panel.locator('table.matrix'));
      const expected = core[`rotation${axis.toUpperCase()}`](deg(75));
      shown.forEach((value, i) => expect(value).toBeCloseTo(expected[i], 12));
      expect(await panel.locator('input[type=radio]').isChecked()).toBe(true);
      const after = await pixelsAfter(canvas, before);
      expect(after.digest, `picture after moving θ${axis}`).not.toBe(before.digest);
    }
    await widget.locator('.elementary-panel[data-axis="x"] input[type=range]').focus();
    await page.keyboard.press('PageUp');
    expect(await widget.locator('.elementary-panel[data-axis="x"] input[type=radio]').isChecked()).toBe(true);
    expect(errors).toEqual([]);
    await screenshot(page, 'elementary-rotations-1280x720');
    await page.close();
  });
});

describe('the WebGL context budget of the scene kit', () => {
  it('gives back the context of a hidden scene when another needs one, and rebuilds it on return', async () => {
    const a = findWidget('frame-rotation');
    const b = findWidget('elementary-rotations');
    expect(a?.lessonId, 'both widgets on one lesson page').toBe(b?.lessonId);
    const { page, errors } = await openPage(browser.context);
    await page.addInitScript(() => {
      window.M3D_MAX_LIVE_SCENES = 1;
    });
    await gotoLesson(page, lessonAddress(baseUrl, a.lessonId));
    const first = page.locator(`#${a.stepId} .widget[data-widget="frame-rotation"]`);
    const second = page.locator(`#${b.stepId} .widget[data-widget="elementary-rotations"]`);

    await first.scrollIntoViewIfNeeded();
    await waitForFrameAfter(first.locator('canvas'), 0);
    await second.scrollIntoViewIfNeeded();
    await waitForFrameAfter(second.locator('canvas'), 0);
    expect(await first.locator('canvas').getAttribute('data-context')).toBe('released');
    expect(await second.locator('canvas').getAttribute('data-context')).toBe('live');

    await first.scrollIntoViewIfNeeded();
    const canvas = first.locator('canvas');
    await page.waitForFunction((el) => el.dataset.context === 'live', await canvas.elementHandle());
    const framesBefore = Number(await canvas.getAttribute('data-frames'));
    await waitForFrameAfter(canvas, framesBefore - 1);
    const back = await canvasPixels(canvas);
    expect(back.drawn / (back.width * back.height), 'rebuilt scene is drawn').toBeGreaterThan(0.01);
    expect(await second.locator('canvas').getAttribute('data-context')).toBe('released');

    // the rebuilt canvas still answers the controls and dragging
    const field = first.locator('[data-angle="angle-1"] input[type=text]');
    const startDegrees = Number(await field.inputValue());
    const box = await canvas.boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 20, box.y + box.height / 2, { steps: 2 });
    await page.mouse.up();
    expect(Number(await field.inputValue())).toBeCloseTo(startDegrees + 10, 5);
    const moved = await pixelsAfter(canvas, back);
    expect(moved.digest).not.toBe(back.digest);
    expect(errors).toEqual([]);
    await page.close();
  });
});
