import { describe, expect, it } from 'vitest';
import {
  afterPendingFrames,
  canvasPixels,
  openPage,
  screenshot,
  waitForFrameAfter,
  whenOffScreen,
} from '../browser.js';
import {
  deg,
  expectClose,
  field,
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
  it('turns frame 1 about k₀ from the keyboard: the readout is the core’s Rz(θ), the third column stays k₀', async () => {
    const { page, errors, widget, canvas } = await open();
    const matrix = widget.locator('table.matrix');
    const turn = widget.locator('[data-angle="turn"]');
    expect(await widget.locator('.turn-axis select').inputValue()).toBe('z');
    expectClose(await json(matrix), core.rotationZ(deg(30)));
    const before = await canvasPixels(canvas);

    await turn.locator('input[type=range]').focus();
    for (let i = 0; i < 15; i++) await page.keyboard.press('ArrowRight');
    expect(Number(await turn.locator('input[type=text]').inputValue())).toBe(45);
    const after = await json(matrix);
    const expected = core.rotationZ(deg(45));
    expectClose(after, expected);
    // the first column is frame 1's i axis in frame 0: the core's image of i₀; the third stays k₀
    expectClose([after[0], after[3], after[6]], core.matApply(expected, [1, 0, 0]));
    expectClose([after[2], after[5], after[8]], [0, 0, 1]);
    const shown = await matrix.locator('td').first().textContent();
    expect(shown).toBe(after[0].toFixed(3).replace('.', ',').replace('-', '−'));
    expect(await widget.innerText()).not.toMatch(/Euler/);

    const moved = await pixelsAfter(canvas, before);
    expect(moved.digest).not.toBe(before.digest);
    expect(errors).toEqual([]);
    await screenshot(page, 'frame-rotation-1280x720');
    await page.close();
  });

  it('chains turns: another axis keeps the orientation reached, ⁰R₁ = Rx(θ) R′; “back to frame 0” gives I', async () => {
    const { page, errors, widget } = await open();
    const matrix = widget.locator('table.matrix');
    await widget.locator('.turn-axis select').selectOption('x');
    expect(await field(widget, 'turn').inputValue()).toBe('0');
    expectClose(await json(matrix), core.rotationZ(deg(30)));
    await field(widget, 'turn').fill('-20');
    const chained = core.matMul(core.rotationX(deg(-20)), core.rotationZ(deg(30)));
    expectClose(await json(matrix), chained);
    expect(await widget.locator('.matrix-name').textContent()).toContain('R′');
    expect(await widget.locator('[data-readout="chain"]').textContent()).toContain(
      'R′\u202f: l’orientation gardée',
    );
    // a turn about a fixed axis of frame 0 multiplies on the left: not Rz(30°) Rx(−20°)
    expect(
      Math.max(
        ...chained.map((x, i) =>
          Math.abs(x - core.matMul(core.rotationZ(deg(30)), core.rotationX(deg(-20)))[i]),
        ),
      ),
    ).toBeGreaterThan(0.1);
    expectClose((await lastSaved(page)).kept, core.rotationZ(deg(30)));

    await widget.locator('.turn-reset').click();
    expectClose(await json(matrix), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(await widget.locator('.matrix-name').textContent()).not.toContain('R′');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('turns frame 1 by dragging the body sideways, about the chosen axis', async () => {
    const { page, errors, widget, canvas } = await open();
    const box = await canvas.boundingBox();
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + 40, cy, { steps: 4 });
    await page.mouse.up();
    expect(Number((await field(widget, 'turn').inputValue()).replace(',', '.'))).toBeCloseTo(50, 5);
    expectClose(await json(widget.locator('table.matrix')), core.rotationZ(deg(50)));
    expect(errors).toEqual([]);
    await page.close();
  });

  it('answers bad input in a numeric field with a message, never a crash, and keeps the last good value', async () => {
    const { page, errors, widget } = await open();
    const angle = widget.locator('[data-angle="turn"]');
    const input = angle.locator('input[type=text]');
    const message = angle.locator('.angle-error');
    const matrix = widget.locator('table.matrix');
    const start = await json(matrix);

    for (const [text, expected] of [
      ['abc', /«\u202fabc\u202f» n’est pas un nombre/],
      ['NaN', /«\u202fNaN\u202f» n’est pas un nombre/],
      ['', /Entrez un angle/],
      ['500', /entre -180° et 180°/],
      ['2 45', /«\u202f2 45\u202f»\u202f: deux nombres dans une même case/],
      ['π/2', /cette case demande des degrés/],
    ]) {
      await input.fill(text);
      await input.press('Enter');
      expect(await message.textContent()).toMatch(expected);
      expect(await input.getAttribute('aria-invalid')).toBe('true');
      expect(await json(matrix)).toEqual(start);
    }
    await input.fill('30°'); // a degree sign where degrees are asked
    expect(await input.getAttribute('aria-invalid')).toBeNull();
    await input.fill('-45,5');
    expect(await message.isVisible()).toBe(false);
    expect(await input.getAttribute('aria-invalid')).toBeNull();
    expectClose(await json(matrix), core.rotationZ(deg(-45.5)));
    expect(errors).toEqual([]);
    await page.close();
  });

  it('renders on demand: no frame while nothing moves, none while off-screen, one when back', async () => {
    const { page, widget, canvas } = await open();
    await afterPendingFrames(page);
    const idle = await canvasPixels(canvas);
    await page.waitForTimeout(400); // nothing asked for a frame: none may come
    expect((await canvasPixels(canvas)).frames).toBe(idle.frames);

    // the widget page holds the widget alone: room below it to scroll it out of view
    await page.evaluate(() => {
      const spacer = document.createElement('div');
      spacer.style.height = '3000px';
      document.body.append(spacer);
      window.scrollTo(0, document.body.scrollHeight);
    });
    await whenOffScreen(canvas);
    await field(widget, 'turn').fill('77');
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
  it('restores the saved turn, ignores saved values that do not fit, and fills in the defaults', async () => {
    const kept = core.rotationX(deg(90));
    const restored = await open({ saved: { axis: 'y', angleDeg: -20, kept } });
    expect(await restored.widget.locator('.turn-axis select').inputValue()).toBe('y');
    expect(await field(restored.widget, 'turn').inputValue()).toBe('-20');
    expectClose(
      await json(restored.widget.locator('table.matrix')),
      core.matMul(core.rotationY(deg(-20)), kept),
    );
    await restored.page.close();
    const ignored = await open({ saved: { axis: 'q', angleDeg: 'x', kept: [1, 2, 3, 4, 5, 6, 7, 8, 9] } });
    expect(
      await ignored.widget.locator('.turn-axis select').inputValue(),
      'the default axis (props.js)',
    ).toBe('z');
    expectClose(await json(ignored.widget.locator('table.matrix')), core.rotationZ(deg(30)));
    await setAngle(ignored.widget, 'turn', 12);
    expect(await lastSaved(ignored.page)).toEqual({
      axis: 'z',
      angleDeg: 12,
      kept: [1, 0, 0, 0, 1, 0, 0, 0, 1],
    });
    expect(ignored.errors).toEqual([]);
    await ignored.page.close();
  });

  it('answers props that do not fit with a message that names them, and mounts nothing', async () => {
    const { page } = await openPage(bed.context);
    const props = JSON.stringify({ axis: 'w', colour: 'red' });
    await page.goto(`${bed.baseUrl}widget.html?name=${NAME}&props=${encodeURIComponent(props)}`);
    await page.waitForSelector('main[data-ready="error"]');
    const message = await page.locator('[role=alert]').textContent();
    expect(message).toContain('prop “axis” does not fit');
    expect(message).toContain('unknown prop “colour”');
    expect(await page.locator('.widget').count()).toBe(0);
    await page.close();
  });
});
