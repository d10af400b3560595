import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  expectClose,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  switchLanguage,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The quick-check widget alone on its page: the student answers before the result shows; the verdict, the matrix and
// the image come from the core, recomputed here in node; the step's goal turns "done" once answered and stays so.

const NAME = 'quick-check';
const GOAL = { fr: 'Prévoir où va i₀.', en: 'Predict where i₀ goes.' };
const PROPS = {
  factors: [
    { axis: 'z', angleDeg: 90 },
    { axis: 'x', angleDeg: 90 },
  ],
  vector: 'x',
  goal: GOAL,
};
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const deg = (d) => (d * Math.PI) / 180;
const Rzx = core.matMul(core.rotationZ(deg(90)), core.rotationX(deg(90)));

describe('the quick-check widget, "where does it go?"', () => {
  it('hides the answer until the student picks one; a right pick is praised, the goal is done and saved', async () => {
    const { page, errors, widget, canvas } = await open();
    const revealed = widget.locator('.revealed');
    const prediction = widget.locator('[data-prediction="image"]');
    const goal = widget.locator('.step-goal');
    expect(await revealed.isVisible()).toBe(false);
    expect(await goal.getAttribute('data-done')).toBe('false');
    expect(await goal.textContent()).toContain('Prévoir où va i₀.');
    expect(await prediction.locator('legend').textContent()).toBe('Où va i₀ sous Rz(90°) Rx(90°)\u202f?');
    // the core's answer: Rz(90°) Rx(90°) i₀ = Rz(90°) i₀ = j₀
    const values = await json(revealed);
    expectClose(values.matrix, Rzx);
    expectClose(values.image, core.matApply(Rzx, [1, 0, 0]));
    expect(values.answer).toBe('+y');

    const before = await canvasPixels(canvas);
    await prediction.locator('button[data-value="+y"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await revealed.isVisible()).toBe(true);
    expect(await revealed.locator('[data-readout="result"]').textContent()).toContain('c’est-à-dire j₀');
    expect(await goal.getAttribute('data-done')).toBe('true');
    expect(await goal.textContent()).toContain('fait');
    const after = await pixelsAfter(canvas, before);
    expect(after.digest, 'the moved frame and the image are drawn').not.toBe(before.digest);
    expect(await lastSaved(page)).toEqual({ answer: '+y', done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('says so when the guess is wrong; "predict again" hides the result but the goal stays done', async () => {
    const { page, errors, widget } = await open();
    const prediction = widget.locator('[data-prediction="image"]');
    // a wrong pick: k₀ (Rx leaves i₀ where it is, then Rz sends it to j₀)
    await prediction.locator('button[data-value="+z"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    expect(await widget.locator('.revealed').isVisible()).toBe(true);
    await prediction.locator('.prediction-again').click();
    expect(await prediction.getAttribute('data-state')).toBe('open');
    expect(await widget.locator('.revealed').isVisible()).toBe(false);
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('true');
    expect(await lastSaved(page)).toEqual({ answer: null, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('comes back answered from saved state, and speaks English', async () => {
    const { page, errors, widget } = await open({ saved: { answer: '-x', done: true } });
    const prediction = widget.locator('[data-prediction="image"]');
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('true');
    await switchLanguage(page, 'en');
    expect(await prediction.locator('legend').textContent()).toBe('Where does i₀ go under Rz(90°) Rx(90°)?');
    expect(await widget.locator('.step-goal').textContent()).toContain('Predict where i₀ goes.');
    expect(await widget.locator('.step-goal').textContent()).toContain('done');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('asks about the transpose when told to, judged by the core', async () => {
    const factors = [{ axis: 'z', angleDeg: 90 }];
    const { page, errors, widget } = await open({ props: { factors, vector: 'x', transpose: true } });
    const prediction = widget.locator('[data-prediction="image"]');
    expect(await prediction.locator('legend').textContent()).toContain('Rz(90°)ᵀ');
    expect(await widget.locator('.step-goal').count(), 'no goal unless the lesson gives one').toBe(0);
    const values = await json(widget.locator('.revealed'));
    expectClose(values.image, core.matApply(core.matTranspose(core.rotationZ(deg(90))), [1, 0, 0]));
    expect(values.answer).toBe('-y');
    await prediction.locator('button[data-value="-y"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('says plainly when a question has no answer among the six axes, instead of judging it', async () => {
    const { page, errors, widget } = await open({ props: { factors: [{ axis: 'z', angleDeg: 30 }] } });
    expect(await widget.locator('.readout-error').isVisible()).toBe(true);
    expect(await widget.locator('.readout-error').textContent()).toContain('Question mal posée');
    expect(await widget.locator('[data-prediction="image"]').isVisible()).toBe(false);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('the quick-check widget, "is it a rotation?"', () => {
  it('judges with core.rotationDefect: a swap of two axes is a mirror, not a rotation', async () => {
    const matrix = [0, 1, 0, 1, 0, 0, 0, 0, 1];
    const { page, errors, widget, canvas } = await open({
      props: { ask: 'is-rotation', matrix, goal: GOAL },
    });
    // before the answer the scene shows frame 0 in its unit sphere: drawn, not blank
    const before = await canvasPixels(canvas);
    expect(before.drawn / (before.width * before.height)).toBeGreaterThan(0.02);
    const prediction = widget.locator('[data-prediction="is-rotation"]');
    const values = await json(widget.locator('.revealed'));
    const defect = core.rotationDefect(matrix, 1e-6);
    expect(defect.isRotation).toBe(false);
    expect(values.determinant).toBeCloseTo(-1, 12);
    expect(values.answer).toBe('no');
    await prediction.locator('button[data-value="yes"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    expect(await widget.locator('[data-readout="result"]').textContent()).toContain('n’est pas une rotation');
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('true');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="image"] button[data-value="+y"]').click();
    return opened;
  }, NAME);
});
