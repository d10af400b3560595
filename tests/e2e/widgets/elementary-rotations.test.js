import { describe, expect, it } from 'vitest';
import { canvasPixels, screenshot } from '../browser.js';
import { deg, itFitsBothSizesAndLanguages, json, pixelsAfter, widgetTestbed } from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The elementary-rotations widget alone on its page (web/widget.html), driven as a student would; every readout is compared
// with the rotation core computed here in node, and every control that moves something must change the picture.

const NAME = 'elementary-rotations';
/** the props a lesson gives it (the tests' numbers are worked out for them) */
const PROPS = {};
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

describe('the elementary-rotations widget', () => {
  it('gives Rx, Ry, Rz from the core, one slider each, and draws the one moved', async () => {
    const { page, errors, widget, canvas } = await open();
    for (const axis of ['x', 'y', 'z']) {
      const panel = widget.locator(`.elementary-panel[data-axis="${axis}"]`);
      const before = await canvasPixels(canvas);
      await panel.locator('input[type=text]').fill('');
      await panel.locator('input[type=text]').fill('75');
      const shown = await json(panel.locator('table.matrix'));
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

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(open, NAME);
});
