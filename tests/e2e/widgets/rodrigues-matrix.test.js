import { describe, expect, it } from 'vitest';
import {
  deg,
  expectClose,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  setAngle,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The rodrigues-matrix widget alone on its page: the terms of I + sin θ U + (1 − cos θ) U² from the core, what each
// does to v, the sum against core.matrixFromAxisAngle; compared here with the core and with the lesson's example.

const NAME = 'rodrigues-matrix';
const PROPS = { axis: [1, 2, 2], angle: 90, vector: [1, 0, 0] };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const values = (widget) => json(widget.locator('.term-matrices'));
const prediction = (widget) => widget.locator('[data-prediction="vanishing-term"]');
const shownMatrix = async (widget, key) => json(widget.locator(`[data-matrix="${key}"] table.matrix`));

describe('the rodrigues-matrix widget', () => {
  it('the lesson’s example: R((1, 2, 2)/3, 90°) = (1/9)[1 −4 8; 8 4 1; −4 7 4], its first column the image of x', async () => {
    const { page, errors, widget } = await open();
    const m = await values(widget);
    const terms = core.rodriguesTerms([1, 2, 2], deg(90));
    for (const key of ['cross', 'crossSquared', 'sinTerm', 'cosTerm', 'matrix']) {
      expectClose(m[key], terms[key]);
      expectClose(await shownMatrix(widget, key), terms[key]);
    }
    expectClose(m.core, core.matrixFromAxisAngle([1, 2, 2], deg(90)));
    expectClose(
      m.cross,
      [0, -2, 2, 2, 0, -1, -2, 1, 0].map((c) => c / 3),
    );
    expectClose(
      m.matrix,
      [1, -4, 8, 8, 4, 1, -4, 7, 4].map((c) => c / 9),
    );
    expectClose(m.image, [1 / 9, 8 / 9, -4 / 9]);
    expectClose(m.sinV, core.matApply(terms.sinTerm, [1, 0, 0]));
    expectClose(m.cosV, core.matApply(terms.cosTerm, [1, 0, 0]));
    for (const key of ['antisymmetric', 'square', 'cross', 'compare'])
      expect(m.checks[key]).toBeLessThan(1e-15);
    expect(await widget.locator('[data-matrix="matrix"]').isVisible()).toBe(false);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('after the guess, 180° empties the sin θ U term and doubles U²', async () => {
    const { page, errors, widget } = await open();
    await prediction(widget).locator('button[data-value="cos"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('false');
    expect(await widget.locator('[data-matrix="core"]').isVisible()).toBe(true);
    await widget.locator('.show-half-turn').click();
    const m = await values(widget);
    expect(m.angle).toBe(180);
    expect(Math.max(...m.sinTerm.map(Math.abs))).toBeLessThan(1e-15);
    expectClose(
      m.cosTerm,
      m.crossSquared.map((c) => 2 * c),
    );
    // R(π, u) = 2uuᵀ − I
    const u = [1 / 3, 2 / 3, 2 / 3];
    expectClose(
      m.matrix,
      [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => 2 * u[r] * u[c] - (r === c ? 1 : 0))),
    );
    expect(await lastSaved(page)).toEqual({ axis: [1, 2, 2], angle: 180, vector: [1, 0, 0] });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('follows a typed axis, angle and vector', async () => {
    const { page, errors, widget } = await open();
    await prediction(widget).locator('button[data-value="sin"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('true');
    await setAngle(widget, 'theta', -135);
    await widget.locator('[data-angle="axis-x"] input[type=text]').fill('-0,5');
    await widget.locator('[data-angle="v-y"] input[type=text]').fill('1,25');
    const m = await values(widget);
    const terms = core.rodriguesTerms([-0.5, 2, 2], deg(-135));
    expectClose(m.matrix, terms.matrix);
    expectClose(m.core, core.matrixFromAxisAngle([-0.5, 2, 2], deg(-135)));
    expectClose(m.image, core.matApply(m.core, [1, 1.25, 0]));
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await prediction(opened.widget).locator('button[data-value="sin"]').click();
    return opened;
  }, NAME);
});
