import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  DESKTOP,
  PHONE,
  canvasPixels,
  gotoLesson,
  horizontalOverflow,
  launchBrowser,
  openPage,
  screenshot,
  waitForFrameAfter,
} from './browser.js';
import { lessonAddress } from './course.js';
import { loadRotationCore } from '../../web/core/rotation-core.js';

// Lesson 2 (Euler angles) as a student uses it: each step's widget, driven from the keyboard and the fields, its
// readouts compared with the rotation core computed here in node, and its picture checked to change.

const LESSON = 'euler-angles';
const baseUrl = inject('baseUrl');
let browser;
let core;
beforeAll(async () => {
  [browser, core] = await Promise.all([launchBrowser({ locale: 'fr-FR' }), loadRotationCore()]);
});
afterAll(() => browser?.close());

const deg = (d) => (d * Math.PI) / 180;
const json = async (locator, attribute = 'data-values') => JSON.parse(await locator.getAttribute(attribute));
const expectClose = (actual, expected, digits = 12) => {
  expect(actual).toHaveLength(expected.length);
  actual.forEach((value, i) => expect(value, `entry ${i}`).toBeCloseTo(expected[i], digits));
};
/** Angles compared modulo 360° (the core wraps into (−180°, 180°]). */
const expectSameAngles = (actualRad, expectedDeg) =>
  actualRad.forEach((a, i) => expect(core.wrapAngle(a - deg(expectedDeg[i]))).toBeCloseTo(0, 6));

/** Opens the lesson at `stepId` with a clean saved state; returns the step's widget and its first canvas. */
async function openStep(stepId, widgetName, { viewport = DESKTOP } = {}) {
  const { page, errors } = await openPage(browser.context);
  await page.setViewportSize(viewport);
  await page.goto(baseUrl);
  await page.evaluate(() => localStorage.clear());
  await gotoLesson(page, lessonAddress(baseUrl, LESSON, stepId));
  const widget = page.locator(`#${stepId} .widget[data-widget="${widgetName}"]`);
  await widget.scrollIntoViewIfNeeded();
  const canvas = widget.locator('canvas').first();
  await waitForFrameAfter(canvas, 0);
  return { page, errors, widget, canvas };
}

/** Types degrees into the numeric field of the angle input named `name` (data-angle). */
async function setAngle(widget, name, degrees) {
  const field = widget.locator(`[data-angle="${name}"] input[type=text]`).first();
  await field.fill(String(degrees).replace('.', ','));
}

async function anglesOf(widget, names = ['angle-1', 'angle-2', 'angle-3']) {
  const values = [];
  for (const name of names) {
    const text = await widget.locator(`[data-angle="${name}"] input[type=text]`).first().inputValue();
    values.push(Number(text.replace(',', '.')));
  }
  return values;
}

async function pictureChanges(canvas, before) {
  await waitForFrameAfter(canvas, before.frames);
  const after = await canvasPixels(canvas);
  expect(after.digest, 'the picture changed').not.toBe(before.digest);
  expect(after.drawn / (after.width * after.height), 'the scene is drawn').toBeGreaterThan(0.01);
  return after;
}

/** Screenshots of the step at both sizes: the viewport with the widget in view, and the whole widget. */
async function screenshots(page, widget, name) {
  for (const [size, viewport] of [
    ['1280x720', DESKTOP],
    ['390x844', PHONE],
  ]) {
    await page.setViewportSize(viewport);
    await page.waitForTimeout(150);
    expect(await horizontalOverflow(page), `overflow at ${size}`).toBeLessThanOrEqual(0);
    await widget.evaluate((element) => element.scrollIntoView({ block: 'start' }));
    await page.evaluate(() => window.scrollBy(0, -60));
    await page.waitForTimeout(250);
    await screenshot(page, `lesson2-${name}-${size}`);
    await widget.screenshot({ path: `test-output/screenshots/lesson2-${name}-widget-${size}.png` });
  }
  await page.setViewportSize(DESKTOP);
}

describe('step 1, redundancy: the representation map', () => {
  it('shows one rotation in every representation, all from the core, and follows the sliders', async () => {
    const { page, errors, widget, canvas } = await openStep('redundancy', 'representation-map');
    const before = await canvasPixels(canvas);
    await widget.locator('[data-angle="angle-1"] input[type=range]').focus();
    for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowRight');
    const angles = (await anglesOf(widget)).map(deg);
    const R = core.matrixFromEuler('ZYZ', 'intrinsic', angles);
    expectClose(await json(widget.locator('[data-card=matrix] table.matrix')), R);
    expectClose(
      await json(widget.locator('[data-readout=euler]')),
      core.eulerFromMatrix('ZYZ', 'intrinsic', R).angles,
    );
    expectClose(await json(widget.locator('[data-readout=vector]')), core.rotationVectorFromMatrix(R));
    expectClose(await json(widget.locator('[data-readout=quaternion]')), core.quatFromMatrix(R));
    const axisAngle = await json(widget.locator('[data-readout="axis-angle"]'));
    expectClose(axisAngle.axis, core.axisAngleFromMatrix(R).axis);
    expect(axisAngle.angle).toBeCloseTo(core.axisAngleFromMatrix(R).angle, 12);
    const counts = await widget.locator('.card-count').allTextContents();
    expect(counts[0]).toMatch(/9 nombres − 6 contraintes = 3 degrés de liberté/);
    expect(counts.map((c) => c.match(/^\d/)[0])).toEqual(['9', '3', '3', '4', '4']);
    await pictureChanges(canvas, before);

    // θ = 0 puts the Euler card at its singularity
    await setAngle(widget, 'angle-2', 0);
    expect(await widget.locator('[data-card=euler]').getAttribute('class')).toMatch(/singular/);
    expect(await widget.locator('[data-card=quaternion] .lesson-pointer').textContent()).toMatch(
      /Quaternions/,
    );
    await setAngle(widget, 'angle-2', 45);
    expect(errors).toEqual([]);
    await screenshots(page, widget, 'redundancy');
    await page.close();
  });
});

describe('step 2, euler-sequences: the Euler explorer', () => {
  it('gives the prose’s ZYZ matrix, and any sequence and kind the student picks', async () => {
    const { page, errors, widget, canvas } = await openStep('euler-sequences', 'euler-explorer');
    const matrix = widget.locator('table.matrix');
    const prose = [-0.1268, -0.7803, 0.6124, 0.9268, 0.1268, 0.3536, -0.3536, 0.6124, 0.7071];
    expectClose(await json(matrix), prose, 4);
    // the third column does not depend on ψ: it is marked, and moving ψ leaves it as it was
    expect(await matrix.locator('td.independent-column').count()).toBe(3);
    expect(await matrix.locator('td[data-c="2"].independent-column').count()).toBe(3);
    const column = (m) => [m[2], m[5], m[8]];
    const start = await json(matrix);
    await widget.locator('[data-angle="angle-3"] input[type=range]').focus();
    await page.keyboard.press('PageUp');
    expectClose(column(await json(matrix)), column(start));

    for (const [sequence, kind] of [
      ['XYZ', 'intrinsic'],
      ['XYZ', 'extrinsic'],
      ['YXY', 'extrinsic'],
    ]) {
      const before = await canvasPixels(canvas);
      await widget.locator('select[name=sequence]').selectOption(sequence);
      await widget.locator(`input[type=radio][value=${kind}]`).check();
      await setAngle(widget, 'angle-1', 25);
      await setAngle(widget, 'angle-2', -40);
      const angles = await anglesOf(widget);
      expectClose(await json(matrix), core.matrixFromEuler(sequence, kind, angles.map(deg)));
      expect(await widget.locator('fieldset.angles legend').textContent()).toContain(sequence);
      await pictureChanges(canvas, before);
    }
    expect(errors).toEqual([]);
    await widget.locator('select[name=sequence]').selectOption('ZYZ');
    await widget.locator('input[type=radio][value=intrinsic]').check();
    await screenshots(page, widget, 'euler-sequences');
    await page.close();
  });
});

describe('step 3, intrinsic-extrinsic: the same product both ways', () => {
  it('steps both readings from the keyboard and ends in the same orientation', async () => {
    const { page, errors, widget } = await openStep('intrinsic-extrinsic', 'intrinsic-extrinsic');
    const [a, b, c] = (await anglesOf(widget)).map(deg);
    const left = widget.locator('[data-side=intrinsic] table.matrix');
    const right = widget.locator('[data-side=extrinsic] table.matrix');
    const canvases = widget.locator('canvas');
    await waitForFrameAfter(canvases.nth(1), 0);
    const player = widget.locator('.step-player');
    const idle = [await canvasPixels(canvases.nth(0)), await canvasPixels(canvases.nth(1))];

    // one step, from the keyboard: intrinsic turned about z by a, extrinsic about the fixed x by c
    await widget.locator('button[data-action=forward]').focus();
    await page.keyboard.press('Enter');
    await page.waitForFunction((el) => el.dataset.progress === '1', await player.elementHandle());
    expectClose(await json(left), core.rotationZ(a));
    expectClose(await json(right), core.rotationX(c));
    const between = widget.locator('[data-readout=between]');
    expect(await between.getAttribute('data-same')).toBe('false');
    await pictureChanges(canvases.nth(0), idle[0]);
    await pictureChanges(canvases.nth(1), idle[1]);

    // the second step: intrinsic multiplies on the right, extrinsic on the left
    await page.keyboard.press('Enter');
    await page.waitForFunction((el) => el.dataset.progress === '2', await player.elementHandle());
    expectClose(await json(left), core.matMul(core.rotationZ(a), core.rotationY(b)));
    expectClose(await json(right), core.matMul(core.rotationY(b), core.rotationX(c)));

    // play to the end: the same orientation, the core's matrix of intrinsic ZYX (a, b, c)
    await widget.locator('button[data-action=play]').click();
    await page.waitForFunction(
      (el) => el.dataset.progress === '3' && el.dataset.playing === 'false',
      await player.elementHandle(),
    );
    const final = core.matrixFromEuler('ZYX', 'intrinsic', [a, b, c]);
    expectClose(await json(left), final);
    expectClose(await json(right), final);
    expectClose(final, core.matrixFromEuler('XYZ', 'extrinsic', [c, b, a]));
    expect(await between.getAttribute('data-same')).toBe('true');

    // pause in the middle of a step, then nothing is drawn while idle
    await widget.locator('button[data-action=start]').click();
    await widget.locator('button[data-action=play]').click();
    await page.waitForTimeout(500);
    await widget.locator('button[data-action=play]').click();
    const paused = Number(await player.getAttribute('data-progress'));
    expect(paused).toBeGreaterThan(0);
    expect(paused).toBeLessThan(3);
    await page.waitForTimeout(100); // the frame already asked for by the last step of the motion
    const still = await canvasPixels(canvases.nth(0));
    await page.waitForTimeout(400);
    expect((await canvasPixels(canvases.nth(0))).frames, 'no frames while paused').toBe(still.frames);
    expect(errors).toEqual([]);
    await widget.locator('button[data-action=forward]').click();
    await page.waitForFunction((el) => el.dataset.playing === 'false', await player.elementHandle());
    await screenshots(page, widget, 'intrinsic-extrinsic');
    await page.close();
  });
});

describe('step 4, roll-pitch-yaw', () => {
  it('is Rz(Φ) Ry(Θ) Rx(Ψ) from the core, and rolling leaves the nose column alone', async () => {
    const { page, errors, widget, canvas } = await openStep('roll-pitch-yaw', 'roll-pitch-yaw');
    const matrix = widget.locator('table.matrix');
    await setAngle(widget, 'yaw', 90);
    const before = await canvasPixels(canvas);
    const nose = (m) => [m[0], m[3], m[6]];
    const start = await json(matrix);
    await widget.locator('[data-angle="roll"] input[type=range]').focus();
    for (let i = 0; i < 3; i++) await page.keyboard.press('PageUp');
    const [roll, pitch, yaw] = (await anglesOf(widget, ['roll', 'pitch', 'yaw'])).map(deg);
    const R = core.matrixFromEuler('XYZ', 'extrinsic', [roll, pitch, yaw]);
    expectClose(await json(matrix), R);
    expectClose(
      R,
      core.matMul(core.rotationZ(yaw), core.matMul(core.rotationY(pitch), core.rotationX(roll))),
    );
    expectClose(nose(await json(matrix)), nose(start));
    expect(await widget.locator('[data-readout=same]').textContent()).toMatch(/même matrice/);
    await pictureChanges(canvas, before);
    expect(errors).toEqual([]);
    await screenshots(page, widget, 'roll-pitch-yaw');
    await page.close();
  });
});

describe('step 6, gimbal-lock: the rig', () => {
  it('locks at θ = 0: coplanar rings, Rz(φ + ψ), φ and ψ the same motion, the read-back flags gimbalLock', async () => {
    const { page, errors, widget, canvas } = await openStep('gimbal-lock', 'gimbal-rig');
    const matrix = widget.locator('table.matrix');
    const readback = widget.locator('.readback');
    await setAngle(widget, 'angle-1', 30);
    await setAngle(widget, 'angle-3', 40);
    await setAngle(widget, 'angle-2', 40);
    expect(await widget.getAttribute('data-lock')).toBe('free');
    expect(await readback.getAttribute('data-gimbal-lock')).toBe('false');
    const before = await canvasPixels(canvas);

    await widget.locator('[data-angle="angle-2"] input[type=range]').focus();
    for (let i = 0; i < 40; i++) await page.keyboard.press('ArrowLeft');
    expect((await anglesOf(widget))[1]).toBe(0);
    expect(await widget.getAttribute('data-lock')).toBe('locked');
    expect(await readback.getAttribute('data-gimbal-lock')).toBe('true');
    expect(await widget.locator('[data-readout=gimbalLock]').textContent()).toBe('true');
    expectClose(await json(matrix), core.rotationZ(deg(70)));
    const read = core.eulerFromMatrix(
      'ZYZ',
      'intrinsic',
      core.matrixFromEuler('ZYZ', 'intrinsic', [30, 0, 40].map(deg)),
    );
    expectClose(await json(readback, 'data-angles'), read.angles);
    expectSameAngles(read.angles, [70, 0, 0]);
    expect(await widget.locator('[data-readout=collapsed]').textContent()).toMatch(/φ\s*\+\s*ψ/);
    await pictureChanges(canvas, before);

    // (30°, 0, 40°) and (50°, 0, 20°): φ and ψ make the same motion, only the sum counts
    const locked = await json(matrix);
    await setAngle(widget, 'angle-1', 50);
    await setAngle(widget, 'angle-3', 20);
    expectClose(await json(matrix), locked);

    // near the lock, a 0.2° nudge about x₀ makes φ and ψ jump (the prose's numbers)
    await setAngle(widget, 'angle-1', 30);
    await setAngle(widget, 'angle-3', 40);
    await setAngle(widget, 'angle-2', 0.1);
    expect(await widget.getAttribute('data-lock')).toBe('near');
    await widget.locator('input[name=nudge]').check();
    const nudged = core.eulerFromMatrix(
      'ZYZ',
      'intrinsic',
      core.matMul(core.rotationX(deg(0.2)), core.matrixFromEuler('ZYZ', 'intrinsic', [30, 0.1, 40].map(deg))),
    );
    expectClose(await json(readback, 'data-angles'), nudged.angles);
    expect(await widget.locator('[data-readout=angles]').textContent()).toBe('(−60° ; 0,17° ; 130°)');
    await widget.locator('input[name=nudge]').uncheck();

    // a Tait–Bryan rig locks at 90°
    await widget.locator('select[name=sequence]').selectOption('ZYX');
    await setAngle(widget, 'angle-2', 90);
    expect(await widget.getAttribute('data-lock')).toBe('locked');
    expect(await widget.locator('.pointer .lesson-pointer').textContent()).toMatch(/Quaternions/);
    await widget.locator('select[name=sequence]').selectOption('ZYZ');
    await setAngle(widget, 'angle-2', 0);
    expect(errors).toEqual([]);
    await screenshots(page, widget, 'gimbal-lock');
    await page.close();
  });
});

describe('step 7, angles-from-matrix: reading the angles back', () => {
  it('shows both solutions away from the lock and moves along the family at the lock', async () => {
    const { page, errors, widget, canvas } = await openStep('angles-from-matrix', 'euler-extraction');
    const readback = widget.locator('.readback');
    const M = (angles) => core.matrixFromEuler('ZYZ', 'intrinsic', angles.map(deg));
    expectSameAngles(await json(readback, 'data-angles'), [30, 45, 60]);

    const before = await canvasPixels(canvas);
    await setAngle(widget, 'angle-2', -45);
    const read = core.eulerFromMatrix('ZYZ', 'intrinsic', M([30, -45, 60]));
    expectClose(await json(readback, 'data-angles'), read.angles);
    expectClose(await json(readback, 'data-alternative'), read.alternative);
    expectSameAngles(read.angles, [-150, 45, -120]);
    expectSameAngles(read.alternative, [30, -45, 60]);
    expect(await widget.locator('[data-readout=angles]').textContent()).toBe('(−150° ; 45° ; −120°)');
    expect(await widget.locator('[data-solution=alternative]').isVisible()).toBe(true);
    await pictureChanges(canvas, before);

    // at the lock: (30°, 0, 40°) reads (70°, 0, 0) and the family slider keeps the matrix
    await setAngle(widget, 'angle-2', 0);
    await setAngle(widget, 'angle-3', 40);
    expect(await readback.getAttribute('data-gimbal-lock')).toBe('true');
    expectSameAngles(await json(readback, 'data-angles'), [70, 0, 0]);
    const family = widget.locator('.family');
    expect(await family.isVisible()).toBe(true);
    await widget.locator('[data-angle="free"] input[type=range]').focus();
    for (let i = 0; i < 25; i++) await page.keyboard.press('ArrowRight');
    const member = await json(family, 'data-angles');
    expectSameAngles(member, [45, 0, 25]);
    expect(
      core.geodesicAngleMatrices(core.matrixFromEuler('ZYZ', 'intrinsic', member), M([30, 0, 40])),
    ).toBeLessThan(1e-12);
    expect(Number(await family.getAttribute('data-error'))).toBeLessThan(1e-12);

    // ZYX at Θ = 90°: (30°, 90°, 40°) reads back as (−10°, 90°, 0)
    await widget.locator('select[name=sequence]').selectOption('ZYX');
    await setAngle(widget, 'angle-2', 90);
    await setAngle(widget, 'angle-1', 30);
    expectSameAngles(await json(readback, 'data-angles'), [-10, 90, 0]);

    // a random rotation: a new matrix, read back by the core
    const shown = await json(widget.locator('table.matrix'));
    await widget.locator('button.random').click();
    const random = await anglesOf(widget);
    const matrix = await json(widget.locator('table.matrix'));
    expect(matrix).not.toEqual(shown);
    expectClose(matrix, core.matrixFromEuler('ZYX', 'intrinsic', random.map(deg)));
    expectClose(
      await json(readback, 'data-angles'),
      core.eulerFromMatrix('ZYX', 'intrinsic', core.matrixFromEuler('ZYX', 'intrinsic', random.map(deg)))
        .angles,
    );
    await widget.locator('select[name=sequence]').selectOption('ZYZ');
    await setAngle(widget, 'angle-1', 30);
    await setAngle(widget, 'angle-2', 0);
    await setAngle(widget, 'angle-3', 40);
    expect(errors).toEqual([]);
    await screenshots(page, widget, 'angles-from-matrix');
    await page.close();
  });
});

describe('lesson 2 in English', () => {
  it('translates every widget (no key shows) and keeps working', async () => {
    const { page, errors } = await openStep('redundancy', 'representation-map');
    await page.click('.language-switch button[data-lang="en"]');
    await page.waitForFunction(() => document.documentElement.lang === 'en');
    const text = await page.locator('main').innerText();
    expect(text).not.toMatch(/\b(l2|map|explorer|ie|rpy|gimbal|extract)\.[a-z]+[A-Z]?\w*\b/);
    expect(text).toContain('One rotation, five representations');
    expect(text).toContain('Gimbal lock: three nested rings');
    const widget = page.locator('#gimbal-lock .widget[data-widget="gimbal-rig"]');
    await widget.scrollIntoViewIfNeeded();
    await setAngle(widget, 'angle-2', 0);
    expect(await widget.locator('[data-readout=lock]').textContent()).toMatch(
      /^Gimbal lock: the rings z and z″/,
    );
    expect(errors).toEqual([]);
    await screenshots(page, widget, 'gimbal-lock-en');
    await page.close();
  });
});
