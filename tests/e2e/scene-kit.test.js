import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { canvasPixels, gotoLesson, launchBrowser, openPage, waitForFrameAfter } from './browser.js';
import { findWidget, lessonAddress } from './course.js';

const baseUrl = inject('baseUrl');
let browser;
beforeAll(async () => {
  browser = await launchBrowser({ locale: 'fr-FR' });
});
afterAll(() => browser?.close());

// The scene kit on a lesson page, where several widgets' scenes share the WebGL contexts a page may hold. What each
// widget does is tested on its own page: tests/e2e/widgets/<name>.test.js.

/** Waits until the canvas has drawn a frame since `before` was read, then returns its pixels. */
async function pixelsAfter(canvas, before) {
  await waitForFrameAfter(canvas, before.frames);
  return canvasPixels(canvas);
}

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
    const field = first.locator('[data-angle="turn"] input[type=text]');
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
