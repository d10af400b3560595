import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { PerspectiveCamera, Vector3 } from 'three';
import {
  DESKTOP,
  PHONE,
  SCREENSHOTS,
  canvasPixels,
  gotoLesson,
  horizontalOverflow,
  launchBrowser,
  openPage,
  screenshot,
  waitForFrameAfter,
} from './browser.js';
import { lessonAddress, readyLessons } from './course.js';
import { loadRotationCore } from '../../web/core/rotation-core.js';
import { STRINGS } from '../../web/i18n/strings.js';
import { join } from 'node:path';

// The first lesson's widgets, driven as a student would: click, type, use the keyboard, drag; every readout is
// compared with the core computed here in node, and every control that moves something must change the picture.

const LESSON = 'frames-cosine';
const baseUrl = inject('baseUrl');
let browser;
let core;
beforeAll(async () => {
  [browser, core] = await Promise.all([launchBrowser({ locale: 'fr-FR' }), loadRotationCore()]);
});
afterAll(() => browser?.close());

const deg = (d) => (d * Math.PI) / 180;
const values = async (locator) => JSON.parse(await locator.getAttribute('data-values'));
/** a number as the French readouts print it */
const fr = (value, digits = 3) => {
  let text = value.toFixed(digits);
  if (/^-0\.?0*$/.test(text)) text = text.slice(1);
  return text.replace('.', ',').replace('-', '−');
};
const expectClose = (actual, expected, digits = 12) =>
  expected.forEach((value, i) => expect(actual[i], `entry ${i}`).toBeCloseTo(value, digits));

/** Opens the lesson at `stepId` with a clean state; returns the `index`-th widget of the step and its canvas. */
async function openStep(stepId, name, { lessonId = LESSON, viewport = DESKTOP } = {}) {
  const { page, errors } = await openPage(browser.context);
  await page.setViewportSize(viewport);
  await page.goto(baseUrl);
  await page.evaluate(() => localStorage.clear());
  await gotoLesson(page, lessonAddress(baseUrl, lessonId, stepId));
  const widget = page.locator(`#${stepId} .widget[data-widget="${name}"]`);
  expect(await widget.getAttribute('data-ready'), `${name} mounted`).toBe('true');
  await widget.scrollIntoViewIfNeeded();
  const canvas = widget.locator('canvas');
  await waitForFrameAfter(canvas, 0);
  return { page, errors, widget, canvas };
}

/** Runs `action`, then waits for a new frame and checks that the picture changed. */
async function expectPictureChange(canvas, action, what) {
  const before = await canvasPixels(canvas);
  await action();
  await waitForFrameAfter(canvas, before.frames);
  const after = await canvasPixels(canvas);
  expect(after.digest, `the picture changes: ${what}`).not.toBe(before.digest);
  expect(after.drawn / (after.width * after.height), 'not blank').toBeGreaterThan(0.01);
}

/** A coordinate or angle field of a widget, by its data-angle name. */
const field = (widget, name) => widget.locator(`[data-angle="${name}"] input[type=text]`);

describe('step 1, points-frames: frame-handedness', () => {
  it('flips one axis: x × y (from the core) points against z, the frame reads left-handed; two flips: right-handed', async () => {
    const { page, errors, widget, canvas } = await openStep('points-frames', 'frame-handedness');
    const handedness = widget.locator('[data-readout="handedness"]');
    const cross = widget.locator('[data-readout="cross"]');
    expect(await handedness.getAttribute('data-handed')).toBe('right');
    expect(await handedness.textContent()).toContain('direct');
    expect(await cross.textContent()).toBe('x × y = (0 ; 0 ; 1) = z');

    await expectPictureChange(canvas, () => widget.locator('input[data-axis="z"]').check(), 'flip z');
    const z = [0, 0, -1];
    const crossXY = core.matApply(core.crossMatrix([1, 0, 0]), [0, 1, 0]);
    const det = core.matDeterminant(core.matrixFromFrameAxes([1, 0, 0], [0, 1, 0], z));
    expect(det).toBeCloseTo(-1, 12);
    expect(await cross.textContent()).toBe(`x × y = (0 ; 0 ; ${fr(crossXY[2], 0)}) = −z`);
    expect(await handedness.getAttribute('data-handed')).toBe('left');
    expect(await handedness.textContent()).toBe(`Repère indirect (main gauche) : det = ${fr(det, 0)}`);
    expect(await widget.locator('[data-readout="flips"]').textContent()).toContain('miroir');

    // a second flip, from the keyboard: right-handed again (a half-turn about the third axis, x)
    await widget.locator('input[data-axis="y"]').focus();
    await page.keyboard.press('Space');
    expect(await widget.locator('input[data-axis="y"]').isChecked()).toBe(true);
    expect(await handedness.getAttribute('data-handed')).toBe('right');
    expect(await widget.locator('[data-readout="flips"]').textContent()).toContain('demi-tour autour de x');
    expect(await cross.textContent()).toBe('x × y = (0 ; 0 ; −1) = z');
    expect(errors).toEqual([]);
    await page.close();
  });
});

/** Where the point of point-in-frame is on screen: the widget's camera, rebuilt here with three.js. */
function screenPoint(box, p, cameraPosition) {
  const camera = new PerspectiveCamera(44, box.width / box.height, 0.05, 50);
  camera.up.set(0, 0, 1);
  camera.position.set(...cameraPosition);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  const ndc = new Vector3(...p).project(camera);
  return [box.x + ((ndc.x + 1) / 2) * box.width, box.y + ((1 - ndc.y) / 2) * box.height];
}

describe('step 1, points-frames: point-in-frame', () => {
  it('reads v = v1 x + v2 y + v3 z as the fields and the slider move it; v3 = 0 puts it in the (x, y) plane', async () => {
    const { page, errors, widget, canvas } = await openStep('points-frames', 'point-in-frame');
    const combination = widget.locator('[data-readout="combination"]');
    expect(await combination.textContent()).toBe('v = 0,60 x + 1,40 y + 0,90 z = (0,60 ; 1,40 ; 0,90)');

    await expectPictureChange(canvas, () => field(widget, 'v3').fill('0'), 'v3 = 0');
    expect(await combination.textContent()).toBe('v = 0,60 x + 1,40 y + 0,00 z = (0,60 ; 1,40 ; 0,00)');
    await field(widget, 'v1').fill('-0,5');
    expect(await combination.textContent()).toContain('v = −0,50 x + 1,40 y');
    expect(await widget.locator('[data-readout="dots"]').textContent()).toContain('v₁ = v · x = −0,50');

    await widget.locator('[data-angle="v2"] input[type=range]').focus();
    for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowLeft');
    expect(await field(widget, 'v2').inputValue()).toBe('1,20');

    await field(widget, 'v2').fill('abc');
    expect(await widget.locator('[data-angle="v2"] .angle-error').textContent()).toContain(
      '« abc » n’est pas un nombre',
    );
    await field(widget, 'v2').fill('9');
    expect(await widget.locator('[data-angle="v2"] .angle-error').textContent()).toContain('entre -2 et 2');
    expect(await combination.textContent()).toContain('+ 1,20 y');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('drags the point in its horizontal plane: v1 and v2 change, v3 does not', async () => {
    const { page, errors, widget, canvas } = await openStep('points-frames', 'point-in-frame');
    const box = await canvas.boundingBox();
    const [x, y] = screenPoint(box, [0.6, 1.4, 0.9], [3.2, 2.4, 2.0]);
    const before = await canvasPixels(canvas);
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x - 30, y + 10, { steps: 4 });
    await page.mouse.up();
    await waitForFrameAfter(canvas, before.frames);
    const v1 = Number((await field(widget, 'v1').inputValue()).replace(',', '.'));
    const v2 = Number((await field(widget, 'v2').inputValue()).replace(',', '.'));
    expect([v1, v2], 'dragged').not.toEqual([0.6, 1.4]);
    expect(await field(widget, 'v3').inputValue()).toBe('0,90');
    expect((await canvasPixels(canvas)).digest).not.toBe(before.digest);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('step 3, cosine-form: cosine-matrix', () => {
  it('30° about k₀: focusing entries shows i₀·i₁ = cos 30°, i₀·j₁ = cos 120° = −0.5, k₀·k₁ = 1 (the core’s entries)', async () => {
    const { page, errors, widget, canvas } = await openStep('cosine-form', 'cosine-matrix');
    for (const [name, value] of [
      ['angle-1', '30'],
      ['angle-2', '0'],
      ['angle-3', '0'],
    ])
      await field(widget, name).fill(value);
    const R = core.matrixFromEuler('ZYX', 'intrinsic', [deg(30), 0, 0]);
    expectClose(await values(widget.locator('table.matrix')), R);
    expectClose(R, core.rotationZ(deg(30)));
    const readout = widget.locator('[data-readout="cosine"]');
    const cells = widget.locator('table.matrix td');

    await cells.nth(0).focus();
    expect(await readout.textContent()).toBe(`Ligne 1, colonne 1 : i₀ · i₁ = cos 30,0° = ${fr(R[0])}`);
    expect(fr(R[0])).toBe('0,866');

    await expectPictureChange(canvas, () => page.keyboard.press('ArrowRight'), 'entry (1, 2) chosen');
    expect(await cells.nth(1).evaluate((cell) => cell === document.activeElement)).toBe(true);
    const entry = JSON.parse(await readout.getAttribute('data-entry'));
    expect(entry).toMatchObject({ r: 0, c: 1 });
    expect(entry.value).toBeCloseTo(R[1], 12);
    expect(entry.degrees).toBeCloseTo(120, 9);
    expect(await readout.textContent()).toBe('Ligne 1, colonne 2 : i₀ · j₁ = cos 120,0° = −0,500');

    await cells.nth(8).hover();
    expect(await readout.textContent()).toBe('Ligne 3, colonne 3 : k₀ · k₁ = cos 0,0° = 1,000');
    await cells.nth(3).click();
    expect(await readout.textContent()).toBe(`Ligne 2, colonne 1 : j₀ · i₁ = cos 60,0° = ${fr(R[3])}`);
    expect(await widget.locator('[data-readout="rows"]').textContent()).toContain('j₀ dans le repère 1');

    // a general rotation: every entry is the cosine of the angle the core finds between the two axes
    await field(widget, 'angle-2').fill('40');
    await field(widget, 'angle-3').fill('-25');
    const G = core.matrixFromEuler('ZYX', 'intrinsic', [deg(30), deg(40), deg(-25)]);
    await cells.nth(5).focus();
    const general = JSON.parse(await readout.getAttribute('data-entry'));
    expect(general.value).toBeCloseTo(G[5], 12);
    expect(Math.cos(deg(general.degrees))).toBeCloseTo(G[5], 9);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('step 4, change-of-frame: point-two-frames', () => {
  it('the frame of step 2 and p¹ = (1, 2, 3) give p⁰ = (3, 1, 2); turning frame 1 changes p¹, not p⁰', async () => {
    const { page, errors, widget, canvas } = await openStep('change-of-frame', 'point-two-frames');
    await expectPictureChange(canvas, () => widget.locator('button.preset').click(), 'preset frame');
    const R = core.matrixFromFrameAxes([0, 1, 0], [0, 0, 1], [1, 0, 0]);
    expectClose(await values(widget.locator('table.matrix')), R);
    for (const [i, value] of ['1', '2', '3'].entries()) await field(widget, `p1-${i + 1}`).fill(value);
    const p0 = await values(widget.locator('[data-readout="p0"]'));
    expectClose(p0, core.matApply(R, [1, 2, 3]));
    expectClose(p0, [3, 1, 2]);
    expect(await widget.locator('[data-readout="p0"]').textContent()).toContain('(3,000 ; 1,000 ; 2,000)');
    expect(await field(widget, 'p0-1').inputValue()).toBe('3');

    await field(widget, 'angle-1').fill('45');
    const R2 = core.matrixFromEuler('ZYX', 'intrinsic', [deg(45), 0, deg(90)]);
    expectClose(await values(widget.locator('[data-readout="p0"]')), p0);
    const p1 = await values(widget.locator('[data-readout="p1"]'));
    expectClose(p1, core.matApply(core.matTranspose(R2), p0));
    expect(p1[0]).not.toBeCloseTo(1, 3);

    // and back: typing p⁰ gives p¹ = ⁰R₁ᵀ p⁰
    await field(widget, 'p0-2').fill('-1,5');
    const typed = [p0[0], -1.5, p0[2]];
    expectClose(
      await values(widget.locator('[data-readout="p1"]')),
      core.matApply(core.matTranspose(R2), typed),
    );
    await widget.locator('input[type=radio][value="frame0"]').check();
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('step 5, inverse-transpose: inverse-transpose', () => {
  it('swapping the frames shows ¹R₀ = ⁰R₁ᵀ, and ⁰R₁ᵀ ⁰R₁ stays I whatever the turn', async () => {
    const { page, errors, widget, canvas } = await openStep('inverse-transpose', 'inverse-transpose');
    const R = core.matrixFromEuler('ZYX', 'intrinsic', [deg(30), 0, 0]);
    expectClose(await values(widget.locator('[data-matrix="direct"] table')), R);
    expect(await widget.locator('[data-matrix="inverse"]').isVisible()).toBe(false);

    const swap = widget.locator('button.swap');
    await expectPictureChange(canvas, () => swap.click(), 'swap the frames');
    expect(await swap.getAttribute('aria-pressed')).toBe('true');
    expect(await widget.locator('[data-matrix="inverse"]').isVisible()).toBe(true);
    expect(await widget.locator('[data-matrix="direct"]').isVisible()).toBe(false);
    const inverse = await values(widget.locator('[data-matrix="inverse"] table'));
    expectClose(inverse, core.matTranspose(R));
    expectClose(inverse, core.rotationZ(deg(-30)));

    await widget.locator('[data-angle="angle-2"] input[type=range]').focus();
    for (let i = 0; i < 25; i++) await page.keyboard.press('ArrowRight');
    await field(widget, 'angle-3').fill('-70');
    const G = core.matrixFromEuler('ZYX', 'intrinsic', [deg(30), deg(25), deg(-70)]);
    expectClose(await values(widget.locator('[data-matrix="inverse"] table')), core.matTranspose(G));
    const product = await values(widget.locator('[data-matrix="product"] table'));
    expectClose(product, core.matMul(core.matTranspose(G), G));
    expectClose(product, [1, 0, 0, 0, 1, 0, 0, 0, 1], 12);
    expect(await widget.locator('[data-matrix="product"] td').first().textContent()).toBe('1,000');
    expect(await widget.locator('[data-readout="defect"]').textContent()).toMatch(/‖⁰R₁ᵀ ⁰R₁ − I‖ = \d/);

    await page.keyboard.press('Tab'); // keyboard reaches the swap button back
    await swap.focus();
    await page.keyboard.press('Enter');
    expect(await swap.getAttribute('aria-pressed')).toBe('false');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('step 6, elementary-rotations: order-matters', () => {
  it('Ry(90°)Rx(90°) sends i₀ to −k₀, Rx(90°)Ry(90°) sends it to j₀ (core.matMul); the angle is the student’s', async () => {
    const { page, errors, widget, canvas } = await openStep('elementary-rotations', 'order-matters');
    const [left, right] = [widget.locator('[data-side="left"]'), widget.locator('[data-side="right"]')];
    const Rx = core.rotationX(deg(90));
    const Ry = core.rotationY(deg(90));
    expectClose(await values(left.locator('table')), core.matMul(Ry, Rx));
    expectClose(await values(right.locator('table')), core.matMul(Rx, Ry));
    expectClose(await values(left.locator('[data-readout="image"]')), [0, 0, -1]);
    expectClose(await values(right.locator('[data-readout="image"]')), [0, 1, 0]);
    expect(await left.locator('[data-readout="image"]').textContent()).toBe(
      'D’abord x, puis y : i₀ ↦ (0,000 ; 0,000 ; −1,000)',
    );
    const apart = Number(await widget.locator('[data-readout="difference"]').getAttribute('data-degrees'));
    expect(apart).toBeCloseTo(
      (core.geodesicAngleMatrices(core.matMul(Ry, Rx), core.matMul(Rx, Ry)) * 180) / Math.PI,
      9,
    );

    await expectPictureChange(canvas, () => field(widget, 'theta').fill('45'), 'θ = 45°');
    const [Ax, Ay] = [core.rotationX(deg(45)), core.rotationY(deg(45))];
    expectClose(await values(left.locator('table')), core.matMul(Ay, Ax));
    await expectPictureChange(
      canvas,
      () => widget.locator('.stages input[value="1"]').check(),
      'after the first rotation only',
    );
    await widget.locator('[data-choice="first"]').selectOption('Z');
    expectClose(await values(left.locator('table')), core.matMul(core.rotationZ(deg(45)), Ax));
    await field(widget, 'theta').fill('0,01');
    expect(await widget.locator('[data-readout="difference"]').textContent()).toContain('diffèrent');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('mounts with the same props in lesson 2 (step order-matters), when that lesson is ready', async () => {
    if (!readyLessons().some((l) => l.id === 'euler-angles')) return;
    const { page, errors, widget } = await openStep('order-matters', 'order-matters', {
      lessonId: 'euler-angles',
    });
    expectClose(
      await values(widget.locator('[data-side="left"] table')),
      core.matMul(core.rotationY(deg(90)), core.rotationX(deg(90))),
    );
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('step 7, is-rotation: matrix-editor', () => {
  it('presets and typed matrices: the core’s verdict, defect and determinant; bad text gets a message', async () => {
    const { page, errors, widget, canvas } = await openStep('is-rotation', 'matrix-editor');
    const verdict = widget.locator('[data-readout="verdict"]');
    const orthogonality = widget.locator('[data-readout="orthogonality"]');
    const determinant = widget.locator('[data-readout="determinant"]');
    const number = async (locator) => Number(await locator.getAttribute('data-value'));
    expect(await verdict.getAttribute('data-kind')).toBe('rotation');

    const cases = [
      ['reflection', [1, 0, 0, 0, 1, 0, 0, 0, -1], 'reflection'],
      ['shear', [1, 0.5, 0, 0, 1, 0, 0, 0, 1], 'other'],
      ['scaling', [2, 0, 0, 0, 2, 0, 0, 0, 2], 'other'],
      ['rotation', [0, 0, 1, 1, 0, 0, 0, 1, 0], 'rotation'],
    ];
    for (const [preset, m, kind] of cases) {
      await expectPictureChange(canvas, () => widget.locator(`[data-preset="${preset}"]`).click(), preset);
      const defect = core.rotationDefect(m);
      expect(await verdict.getAttribute('data-kind'), preset).toBe(kind);
      expect(await number(orthogonality)).toBeCloseTo(defect.orthogonality, 12);
      expect(await number(determinant)).toBeCloseTo(defect.determinant, 12);
    }
    expect(await number(widget.locator('[data-readout="orthogonality"]'))).toBeCloseTo(0, 12);
    expect(await widget.locator('[data-readout="explain"]').textContent()).toContain('120,0°');

    // the lesson's numbers: 0.75 for the shear, 3√3 for 2I
    await widget.locator('[data-preset="shear"]').click();
    expect(await orthogonality.textContent()).toContain('0,750');
    await widget.locator('[data-preset="scaling"]').click();
    expect(await orthogonality.textContent()).toContain('5,196');
    expect(await determinant.textContent()).toBe('det M = 8,0000');

    // typing: a decimal comma is a number; bad text is refused with a message and the matrix kept
    const cell = (r, c) => widget.locator(`.matrix-grid input[data-r="${r}"][data-c="${c}"]`);
    await widget.locator('[data-preset="identity"]').click();
    await cell(0, 1).fill('0,01');
    const perturbed = [1, 0.01, 0, 0, 1, 0, 0, 0, 1];
    expect(await number(orthogonality)).toBeCloseTo(core.rotationDefect(perturbed).orthogonality, 12);
    expect(await verdict.getAttribute('data-kind')).toBe('other');
    await cell(2, 2).fill('abc');
    const message = widget.locator('.matrix-input-error');
    expect(await message.textContent()).toBe('Ligne 3, colonne 3 : « abc » n’est pas un nombre.');
    expect(await cell(2, 2).getAttribute('aria-invalid')).toBe('true');
    expect(await number(orthogonality)).toBeCloseTo(core.rotationDefect(perturbed).orthogonality, 12);
    await cell(2, 2).fill('');
    expect(await message.textContent()).toContain('case vide');
    await cell(2, 2).fill('-1.0');
    expect(await message.isVisible()).toBe(false);
    expect(await number(determinant)).toBeCloseTo(core.matDeterminant([1, 0.01, 0, 0, 1, 0, 0, 0, -1]), 12);

    // the nearest rotation (for det < 0 the nearest rotation, not the mirror)
    await widget.locator('[data-action="nearest"]').click();
    expect(await verdict.getAttribute('data-kind')).toBe('rotation');
    const nearest = core.nearestRotation([1, 0.01, 0, 0, 1, 0, 0, 0, -1]);
    expect(Number((await cell(0, 0).inputValue()).replace(',', '.'))).toBeCloseTo(nearest[0], 5);

    // a singular matrix: a message, no crash
    await widget.locator('[data-preset="identity"]').click();
    await cell(0, 0).fill('0');
    expect(await verdict.getAttribute('data-kind')).toBe('singular');
    await widget.locator('[data-action="nearest"]').click();
    expect(await widget.locator('[data-readout="action"]').textContent()).toContain('singulière');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('the lesson page at desktop and phone widths', () => {
  const steps = [
    ['points-frames', 'frame-handedness'],
    ['points-frames', 'point-in-frame'],
    ['cosine-form', 'cosine-matrix'],
    ['change-of-frame', 'point-two-frames'],
    ['inverse-transpose', 'inverse-transpose'],
    ['elementary-rotations', 'order-matters'],
    ['is-rotation', 'matrix-editor'],
  ];
  it.each([
    ['1280x720', DESKTOP],
    ['390x844', PHONE],
  ])('at %s: every widget drawn, no overflow, no untranslated key; screenshots', async (size, viewport) => {
    const { page, errors } = await openPage(browser.context);
    await page.setViewportSize(viewport);
    await page.goto(baseUrl);
    await page.evaluate(() => localStorage.clear()); // the widgets as a student first sees them, in French
    await gotoLesson(page, lessonAddress(baseUrl, LESSON));
    expect(await horizontalOverflow(page)).toBe(0);
    for (const [step, name] of steps) {
      const widget = page.locator(`#${step} .widget[data-widget="${name}"]`);
      await widget.evaluate((el) => el.scrollIntoView({ block: 'start' }));
      await page.evaluate(() => window.scrollBy(0, -60));
      const canvas = widget.locator('canvas');
      await waitForFrameAfter(canvas, 0);
      const pixels = await canvasPixels(canvas);
      expect(pixels.drawn / (pixels.width * pixels.height), `${name} drawn`).toBeGreaterThan(0.01);
      const text = await widget.innerText();
      const shownKeys = Object.keys(STRINGS).filter((key) => text.includes(key));
      expect(shownKeys, `${name}: string keys shown instead of their text`).toEqual([]);
      const box = await widget.boundingBox();
      expect(box.x + box.width, `${name} fits`).toBeLessThanOrEqual(viewport.width);
      await screenshot(page, `lesson1-${name}-${size}`);
      if (viewport === PHONE)
        await widget.screenshot({ path: join(SCREENSHOTS, `lesson1-${name}-widget-${size}.png`) });
    }
    // the same page in English: the widgets follow the switch
    await page.locator('button[lang="en"], [data-lang="en"]').first().click();
    await page.waitForFunction(() => document.documentElement.lang === 'en');
    const editor = page.locator('#is-rotation .widget[data-widget="matrix-editor"]');
    expect(await editor.locator('.widget-title').textContent()).toBe('Is it a rotation?');
    expect(errors).toEqual([]);
    await page.close();
  });
});
