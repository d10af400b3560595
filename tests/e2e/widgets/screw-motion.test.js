import { describe, expect, it } from 'vitest';
import { expectClose, field, itFitsBothSizesAndLanguages, json, lastSaved, widgetTestbed } from './kit.js';
import { qaxis, qmul, qrotate } from '../../core/reference.js';

// The screw-motion widget alone on its page: the dual quaternion of a rigid motion, a point it moves, and its screw
// (Chasles), every readout compared with a computation in node that does not use the core: d = ½ t r by the
// quaternion product of tests/core/reference.js, the screw axis from ½ (t⊥ + cot(θ/2) u × t⊥).

const NAME = 'screw-motion';
const PROPS = { angle: 90, axis: [0, 0, 1], translation: [1, 0, 2], point: [1, 0.5, 0], tau: 1 };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const values = (widget) => json(widget.locator('.screw-result'));
const prediction = (widget) => widget.locator('[data-prediction="slide"]');
const rad = (d) => (d * Math.PI) / 180;
const add = (a, b) => a.map((x, i) => x + b[i]);
const sub = (a, b) => a.map((x, i) => x - b[i]);

describe('the screw-motion widget', () => {
  it('shows σ = r + ε ½ t r, unit, and p ↦ r p r* + t; after the guess, the screw: 90° about the line through (½, ½, 0), slide 2', async () => {
    const { page, errors, widget } = await open();
    const r = qaxis([0, 0, 1], rad(90));
    const d = qmul([0, 1, 0, 2], r).map((x) => x / 2);
    let v = await values(widget);
    expectClose(v.dq.real, r, 14);
    expectClose(v.dq.dual, d, 14);
    expect(v.norm.real).toBeCloseTo(1, 14);
    expect(v.norm.dual).toBeCloseTo(0, 14);
    expectClose(v.moved, add(qrotate(r, [1, 0.5, 0]), [1, 0, 2]), 14);
    expectClose(v.moved, [0.5, 1, 2], 14);
    expect(await widget.locator('[data-readout="dual"]').textContent()).toContain(
      '(−0,7071 ; 0,3536 ; −0,3536 ; 0,7071)',
    );
    // the screw stays hidden until the guess; the slides offered: |t| = √5, 0 and u·t = 2
    expect(await widget.locator('[data-readout="screw"]').textContent()).toBe('');
    const choices = await prediction(widget).locator('.prediction-choice').allTextContents();
    expect(choices).toEqual(['2,24', '0,00', '2,00']);
    await prediction(widget).locator('button[data-value="slide"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('true');
    v = await values(widget);
    expect(v.screw.angle).toBeCloseTo(rad(90), 14);
    expect(v.screw.slide).toBeCloseTo(2, 14);
    expectClose(v.screw.direction, [0, 0, 1], 14);
    // c = ½ (t⊥ + cot 45° u × t⊥), t⊥ = (1, 0, 0): (½, ½, 0)
    expectClose(v.screw.point, [0.5, 0.5, 0], 14);
    expect(v.screw.pitch).toBeCloseTo(4 / Math.PI, 13);
    expect(await widget.locator('[data-readout="screw"]').textContent()).toContain('90,0°');
    expect(await widget.locator('[data-readout="axis"]').textContent()).toContain('(0,500 ; 0,500 ; 0,000)');

    // halfway along the screw: 45° about the same line, slid by 1
    await field(widget, 'tau').fill('0,5');
    v = await values(widget);
    const c = [0.5, 0.5, 0];
    const halfway = add(add(c, qrotate(qaxis([0, 0, 1], rad(45)), sub([1, 0.5, 0], c))), [0, 0, 1]);
    expectClose(v.movingPoint, halfway, 13);
    expectClose(v.now.real, qaxis([0, 0, 1], rad(45)), 14);
    expect((await lastSaved(page)).tau).toBe(0.5);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a wrong guess is told so; a translation alone has no axis and slides by its length', async () => {
    const { page, errors, widget } = await open();
    await prediction(widget).locator('button[data-value="length"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('false');
    await field(widget, 'angle').fill('0');
    const v = await values(widget);
    expect(v.screw.pureTranslation).toBe(true);
    expect(v.screw.slide).toBeCloseTo(Math.sqrt(5), 14);
    // a translation slides along itself: its length is the screw's slide
    expect(v.right).toEqual(['length', 'slide']);
    expect(await widget.locator('[data-readout="screw"]').textContent()).toContain('2,236');
    expect(await widget.locator('[data-readout="axis"]').textContent()).toBe('');
    // the axis (1, 1, 0) and the translation along it: a slide of |t| along the axis, through the origin
    await field(widget, 'angle').fill('120');
    await field(widget, 'axis-x').fill('1');
    await field(widget, 'axis-y').fill('1');
    await field(widget, 'axis-z').fill('0');
    await field(widget, 'translation-x').fill('1');
    await field(widget, 'translation-y').fill('1');
    await field(widget, 'translation-z').fill('0');
    const w = await values(widget);
    expect(w.screw.angle).toBeCloseTo(rad(120), 13);
    expect(w.screw.slide).toBeCloseTo(Math.SQRT2, 13);
    expectClose(w.screw.point, [0, 0, 0], 13);
    expect(await lastSaved(page)).toEqual({
      angle: 120,
      axis: [1, 1, 0],
      translation: [1, 1, 0],
      point: [1, 0.5, 0],
      tau: 1,
      done: true,
    });
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await prediction(opened.widget).locator('button[data-value="slide"]').click();
    return opened;
  }, NAME);
});
