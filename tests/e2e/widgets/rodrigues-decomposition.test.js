import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  deg,
  expectClose,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  setAngle,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The rodrigues-decomposition widget alone on its page: v split along and across u, u × v, and after the guess the
// image; every vector is compared with the core in node and with the lesson's worked example.

const NAME = 'rodrigues-decomposition';
const PROPS = { axis: [1, 2, 2], vector: [1, 0, 0], angle: 90 };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const values = (widget) => json(widget.locator('.derivation'));
const prediction = (widget) => widget.locator('[data-prediction="fixed-part"]');

function expectCore(p, axis, vector, angleDeg) {
  const parts = core.rodriguesParts(axis, deg(angleDeg), vector);
  for (const key of ['along', 'across', 'turned', 'image']) expectClose(p[key], parts[key]);
  const R = core.matrixFromAxisAngle(axis, deg(angleDeg));
  expectClose(p.turnedAcross, core.matApply(R, parts.across));
  expectClose(p.image, core.matApply(R, vector));
}

describe('the rodrigues-decomposition widget', () => {
  it('the lesson’s example: u = (1, 2, 2)/3, v = (1, 0, 0), θ = 90° — pieces first, the image after the guess', async () => {
    const { page, errors, widget, canvas } = await open();
    let p = await values(widget);
    expectCore(p, [1, 2, 2], [1, 0, 0], 90);
    expectClose(p.along, [1 / 9, 2 / 9, 2 / 9]);
    expectClose(p.across, [8 / 9, -2 / 9, -2 / 9]);
    expectClose(p.turned, [0, 2 / 3, -2 / 3]);
    expectClose(p.image, [1 / 9, 8 / 9, -4 / 9]);
    expect(await widget.locator('[data-readout="lengths"]').textContent()).toContain('0,943');
    expect(await widget.locator('[data-line="image"]').isVisible()).toBe(false);
    expect(await widget.locator('[data-line="along"] .derivation-value').textContent()).toContain(
      '0,111 ; 0,222 ; 0,222',
    );

    const before = await canvasPixels(canvas);
    await prediction(widget).locator('button[data-value="across"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('false');
    expect(await widget.locator('[data-line="image"]').isVisible()).toBe(true);
    expect(await widget.locator('[data-line="image"] .derivation-value').textContent()).toContain(
      '0,111 ; 0,889 ; −0,444',
    );
    expect((await pixelsAfter(canvas, before)).digest, 'the image and the circle are drawn').not.toBe(
      before.digest,
    );
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a focused line lights its pieces (the picture changes), and typed values follow the core', async () => {
    const { page, errors, widget, canvas } = await open();
    await prediction(widget).locator('button[data-value="along"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('true');
    const before = await canvasPixels(canvas);
    await widget.locator('[data-line="plane"]').focus();
    expect(await widget.locator('[data-line="plane"]').getAttribute('class')).toContain('is-lit');
    expect((await pixelsAfter(canvas, before)).digest, 'the other pieces dim').not.toBe(before.digest);

    await setAngle(widget, 'theta', -40);
    await widget.locator('[data-angle="v-z"] input[type=text]').fill('1,5');
    await widget.locator('[data-angle="axis-y"] input[type=text]').fill('-1');
    const p = await values(widget);
    expectCore(p, [1, -1, 2], [1, 0, 1.5], -40);
    // along stays, across and u × v have one length
    expect(Math.hypot(...p.across)).toBeCloseTo(Math.hypot(...p.turned), 12);
    expect(await lastSaved(page)).toEqual({ axis: [1, -1, 2], vector: [1, 0, 1.5], angle: -40 });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('moves v when its tip is dragged', async () => {
    const { page, errors, widget, canvas } = await open({ props: { ...PROPS, vector: [0, 0, 0] } });
    const box = await canvas.boundingBox();
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + 60, cy + 30, { steps: 5 });
    await page.mouse.up();
    const p = await values(widget);
    expect(Math.hypot(...p.v)).toBeGreaterThan(0.1);
    expectCore(p, [1, 2, 2], p.v, 90);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await prediction(opened.widget).locator('button[data-value="along"]').click();
    return opened;
  }, NAME);
});
