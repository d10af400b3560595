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
import { qaxis, qconj, qmul } from '../../core/reference.js';
import { PRESETS } from '../../../web/widgets/keyframes/presets.js';

// The keyframes widget alone on its page: piecewise SLERP and SQUAD through the same keys. The curves, speeds and
// jumps are checked against the textbook formulas below (Shoemake's SQUAD written out here, tests/core/reference.js
// for the quaternion product), not against the core.

const NAME = 'keyframes';
const bed = widgetTestbed(NAME, { keys: PRESETS.zigzag });
const open = bed.open;

const AXES = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
const quatZYX = (angles) =>
  [...'ZYX'].map((axis, i) => qaxis(AXES[axis], deg(angles[i]))).reduce((a, b) => qmul(a, b));
const dot = (a, b) => a.reduce((sum, c, i) => sum + c * b[i], 0);
const neg = (q) => q.map((c) => -c);
/** each key negated when it lies in the other hemisphere from the one before */
const aligned = (keys) =>
  keys.reduce((out, q) => [...out, out.length && dot(out[out.length - 1], q) < 0 ? neg(q) : q], []);
/** the sine formula on the arc from a to b as given (no sign check) */
const arc = (a, b, t) => {
  const omega = Math.acos(Math.max(-1, Math.min(1, dot(a, b))));
  if (omega < 1e-12) return a;
  return a.map((c, i) => (Math.sin((1 - t) * omega) * c + Math.sin(t * omega) * b[i]) / Math.sin(omega));
};
/** log of a unit quaternion, as a pure quaternion [0, θ/2 u] */
const qlog = (q) => {
  const s = Math.hypot(q[1], q[2], q[3]);
  const half = Math.atan2(s, q[0]);
  return s < 1e-15 ? [0, 0, 0, 0] : [0, ...q.slice(1).map((c) => (c * half) / s)];
};
const qexp = (p) => {
  const a = Math.hypot(p[1], p[2], p[3]);
  return a < 1e-15 ? [1, 0, 0, 0] : [Math.cos(a), ...p.slice(1).map((c) => (c * Math.sin(a)) / a)];
};
/** Shoemake's control points s_i = q_i exp(−(log(q_i⁻¹q_{i+1}) + log(q_i⁻¹q_{i−1}))/4), ends unchanged */
const controls = (q) =>
  q.map((qi, i) => {
    if (i === 0 || i === q.length - 1) return qi;
    const a = qlog(qmul(qconj(qi), q[i + 1]));
    const b = qlog(qmul(qconj(qi), q[i - 1]));
    return qmul(qi, qexp(a.map((c, k) => -(c + b[k]) / 4)));
  });
/** the segment of t and the position h in it, keys at i/(K − 1) */
const segment = (K, t) => {
  const i = Math.min(K - 2, Math.floor(t * (K - 1)));
  return [i, t * (K - 1) - i];
};
const piecewise = (q, t) => {
  const [i, h] = segment(q.length, t);
  return arc(q[i], q[i + 1], h); // the keys are aligned: every segment is the short way
};
const squad = (q, t) => {
  const s = controls(q);
  const [i, h] = segment(q.length, t);
  // Shoemake's slerps take the points as they are: the control points are made from the aligned keys, and
  // flipping one of them (s_i·s_{i+1} < 0 happens) would break the curve's smoothness at the keys
  return arc(arc(q[i], q[i + 1], h), arc(s[i], s[i + 1], h), 2 * h * (1 - h));
};
/** the fixed-frame angular velocity of segment i of piecewise SLERP: (K − 1) × the rotation vector of q_{i+1} q_i* */
const segmentOmega = (q, i) => {
  const r = qmul(q[i + 1], qconj(q[i]));
  return qlog(r)
    .slice(1)
    .map((c) => 2 * c * (q.length - 1));
};
const sameUpToSign = (a, b) => expectClose(dot(a, b) < 0 ? neg(a) : a, b, 9);

const values = (widget) => json(widget.locator('.key-result'));

/** the checks every state passes */
function expectReference(v) {
  const q = aligned(v.keys.map(quatZYX));
  v.quats.forEach((key, i) => sameUpToSign(key, q[i]));
  sameUpToSign(v.piecewiseNow, piecewise(q, v.t));
  sameUpToSign(v.squadNow, squad(q, v.t));
  const K = q.length;
  const per = (v.speeds.piecewise.length - 1) / (K - 1);
  // piecewise SLERP: one constant speed per segment, (K − 1) times the segment's angle
  for (let i = 0; i < K - 1; i++) {
    const speed = (K - 1) * 2 * Math.acos(Math.min(1, Math.abs(dot(q[i], q[i + 1]))));
    for (const k of [1, Math.floor(per / 2), per - 1])
      expect(v.speeds.piecewise[i * per + k], `segment ${i}, sample ${k}`).toBeCloseTo(speed, 4);
  }
  // the jump of ω at each inner key
  for (let i = 1; i < K - 1; i++) {
    const before = segmentOmega(q, i - 1);
    const after = segmentOmega(q, i);
    expect(v.jumps.piecewise[i - 1], `key ${i + 1}`).toBeCloseTo(
      Math.hypot(...after.map((c, k) => c - before[k])),
      6,
    );
    expect(v.jumps.squad[i - 1], 'SQUAD keeps ω continuous').toBeLessThan(1e-4);
  }
  return q;
}

describe('the keyframes widget', () => {
  it('hides the speeds until the student guesses; piecewise SLERP jerks at the keys, SQUAD does not', async () => {
    const { page, errors, widget, canvas } = await open();
    const result = widget.locator('.key-result');
    expect(await result.isVisible()).toBe(false);
    const before = await canvasPixels(canvas);
    await widget.locator('[data-prediction="where-jerk"] button[data-value="keys"]').click();
    expect(await widget.locator('[data-prediction="where-jerk"]').getAttribute('data-correct')).toBe('true');
    expect(await result.isVisible()).toBe(true);
    let v = await values(widget);
    expectReference(v);
    expect(v.answer).toBe('keys');
    for (const jump of v.jumps.piecewise) expect(jump).toBeGreaterThan(0.1);
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'the trails appear').not.toBe(before.digest);

    // scrubbing t moves both bodies along their curves
    await widget.locator('[data-input="t"]').fill('30');
    v = await values(widget);
    expect(v.t).toBe(0.3);
    expectReference(v);
    // the plot: one point per sample, both curves
    const points = await widget
      .locator('[data-plot="angular-speed"] [data-series="squad"]')
      .getAttribute('points');
    expect(points.split(' ')).toHaveLength(v.speeds.squad.length);
    expect(await lastSaved(page)).toEqual({ keys: PRESETS.zigzag, t: 0.3, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('edits a key, and has nothing to smooth when the keys lie on one great circle at equal steps', async () => {
    const { page, errors, widget } = await open({ props: { keys: PRESETS.zigzag, t: 0.6 } });
    await widget.locator('[data-key="2"]').click();
    expect(await widget.locator('[data-key="2"]').getAttribute('aria-pressed')).toBe('true');
    await setAngle(widget.locator('.key-angles'), 'angle-3', -45);
    let v = await values(widget);
    expect(v.keys[2]).toEqual([0, 40, -45]);
    expectReference(v);
    expect(await widget.locator('[data-readout="key"]').textContent()).toContain('Clé 3');

    await widget.locator('[data-preset="oneAxis"]').click();
    await widget.locator('[data-prediction="where-jerk"] button[data-value="nowhere"]').click();
    expect(await widget.locator('[data-prediction="where-jerk"]').getAttribute('data-correct')).toBe('true');
    v = await values(widget);
    expect(v.keys).toEqual(PRESETS.oneAxis);
    expectReference(v);
    expect(v.answer).toBe('nowhere');
    for (const jump of v.jumps.piecewise) expect(jump).toBeLessThan(1e-6);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('takes four keys from the lesson, carries the goal and comes back as the student left it', async () => {
    const goal = {
      fr: 'Voir où le SLERP par morceaux donne des à-coups.',
      en: 'See where piecewise SLERP jerks.',
    };
    const four = PRESETS.tumble.slice(0, 4);
    const { page, errors, widget } = await open({
      props: { keys: four, goal },
      saved: { keys: [four[0], four[1], [10, 20, 30], four[3]], t: 0.5, done: true },
    });
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('true');
    expect(await widget.locator('[data-key]').count()).toBe(4);
    await widget.locator('[data-prediction="where-jerk"] button[data-value="midway"]').click();
    expect(await widget.locator('[data-prediction="where-jerk"]').getAttribute('data-correct')).toBe('false');
    const v = await values(widget);
    expect(v.keys[2]).toEqual([10, 20, 30]);
    expect(v.t).toBe(0.5);
    expectReference(v);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('plays t to 1', async () => {
    const { page, errors, widget } = await open({ props: { predict: false, t: 0.9 } });
    await widget.locator('[data-action="play"]').click();
    await expect.poll(async () => (await values(widget)).t, { timeout: 20_000 }).toBe(1);
    expectReference(await values(widget));
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open({ props: { t: 0.4 } });
    await opened.widget.locator('[data-prediction="where-jerk"] button[data-value="keys"]').click();
    await opened.canvas.scrollIntoViewIfNeeded(); // the screenshots start with the scene drawn
    return opened;
  }, NAME);
});
