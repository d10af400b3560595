import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  expectClose,
  field,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  widgetTestbed,
} from './kit.js';
import { PI, matrixOfQuat, qaxis, qconj, qmul, qrotate } from '../../core/reference.js';

// The skinned-arm widget alone on its page: the arm deformed by the core's skinning batch, LBS and DLB side by side.
// Every vertex it shows is checked against LBS by 4×4 matrices and DLB by quaternion products written here from
// tests/core/reference.js (not the core), and the elbow's cross-section against the shoelace area of its ring.

const NAME = 'skinned-arm';
const bed = widgetTestbed(NAME, { twistDeg: 90, bendDeg: 30 });
const open = bed.open;
const JOINT = [1.2, 0, 0];
const sub = (a, b) => a.map((x, i) => x - b[i]);
const add = (a, b) => a.map((x, i) => x + b[i]);

/** the forearm's motion: q = bend(z) · twist(x) about the elbow c, x ↦ q (x − c) q* + c */
function forearm(twistDeg, bendDeg) {
  const q = qmul(qaxis([0, 0, 1], (bendDeg * PI) / 180), qaxis([1, 0, 0], (twistDeg * PI) / 180));
  return { q, t: sub(JOINT, qrotate(q, JOINT)) };
}

function lbs(bones, weights, v) {
  const m = [0, 1].map((b) => {
    const r = matrixOfQuat(bones[b].q);
    return [
      ...r.slice(0, 3),
      bones[b].t[0],
      ...r.slice(3, 6),
      bones[b].t[1],
      ...r.slice(6, 9),
      bones[b].t[2],
    ];
  });
  const sum = m[0].map((x, c) => weights[0] * x + weights[1] * m[1][c]);
  return [0, 1, 2].map(
    (r) => sum[4 * r] * v[0] + sum[4 * r + 1] * v[1] + sum[4 * r + 2] * v[2] + sum[4 * r + 3],
  );
}

function dlb(bones, weights, v) {
  const duals = bones.map(({ q, t }) => qmul([0, ...t], q).map((x) => x / 2));
  const side = bones[1].q.reduce((s, x, c) => s + x * bones[0].q[c], 0) < 0 ? -1 : 1;
  const w = [weights[0], side * weights[1]];
  const r = bones[0].q.map((x, c) => w[0] * x + w[1] * bones[1].q[c]);
  const d = duals[0].map((x, c) => w[0] * x + w[1] * duals[1][c]);
  const n = Math.hypot(...r);
  const rn = r.map((x) => x / n);
  const t = qmul(
    d.map((x) => x / n),
    qconj(rn),
  );
  return add(qrotate(rn, v), [2 * t[1], 2 * t[2], 2 * t[3]]);
}

/** ½ |Σ pₖ × pₖ₊₁| of a ring given as 3 numbers per point */
function shoelace(flat) {
  const n = flat.length / 3;
  const a = [0, 0, 0];
  for (let k = 0; k < n; k++) {
    const p = flat.slice(3 * k, 3 * k + 3);
    const q = flat.slice(3 * ((k + 1) % n), 3 * ((k + 1) % n) + 3);
    a[0] += p[1] * q[2] - p[2] * q[1];
    a[1] += p[2] * q[0] - p[0] * q[2];
    a[2] += p[0] * q[1] - p[1] * q[0];
  }
  return Math.hypot(...a) / 2;
}

async function values(widget) {
  return json(widget.locator('.arm-areas'));
}

/** every vertex shown, and the elbow's ring, as the references give them */
function expectReference(v) {
  const bones = [{ q: [1, 0, 0, 0], t: [0, 0, 0] }, forearm(v.twistDeg, v.bendDeg)];
  expectClose(v.forearm.q, bones[1].q);
  expectClose(v.forearm.t, bones[1].t);
  for (const s of v.samples) {
    expect(s.bones).toEqual([0, 1]);
    expectClose(s.lbs, lbs(bones, s.weights, s.rest));
    expectClose(s.dlb, dlb(bones, s.weights, s.rest));
  }
  const n = v.joint.rest.length / 3;
  for (let k = 0; k < n; k++) {
    const rest = v.joint.rest.slice(3 * k, 3 * k + 3);
    expectClose(v.joint.lbs.slice(3 * k, 3 * k + 3), lbs(bones, [0.5, 0.5], rest));
    expectClose(v.joint.dlb.slice(3 * k, 3 * k + 3), dlb(bones, [0.5, 0.5], rest));
  }
  const restArea = shoelace(v.joint.rest);
  expect(v.restArea).toBeCloseTo(restArea, 12);
  expect(v.lbsShare).toBeCloseTo(shoelace(v.joint.lbs) / restArea, 9);
  expect(v.dlbShare).toBeCloseTo(shoelace(v.joint.dlb) / restArea, 9);
}

describe('the skinned-arm widget', () => {
  it('hides the areas until the student guesses; at a half-turn twist LBS’s elbow collapses and DLB’s keeps its area', async () => {
    const { page, errors, widget, canvas } = await open();
    const areas = widget.locator('.arm-areas');
    const prediction = widget.locator('[data-prediction="half-turn-wrist"]');
    expect(await areas.isVisible()).toBe(false);
    let v = await values(widget);
    expect(v.vertices).toBe(65 * 48);
    expectReference(v);
    await prediction.locator('button[data-value="collapses"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await areas.isVisible()).toBe(true);

    const before = await canvasPixels(canvas);
    await widget.locator('[data-action="half-turn"]').click();
    v = await values(widget);
    expect(v.twistDeg).toBe(180);
    expectReference(v);
    expect(v.lbsShare, 'the candy wrapper').toBeLessThan(1e-3);
    expect(v.dlbShare).toBeGreaterThan(0.99);
    expect(await widget.locator('[data-readout="lbs"]').textContent()).toContain('0,0 %');
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'the arms twist').not.toBe(before.digest);
    expect(await lastSaved(page)).toEqual({ twistDeg: 180, bendDeg: 30, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('follows the twist and bend typed in, with every vertex where the references put it; a wrong guess is judged wrong', async () => {
    const { page, errors, widget } = await open({ props: { twistDeg: 0, bendDeg: 0, rings: 33 } });
    await widget.locator('[data-prediction="half-turn-wrist"] button[data-value="keeps"]').click();
    expect(await widget.locator('[data-prediction="half-turn-wrist"]').getAttribute('data-correct')).toBe(
      'false',
    );
    let v = await values(widget);
    expect(v.vertices).toBe(33 * 48);
    expect(v.lbsShare).toBeCloseTo(1, 12);
    expect(v.dlbShare).toBeCloseTo(1, 12);
    await field(widget, 'bend').fill('90');
    await field(widget, 'twist').fill('-120');
    v = await values(widget);
    expect([v.twistDeg, v.bendDeg]).toEqual([-120, 90]);
    expectReference(v);
    expect(v.lbsShare).toBeLessThan(v.dlbShare);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('carries the step’s goal and comes back with the student’s twist and bend', async () => {
    const goal = { fr: 'Voir LBS s’écraser en torsion.', en: 'See LBS collapse under a twist.' };
    const { page, errors, widget } = await open({
      props: { goal, predict: false },
      saved: { twistDeg: 150, bendDeg: -40, done: true },
    });
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('true');
    expect(await widget.locator('.arm-areas').isVisible()).toBe(true);
    const v = await values(widget);
    expect([v.twistDeg, v.bendDeg]).toEqual([150, -40]);
    expectReference(v);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="half-turn-wrist"] button[data-value="collapses"]').click();
    return opened;
  }, NAME);
});
