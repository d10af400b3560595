import { describe, expect, it } from 'vitest';
import { PerspectiveCamera, Vector3 } from 'three';
import { waitForFrameAfter } from '../browser.js';
import { expectClose, field, itFitsBothSizesAndLanguages, json, lastSaved, widgetTestbed } from './kit.js';
import { apply, matrixOfQuat, mul, Rx, Rz } from '../../core/reference.js';

// The rigid-motion widget alone on its page: two rigid motions in both orders, their 4×4 matrices, and the rotation
// about a point c, every readout compared with a computation in node that does not use the core
// (tests/core/reference.js and the 4×4 products written here).

const NAME = 'rigid-motion';
const PROPS = {
  angleA: 90,
  axisA: [0, 0, 1],
  translationA: [0, 1, 0],
  angleB: 90,
  axisB: [1, 0, 0],
  translationB: [1, 0, 0],
  center: [1, 0, 0],
};
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const values = (widget) => json(widget.locator('.rigid-results'));
const prediction = (widget) => widget.locator('[data-prediction="a-then-b"]');
const rad = (d) => (d * Math.PI) / 180;

/** [R t; 0 1], row-major, and the product of two of them */
const homogeneous = (R, t) => [
  R[0],
  R[1],
  R[2],
  t[0],
  R[3],
  R[4],
  R[5],
  t[1],
  R[6],
  R[7],
  R[8],
  t[2],
  0,
  0,
  0,
  1,
];
function mul4(a, b) {
  const out = new Array(16).fill(0);
  for (let r = 0; r < 4; r++)
    for (let c = 0; c < 4; c++) for (let k = 0; k < 4; k++) out[4 * r + c] += a[4 * r + k] * b[4 * k + c];
  return out;
}
const add = (a, b) => a.map((x, i) => x + b[i]);

/** where a point of the scene is on the page, seen by the widget's camera (44°, looking at the origin, z up) */
function screenPoint(box, p, cameraPosition) {
  const camera = new PerspectiveCamera(44, box.width / box.height, 0.05, 50);
  camera.up.set(0, 0, 1);
  camera.position.set(...cameraPosition);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  const ndc = new Vector3(...p).project(camera);
  return [box.x + ((ndc.x + 1) / 2) * box.width, box.y + ((1 - ndc.y) / 2) * box.height];
}

describe('the rigid-motion widget', () => {
  it('hides A then B until the guess; its origin is at R_B t_A + t_B, and the matrices are M_A M_B and M_B M_A', async () => {
    const { page, errors, widget } = await open();
    expect(await widget.locator('[data-matrix="ab"] .matrix-view').isVisible()).toBe(false);
    expect(await widget.locator('[data-readout="origin-ab"]').textContent()).toContain('Répondez');
    // the three places offered, as the core computes them: t_A + t_B, R_B t_A + t_B, R_A t_B + t_A
    const choices = await prediction(widget).locator('.prediction-choice').allTextContents();
    expect(choices).toEqual(['(1,00 ; 1,00 ; 0,00)', '(1,00 ; 0,00 ; 1,00)', '(0,00 ; 2,00 ; 0,00)']);
    await prediction(widget).locator('button[data-value="ab"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('true');
    expect(await widget.locator('[data-matrix="ab"] .matrix-view').isVisible()).toBe(true);

    const v = await values(widget);
    const RA = Rz(rad(90));
    const RB = Rx(rad(90));
    const MA = homogeneous(RA, [0, 1, 0]);
    const MB = homogeneous(RB, [1, 0, 0]);
    expectClose(v.M.A, MA, 14);
    expectClose(v.M.B, MB, 14);
    expectClose(v.M.ba, mul4(MA, MB), 14);
    expectClose(v.M.ab, mul4(MB, MA), 14);
    expectClose(v.composed.ab.t, add(apply(RB, [0, 1, 0]), [1, 0, 0]), 14);
    expectClose(v.composed.ab.t, [1, 0, 1], 14);
    expectClose(v.composed.ba.t, [0, 2, 0], 14);
    expectClose(matrixOfQuat(v.composed.ab.q), mul(RB, RA), 14);
    expect(v.right).toEqual(['ab']);
    // the 4×4 matrices are shown whole: 16 cells, the last row 0 0 0 1
    const cells = widget.locator('[data-matrix="ab"] td');
    expect(await cells.count()).toBe(16);
    expect(await cells.nth(15).textContent()).toBe('1,000');
    expect(await widget.locator('[data-readout="origin-ab"]').textContent()).toContain(
      '(1,00 ; 0,00 ; 1,00)',
    );

    // turning about c = (1, 0, 0) by R_z(90°): t = c − R c = (1, −1, 0)
    expectClose(v.about.t, [1, -1, 0], 14);
    expectClose(v.M.about, homogeneous(RA, [1, -1, 0]), 14);
    expect(await widget.locator('[data-readout="about"]').textContent()).toContain('(1,00 ; −1,00 ; 0,00)');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a wrong guess is told so; moving c and B changes the motions; the inputs are saved', async () => {
    const { page, errors, widget } = await open();
    await prediction(widget).locator('button[data-value="ba"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('false');
    // B: no rotation, a translation (0, 0, 2); then A then B is A's motion slid by (0, 0, 2)
    await field(widget, 'angleB').fill('0');
    await field(widget, 'translationB-x').fill('0');
    await field(widget, 'translationB-z').fill('2');
    // c = (0, 1, 0.5): R_z(90°) c = (−1, 0, 0.5), so t = (1, 1, 0)
    await field(widget, 'center-x').fill('0');
    await field(widget, 'center-y').fill('1');
    await field(widget, 'center-z').fill('0,5');
    const v = await values(widget);
    expectClose(v.composed.ab.t, [0, 1, 2], 14);
    expectClose(matrixOfQuat(v.composed.ab.q), Rz(rad(90)), 14);
    // B then A: A rotates B's translation, (0, 0, 2) stays, plus t_A
    expectClose(v.composed.ba.t, [0, 1, 2], 14);
    expectClose(v.about.t, [1, 1, 0], 14);
    expectClose(
      apply(matrixOfQuat(v.about.q), [0, 1, 0.5]).map((x, i) => x + v.about.t[i]),
      [0, 1, 0.5],
      14,
    );
    expect(await lastSaved(page)).toEqual({
      angleA: 90,
      axisA: [0, 0, 1],
      translationA: [0, 1, 0],
      angleB: 0,
      axisB: [1, 0, 0],
      translationB: [0, 0, 2],
      center: [0, 1, 0.5],
      done: true,
    });
    // text that is no number gets a message, the last value stays
    await field(widget, 'center-x').fill('abc');
    expect(await widget.locator('[data-angle="center-x"] .angle-error').isVisible()).toBe(true);
    expectClose((await values(widget)).center, [0, 1, 0.5], 14);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('the rigid-motion widget, dragging c', () => {
  it('drags c in its horizontal plane: c_x and c_y change, c_z does not, and t = c − R c follows', async () => {
    const { page, errors, widget } = await open();
    const canvas = widget.locator('[data-box="about"] canvas');
    await canvas.scrollIntoViewIfNeeded();
    // the scene draws once it is in view, at its own size: the camera's aspect is then the box's
    await waitForFrameAfter(canvas, 0);
    const box = await canvas.boundingBox();
    const [x, y] = screenPoint(box, [1, 0, 0], [2.8, -3.7, 2.6]);
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x - 40, y + 15, { steps: 4 });
    await page.mouse.up();
    const read = async (name) => Number((await field(widget, name).inputValue()).replace(',', '.'));
    await expect.poll(() => read('center-x'), { message: 'dragged' }).not.toBe(1);
    const c = [await read('center-x'), await read('center-y'), await read('center-z')];
    expect(c[2]).toBe(0);
    const v = await values(widget);
    expectClose(v.center, c, 14);
    // t = c − R_z(90°) c, by the reference rotation
    const Rc = apply(Rz(rad(90)), c);
    expectClose(v.about.t, [c[0] - Rc[0], c[1] - Rc[1], c[2] - Rc[2]], 14);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await prediction(opened.widget).locator('button[data-value="ab"]').click();
    return opened;
  }, NAME);
});
