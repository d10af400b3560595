// What lessons 1 and 2 state, recomputed: each claim of the prose, of a worked solution or of a
// widget's words is checked against the core (loaded as the site loads it) or against the
// independent reference maths of tests/core/reference.js.
import { beforeAll, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { core as loadCore, engine as loadEngine } from '../core/load.js';
import { readLesson, readLessonFile } from './course-files.js';
import { Rx, Ry, Rz, apply, eulerMatrix, maxDiff, mul, transpose } from '../core/reference.js';
import { STRINGS as GIMBAL } from '../../web/widgets/gimbal-rig/strings.js';
import { STRINGS as EXTRACT } from '../../web/widgets/euler-extraction/strings.js';
import { STRINGS as MATRIX_EDITOR } from '../../web/widgets/matrix-editor/strings.js';
import { STRINGS as CHAIN } from '../../web/widgets/chain-of-frames/strings.js';
import { props as CHAIN_PROPS } from '../../web/widgets/chain-of-frames/props.js';
import { props as ACTIVE_PASSIVE_PROPS } from '../../web/widgets/active-passive/props.js';
import { STRINGS as FRAME_ROTATION } from '../../web/widgets/frame-rotation/strings.js';
import { props as FRAME_ROTATION_PROPS } from '../../web/widgets/frame-rotation/props.js';
import { STRINGS as FRAME_TURN } from '../../web/controls/frame-turn/strings.js';
import { props as COSINE_PROPS } from '../../web/widgets/cosine-matrix/props.js';
import { props as INVERSE_PROPS } from '../../web/widgets/inverse-transpose/props.js';
import { props as TWO_FRAMES_PROPS } from '../../web/widgets/point-two-frames/props.js';

const deg = Math.PI / 180;
const repoFile = (path) => readFileSync(new URL(`../../${path}`, import.meta.url), 'utf8');
const prose = (lesson) => ({ fr: readLessonFile(lesson, 'fr.md'), en: readLessonFile(lesson, 'en.md') });
const exercise = (lesson, id) => readLesson(lesson).exercises.find((e) => e.id === id);
const CYCLIC = ['XYZ', 'YZX', 'ZXY'];
const ANTICYCLIC = ['XZY', 'YXZ', 'ZYX'];
const PROPER = ['XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
const det = (m) =>
  m[0] * (m[4] * m[8] - m[5] * m[7]) -
  m[1] * (m[3] * m[8] - m[5] * m[6]) +
  m[2] * (m[3] * m[7] - m[4] * m[6]);

let core;
let engine;
beforeAll(async () => {
  core = await loadCore();
  engine = await loadEngine();
});

describe('euler-angles: the angle zeroed at the lock', () => {
  const lock = exercise('euler-angles', 'matrix-to-euler-lock');

  it('is ψ for intrinsic variants and φ for extrinsic ones, as the worked solution says, over 400 seeds', () => {
    const kinds = { intrinsic: 0, extrinsic: 0 };
    for (let i = 0; i < 400; i++) {
      const seed = engine.deriveSeed('claims', `student-${i}`, lock.id, 0);
      const v = engine.generate(lock.kind, lock.params, seed);
      const [phi, , psi] = v.expected.fields.map(Number);
      kinds[v.answer.kind]++;
      if (v.answer.kind === 'intrinsic') expect(psi, JSON.stringify(v)).toBe(0);
      else expect(phi, JSON.stringify(v)).toBe(0);
    }
    expect(kinds.intrinsic).toBeGreaterThan(100);
    expect(kinds.extrinsic).toBeGreaterThan(100);
    expect(lock.solution.fr).toContain('$\\psi = 0$ en intrinsèque');
    expect(lock.solution.fr).toContain('$\\varphi = 0$ en extrinsèque');
    expect(lock.solution.en).toContain('$\\psi = 0$ when intrinsic');
    expect(lock.solution.en).toContain('$\\varphi = 0$ when extrinsic');
  });

  it('is stated the same way in the prose, never as "the last angle"', () => {
    const { fr, en } = prose('euler-angles');
    expect(fr).not.toMatch(/dernier angle à zéro|le dernier angle nul/);
    expect(en).not.toMatch(/last angle to zero|sets the last angle/);
    expect(fr).toContain('c’est $\\varphi$, le premier angle de la séquence écrite, qui vaut $0$');
    expect(en).toContain('$\\varphi$, the first angle of the sequence as written, is $0$');
  });

  it('follows the core for the examples the prose reads back', () => {
    const read = (seq, kind, angles) =>
      core.eulerFromMatrix(
        seq,
        kind,
        core.matrixFromEuler(
          seq,
          kind,
          angles.map((a) => a * deg),
        ),
      );
    const cases = [
      ['ZYZ', 'intrinsic', [30, 0, 40], [70, 0, 0]],
      ['ZYZ', 'intrinsic', [30, 180, 40], [-10, 180, 0]],
      ['ZYX', 'intrinsic', [30, 90, 40], [-10, 90, 0]],
      ['ZYX', 'intrinsic', [30, -90, 40], [70, -90, 0]],
      ['ZYZ', 'intrinsic', [30, -45, 60], [-150, 45, -120]],
    ];
    for (const [seq, kind, given, shown] of cases) {
      const angles = read(seq, kind, given).angles.map((a) => Math.round(a / deg));
      expect(angles, `${seq} ${given}`).toEqual(shown);
    }
  });
});

describe('euler-angles: the lock rule for all twelve sequences', () => {
  const atLock = (seq, kind, a, b, c) => eulerMatrix(seq, kind, [a * deg, b * deg, c * deg]);
  it('cyclic Tait–Bryan sequences add at +90° and subtract at −90°; anticyclic ones the reverse', () => {
    for (const seq of CYCLIC) {
      expect(maxDiff(atLock(seq, 'intrinsic', 30, 90, 40), atLock(seq, 'intrinsic', 70, 90, 0))).toBeLessThan(
        1e-12,
      );
      expect(
        maxDiff(atLock(seq, 'intrinsic', 30, -90, 40), atLock(seq, 'intrinsic', -10, -90, 0)),
      ).toBeLessThan(1e-12);
    }
    for (const seq of ANTICYCLIC) {
      expect(
        maxDiff(atLock(seq, 'intrinsic', 30, 90, 40), atLock(seq, 'intrinsic', -10, 90, 0)),
      ).toBeLessThan(1e-12);
      expect(
        maxDiff(atLock(seq, 'intrinsic', 30, -90, 40), atLock(seq, 'intrinsic', 70, -90, 0)),
      ).toBeLessThan(1e-12);
    }
    for (const seq of PROPER) {
      expect(maxDiff(atLock(seq, 'intrinsic', 30, 0, 40), atLock(seq, 'intrinsic', 70, 0, 0))).toBeLessThan(
        1e-12,
      );
      expect(
        maxDiff(atLock(seq, 'intrinsic', 30, 180, 40), atLock(seq, 'intrinsic', -10, 180, 0)),
      ).toBeLessThan(1e-12);
    }
    // extrinsic XYZ is intrinsic ZYX: it subtracts at +90°
    expect(
      maxDiff(atLock('XYZ', 'extrinsic', 30, 90, 40), atLock('XYZ', 'extrinsic', 0, 90, 10)),
    ).toBeLessThan(1e-12);
  });

  it('agrees with what the gimbal-lock exercise grades as right', () => {
    const gimbal = exercise('euler-angles', 'gimbal-lock');
    let locked = 0;
    for (let i = 0; i < 600; i++) {
      const seed = engine.deriveSeed('claims', `student-${i}`, gimbal.id, 0);
      const v = engine.generate(gimbal.kind, gimbal.params, seed);
      const { sequence, kind, value } = v.values.euler;
      const b = value[1];
      const proper = sequence[0] === sequence[2];
      let rule = 'free';
      if (proper && (b === 0 || Math.abs(b) === 180)) rule = b === 0 ? 'sum' : 'difference';
      if (!proper && Math.abs(b) === 90) {
        const intrinsicSeq = kind === 'intrinsic' ? sequence : [...sequence].reverse().join('');
        rule = CYCLIC.includes(intrinsicSeq) === b > 0 ? 'sum' : 'difference';
      }
      if (rule !== 'free') locked++;
      expect(v.expected.choice, `${sequence} ${kind} ${value}`).toBe(rule);
    }
    expect(locked).toBeGreaterThan(100);
  });

  it('is written in the prose with the sequences the core confirms', () => {
    const { fr, en } = prose('euler-angles');
    expect(fr).toContain('**circulaire**, XYZ, YZX ou ZXY\u00a0: la somme en $b = +\\pi/2$');
    expect(fr).toContain('**anticirculaire**, XZY, YXZ ou ZYX\u00a0: la différence en $b = +\\pi/2$');
    expect(en).toContain('**cyclic** Tait–Bryan sequence, XYZ, YZX or ZXY: the sum at $b = +\\pi/2$');
    expect(en).toContain(
      '**anticyclic** Tait–Bryan sequence, XZY, YXZ or ZYX: the difference at $b = +\\pi/2$',
    );
  });
});

describe('euler-angles: the extraction recipe for any sequence', () => {
  const index = { X: 0, Y: 1, Z: 2 };
  it('column C ignores c, row A ignores a, entry (A, C) is cos b or ±sin b (+ when cyclic)', () => {
    for (const seq of [...PROPER, ...CYCLIC, ...ANTICYCLIC]) {
      const [A, , C] = seq;
      const i = index[A];
      const k = index[C];
      const m = (a, b, c) => eulerMatrix(seq, 'intrinsic', [a, b, c]);
      const column = (M) => [0, 1, 2].map((r) => M[3 * r + k]);
      const row = (M) => [0, 1, 2].map((c) => M[3 * i + c]);
      for (const [a, b, c] of [
        [0.3, 0.7, -1.1],
        [-2.0, 1.2, 0.4],
        [1.5, -0.5, 2.5],
      ]) {
        expect(maxDiff(column(m(a, b, c)), column(m(a, b, c + 0.9))), seq).toBeLessThan(1e-12);
        expect(maxDiff(row(m(a, b, c)), row(m(a + 0.9, b, c))), seq).toBeLessThan(1e-12);
        const entry = m(a, b, c)[3 * i + k];
        const expected = A === C ? Math.cos(b) : CYCLIC.includes(seq) ? Math.sin(b) : -Math.sin(b);
        expect(entry, seq).toBeCloseTo(expected, 12);
      }
    }
  });
});

describe('euler-angles: other numbers the prose states', () => {
  it('R_y(90°)R_x(90°) and R_x(90°)R_y(90°): axes (1, 1, −1) and (1, 1, 1), trace 0, hence 120°', () => {
    const a = mul(Ry(90 * deg), Rx(90 * deg));
    const b = mul(Rx(90 * deg), Ry(90 * deg));
    expect(maxDiff(apply(a, [1, 1, -1]), [1, 1, -1])).toBeLessThan(1e-12);
    expect(maxDiff(apply(b, [1, 1, 1]), [1, 1, 1])).toBeLessThan(1e-12);
    for (const m of [a, b]) {
      const trace = m[0] + m[4] + m[8];
      expect(trace).toBeCloseTo(0, 12);
      expect(Math.acos((trace - 1) / 2) / deg).toBeCloseTo(120, 9);
    }
  });

  it('the slide’s mat4_cast of the non-unit quaternion: the matrix shown, determinant 3, stretch √3 off the axis', () => {
    // GLM's mat3_cast formula (it assumes |q| = 1), applied to angleAxis(90°, (1, 1, 0)) unnormalized.
    const s = Math.sin(Math.PI / 4);
    const [w, x, y, z] = [Math.cos(Math.PI / 4), s, s, 0];
    const M = [
      1 - 2 * (y * y + z * z),
      2 * (x * y - w * z),
      2 * (x * z + w * y),
      2 * (x * y + w * z),
      1 - 2 * (x * x + z * z),
      2 * (y * z - w * x),
      2 * (x * z - w * y),
      2 * (y * z + w * x),
      1 - 2 * (x * x + y * y),
    ];
    expect(maxDiff(M, [0, 1, 1, 1, 0, -1, -1, 1, -1])).toBeLessThan(1e-12);
    expect(det(M)).toBeCloseTo(3, 12);
    const length = (v) => Math.hypot(...apply(M, v)) / Math.hypot(...v);
    expect(length([1, 1, 0])).toBeCloseTo(1, 12);
    expect(length([1, -1, 0])).toBeCloseTo(Math.sqrt(3), 12);
    expect(length([0, 0, 1])).toBeCloseTo(Math.sqrt(3), 12);
    const { fr, en } = prose('euler-angles');
    for (const text of [fr, en])
      expect(text).toContain('\\begin{bmatrix} 0 & 1 & 1 \\\\ 1 & 0 & -1 \\\\ -1 & 1 & -1 \\end{bmatrix}');
    expect(fr).toContain('de déterminant $3$');
    expect(en).toContain('of determinant $3$');
  });

  it('with y to the right wing and z down, pitch and yaw flip sense and roll keeps it', () => {
    // The aeronautic body frame is the course's turned by π about x: F = Rx(π).
    const F = Rx(Math.PI);
    const inCourse = (axisRotation, t) => mul(mul(F, axisRotation(t)), transpose(F));
    expect(maxDiff(inCourse(Rx, 0.4), Rx(0.4))).toBeLessThan(1e-12);
    expect(maxDiff(inCourse(Ry, 0.4), Ry(-0.4))).toBeLessThan(1e-12);
    expect(maxDiff(inCourse(Rz, 0.4), Rz(-0.4))).toBeLessThan(1e-12);
  });

  it('Θ turns about the wing axis only at zero roll (the widget starts at 20° of roll)', () => {
    // Pitch turns about y' = Rz(Φ) j; the wing axis is the body's y, R j.
    const wing = (roll, pitch, yaw) => apply(mul(mul(Rz(yaw), Ry(pitch)), Rx(roll)), [0, 1, 0]);
    const pitchAxis = (yaw) => apply(Rz(yaw), [0, 1, 0]);
    expect(maxDiff(wing(0, 15 * deg, 30 * deg), pitchAxis(30 * deg))).toBeLessThan(1e-12);
    expect(maxDiff(wing(20 * deg, 15 * deg, 30 * deg), pitchAxis(30 * deg))).toBeGreaterThan(0.1);
  });
});

describe('lesson 2 widget words', () => {
  it('gimbal.nudge says the extra rotation comes after R, as the widget computes Rx·R', () => {
    const widget = repoFile('web/widgets/gimbal-rig/widget.js');
    expect(widget).toContain('core.matMul(core.rotationX(degToRad(NUDGE_DEGREES)), R)');
    expect(GIMBAL['gimbal.nudge'].fr).toMatch(/ensuite.*après R : Rx·R/);
    expect(GIMBAL['gimbal.nudge'].en).toMatch(/Then.*after R: Rx·R/);
    expect(GIMBAL['gimbal.nudge'].en).not.toMatch(/first/i);
  });

  it('gimbal.locked: at θ = π angles 1 and 3 turn about the same line in opposite senses', () => {
    const zyz = (a, b, c) => eulerMatrix('ZYZ', 'intrinsic', [a, b, c]);
    // same sense at θ = 0 (sum kept), opposite senses at θ = π (difference kept)
    expect(maxDiff(zyz(0.3 + 0.2, 0, 0.5 - 0.2), zyz(0.3, 0, 0.5))).toBeLessThan(1e-12);
    expect(maxDiff(zyz(0.3 + 0.2, Math.PI, 0.5 + 0.2), zyz(0.3, Math.PI, 0.5))).toBeLessThan(1e-12);
    expect(GIMBAL['gimbal.locked'].en).toContain('in the same sense or in opposite senses');
    expect(GIMBAL['gimbal.locked'].fr).toContain('dans le même sens ou en sens contraires');
    expect(GIMBAL['gimbal.locked'].en).not.toContain('same motion');
  });

  it('extract.twoSolutions: the second triple rebuilds M with its middle angle out of range', () => {
    for (const seq of [...PROPER, ...CYCLIC, ...ANTICYCLIC])
      for (const kind of ['intrinsic', 'extrinsic']) {
        const M = core.matrixFromEuler(seq, kind, [0.4, 0.9, -1.3]);
        const e = core.eulerFromMatrix(seq, kind, M);
        const b = e.alternative[1];
        const inRange = seq[0] === seq[2] ? b >= 0 && b <= Math.PI : Math.abs(b) <= Math.PI / 2;
        expect(inRange, `${seq} ${kind}`).toBe(false);
        expect(maxDiff(eulerMatrix(seq, kind, e.alternative), M), `${seq} ${kind}`).toBeLessThan(1e-12);
      }
    expect(EXTRACT['extract.twoSolutions'].en).not.toMatch(/two triples in range/);
    expect(EXTRACT['extract.twoSolutions'].fr).not.toMatch(/deux triplets dans les intervalles/);
    expect(repoFile('docs/conventions.md')).not.toMatch(/exactly two triples in range/);
  });

  it('the code view tests the lock with the core’s tolerance, and the core agrees with its comment', () => {
    const header = repoFile('wasm/include/rot/conventions.hpp');
    const code = readLessonFile('euler-angles', 'code/angles-from-matrix.cpp');
    const tolerance = (text) => Number(/kGimbalLockTolerance = ([0-9.e-]+);/.exec(text)?.[1]);
    expect(tolerance(header)).toBe(1e-9);
    expect(tolerance(code)).toBe(tolerance(header));
    expect(code).toContain('s >= kGimbalLockTolerance');
    // "1e-8 rad from the lock is not locked, 1e-10 is"
    const near = (offset) =>
      core.eulerFromMatrix('ZYZ', 'intrinsic', core.matrixFromEuler('ZYZ', 'intrinsic', [0.3, offset, 0.2]));
    expect(near(1e-8).gimbalLock).toBe(false);
    expect(near(1e-10).gimbalLock).toBe(true);
  });
});

describe('frames-cosine: the erratum on the rows matrix', () => {
  it('sends (1, 0, 0) to (0, 0, 1) = k₀ = j₁, not to i₁ = j₀', () => {
    const example = [0, 0, 1, 1, 0, 0, 0, 1, 0]; // ⁰R₁ with columns i₁ = j₀, j₁ = k₀, k₁ = i₀
    const slide = transpose(example);
    const image = apply(slide, [1, 0, 0]);
    expect(image).toEqual([0, 0, 1]);
    const j1 = apply(example, [0, 1, 0]);
    const i1 = apply(example, [1, 0, 0]);
    expect(j1).toEqual(image);
    expect(i1).toEqual([0, 1, 0]);
    const { fr, en } = prose('frames-cosine');
    expect(fr).toContain('c’est-à-dire sur $\\vec{k}_0 = \\vec{j}_1$ et non sur $\\vec{i}_1 = \\vec{j}_0$');
    expect(en).toContain('that is to $\\vec{k}_0 = \\vec{j}_1$ instead of $\\vec{i}_1 = \\vec{j}_0$');
    expect(fr).not.toContain('c’est-à-dire sur $\\vec{k}_1$');
  });
});

describe('exercise statements state what they grade against', () => {
  it('cosine-entry states the range 0°–180° and its tolerance, equal to the kind’s', () => {
    const e = exercise('frames-cosine', 'cosine-entry');
    const tolerance =
      e.params.toleranceDeg ?? engine.kinds().find((k) => k.kind === e.kind).params.toleranceDeg;
    expect(e.statement.fr).toContain(`entre 0° et 180°, à ${String(tolerance).replace('.', ',')}° près`);
    expect(e.statement.en).toContain(`between 0° and 180°, within ${tolerance}°`);
  });

  it('euler-to-matrix hints at its tolerance and its 30° step, equal to the kind’s and the params', () => {
    const e = exercise('euler-angles', 'euler-to-matrix');
    const tolerance = e.params.tolerance ?? engine.kinds().find((k) => k.kind === e.kind).params.tolerance;
    expect(e.params.angleStepDeg).toBe(30);
    expect(e.hints[1].fr).toContain(`à ${String(tolerance).replace('.', ',')} près`);
    expect(e.hints[1].en).toContain(`within ${tolerance}`);
    expect(e.hints[1].en).toContain('multiples of 30°');
  });
});

describe('frames-cosine: the matrix editor’s nearest rotation', () => {
  it('is M(MᵀM)^(−1/2), as the button says; the slide’s M(MᵀM)^(1/2) is not orthogonal', () => {
    // A symmetric positive M = diag(1.1, 1, 0.9) turned by Rz(0.5): (MᵀM)^(±1/2) is exact on the diagonal.
    const D = [1.1, 0, 0, 0, 1, 0, 0, 0, 0.9];
    const M = mul(Rz(0.5), D);
    const power = (p) => [1.1 ** (2 * p), 0, 0, 0, 1, 0, 0, 0, 0.9 ** (2 * p)]; // (MᵀM)^p = D^(2p)
    const right = mul(M, power(-0.5));
    const slide = mul(M, power(0.5));
    const defect = (m) => maxDiff(mul(transpose(m), m), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(maxDiff(core.nearestRotation(M), right)).toBeLessThan(1e-12);
    expect(defect(right)).toBeLessThan(1e-12);
    expect(defect(slide)).toBeGreaterThan(0.4);
    expect(MATRIX_EDITOR['editor.nearestDone'].fr).toContain(
      'La diapositive écrit M(MᵀM)^(1/2) : c’est faux',
    );
    expect(MATRIX_EDITOR['editor.nearestDone'].en).toContain('The slide writes M(MᵀM)^(1/2): that is wrong');
  });
});

describe('frames-cosine: one notation for coordinates in a frame', () => {
  it('writes p⁰, p¹ (frame as a superscript) in the prose, as the exercises and widgets do', () => {
    const { fr, en } = prose('frames-cosine');
    for (const text of [fr, en]) {
      expect(text).not.toMatch(/\bp_[01]\b/);
      expect(text).toContain('p^0 = {}^0R_1');
    }
    const exercises = JSON.stringify(readLesson('frames-cosine').exercises);
    expect(exercises).not.toMatch(/\bp_[01]\b/);
  });
});

describe('frames-cosine: composing frames', () => {
  const step = (text) => text.slice(text.indexOf('{#compose-frames}'), text.indexOf('{#is-rotation}'));
  const R01 = Rz(90 * deg);
  const R12 = Rx(90 * deg);
  const round = (v) => v.map((x) => Math.round(x * 1e9) / 1e9 + 0);

  it('Rz(90°) Rx(90°) is the frame of step 2 (i₂ = j₀, j₂ = k₀, k₂ = i₀), by the reference and by the core', () => {
    const R02 = mul(R01, R12);
    expect(round(R02)).toEqual([0, 0, 1, 1, 0, 0, 0, 1, 0]);
    expect(maxDiff(core.matMul(core.rotationZ(90 * deg), core.rotationX(90 * deg)), R02)).toBeLessThan(1e-15);
    // the columns of ¹R₂, taken to frame 0 by ⁰R₁, are the columns of the product
    for (const c of [0, 1, 2]) {
      const column = apply(R01, [R12[c], R12[3 + c], R12[6 + c]]);
      expect(maxDiff(column, [R02[c], R02[3 + c], R02[6 + c]])).toBeLessThan(1e-15);
    }
    const { fr, en } = prose('frames-cosine');
    const matrix = '\\begin{bmatrix} 0 & 0 & 1 \\\\ 1 & 0 & 0 \\\\ 0 & 1 & 0 \\end{bmatrix}';
    for (const text of [fr, en]) {
      expect(step(text)).toContain(`{}^0R_2 = R_z(90°)\\,R_x(90°) = ${matrix}`);
      expect(step(text)).toContain(
        '$\\vec{i}_2 = \\vec{j}_0$, $\\vec{j}_2 = \\vec{k}_0$, $\\vec{k}_2 = \\vec{i}_0$',
      );
    }
  });

  it('p² = (1, 2, 0) goes down the chain to p¹ = (1, 0, 2) and p⁰ = (0, 1, 2)', () => {
    const p1 = apply(R12, [1, 2, 0]);
    const p0 = apply(R01, p1);
    expect(round(p1)).toEqual([1, 0, 2]);
    expect(round(p0)).toEqual([0, 1, 2]);
    expect(round(apply(mul(R01, R12), [1, 2, 0]))).toEqual([0, 1, 2]);
    const { fr, en } = prose('frames-cosine');
    for (const text of [fr, en])
      for (const claim of ['$p^2 = (1, 2, 0)$', '$p^1 = (1, 0, 2)$', '$p^0 = (0, 1, 2)$'])
        expect(step(text)).toContain(claim);
  });

  it('the other order, Rx(90°) Rz(90°), sends (0, 0, 1) to −j₀: it turns frame 1 about i₀, not i₁', () => {
    const reversed = mul(R12, R01);
    expect(round(apply(reversed, [0, 0, 1]))).toEqual([0, -1, 0]);
    // premultiplying by Rx turns frame 1 about frame 0's x axis: it is Rx(90°) applied to frame 1's axes
    const turnedAbout0 = [0, 1, 2].map((c) => apply(Rx(90 * deg), [R01[c], R01[3 + c], R01[6 + c]]));
    for (const c of [0, 1, 2])
      expect(maxDiff(turnedAbout0[c], [reversed[c], reversed[3 + c], reversed[6 + c]])).toBeLessThan(1e-15);
    expect(maxDiff(reversed, mul(R01, R12))).toBeGreaterThan(0.5);
    const { fr, en } = prose('frames-cosine');
    expect(step(fr)).toContain(
      '$R_x(90°)\\,R_z(90°)$ envoie $(0, 0, 1)$ sur $(0, -1, 0)$, soit $-\\vec{j}_0$',
    );
    expect(step(en)).toContain(
      '$R_x(90°)\\,R_z(90°)$ sends $(0, 0, 1)$ to $(0, -1, 0)$, that is $-\\vec{j}_0$',
    );
  });

  it('the widget’s defaults are the prose’s example, and its prediction’s answer and wrong-order answer follow', () => {
    const d = Object.fromEntries(Object.entries(CHAIN_PROPS.properties).map(([k, v]) => [k, v.default]));
    expect([d.axis1, d.angle1Deg, d.axis2, d.angle2Deg, d.point2]).toEqual(['z', 90, 'x', 90, [1, 2, 0]]);
    const step7 = readLesson('frames-cosine').steps.find((s) => s.id === 'compose-frames');
    // the chain with its defaults, then the step's quick check
    expect(step7.widgets[0]).toEqual({ widget: 'chain-of-frames' });
    expect(CHAIN['chain.question'].fr).toContain('où pointe {axis}, lu dans le repère 0');
    expect(CHAIN['chain.reversed'].fr).toContain('¹R₂ ⁰R₁, le produit dans le mauvais ordre');
  });

  it('the compose-frames statements state the kind’s tolerance; the exercises ask both forms', () => {
    for (const id of ['compose-frames', 'compose-frames-point']) {
      const e = exercise('frames-cosine', id);
      const tolerance = e.params.tolerance ?? engine.kinds().find((k) => k.kind === e.kind).params.tolerance;
      expect(e.statement.fr, id).toContain(`à ${String(tolerance).replace('.', ',')} près`);
      expect(e.statement.en, id).toContain(`within ${tolerance}`);
    }
    expect(exercise('frames-cosine', 'compose-frames').params.ask).toBe('matrix');
    expect(exercise('frames-cosine', 'compose-frames-point').params.ask).toBe('point');
  });
});

describe('frames-cosine: active and passive readings', () => {
  const step = (text) => text.slice(text.indexOf('{#change-of-frame}'), text.indexOf('{#inverse-transpose}'));
  const R = Rz(90 * deg);
  const v = [1, 1, 0];
  const round = (x) => x.map((c) => Math.round(c * 1e9) / 1e9 + 0);

  it('R = Rz(90°) turns v = (1, 1, 0) to (−1, 1, 0); in the frame turned by R, v reads (1, −1, 0) = Rᵀ v', () => {
    expect(round(apply(R, v))).toEqual([-1, 1, 0]);
    // the turned frame's axes are R's columns; a coordinate is the dot product of v with an axis
    const columns = [0, 1, 2].map((c) => [R[c], R[3 + c], R[6 + c]]);
    const passive = columns.map((axis) => axis.reduce((sum, a, i) => sum + a * v[i], 0));
    expect(round(passive)).toEqual([1, -1, 0]);
    expect(maxDiff(apply(transpose(R), v), passive)).toBeLessThan(1e-15);
    expect(maxDiff(transpose(R), Rz(-90 * deg))).toBeLessThan(1e-15);
    expect(maxDiff(core.matApply(core.matTranspose(core.rotationZ(90 * deg)), v), passive)).toBeLessThan(
      1e-15,
    );
    const { fr, en } = prose('frames-cosine');
    for (const text of [fr, en]) {
      for (const claim of [
        '$R = R_z(90°)$',
        '$v = (1, 1, 0)$',
        "$v' = R\\,v = (-1, 1, 0)$",
        '$v^1 = R^T v = (1, -1, 0)$',
        '$R_z(90°)^T = R_z(-90°)$',
      ])
        expect(step(text), claim).toContain(claim);
    }
  });

  it('the widget’s defaults are the prose’s example, and it sits in the change-of-frame step', () => {
    const d = Object.fromEntries(
      Object.entries(ACTIVE_PASSIVE_PROPS.properties).map(([k, p]) => [k, p.default]),
    );
    expect([d.axis, d.angleDeg, d.vector]).toEqual(['z', 90, [1, 1, 0]]);
    const widgets = readLesson('frames-cosine').steps.find((s) => s.id === 'change-of-frame').widgets;
    expect(widgets.map((w) => w.widget)).toContain('active-passive');
  });
});

describe('frames-cosine: the controls of step 2 teach no Euler angles', () => {
  it('frame-rotation turns about frame 0’s axes, in words and props that name no Euler angle', () => {
    const words = JSON.stringify([FRAME_ROTATION, FRAME_ROTATION_PROPS]);
    expect(words).not.toMatch(/Euler|sequence|séquence/);
    const { fr, en } = prose('frames-cosine');
    const step = (text) => text.slice(text.indexOf('{#two-frames}'), text.indexOf('{#cosine-form}'));
    expect(step(fr)).not.toMatch(/curseurs|Euler/);
    expect(step(en)).not.toMatch(/sliders|Euler/);
  });

  it('turning about k₀ only keeps the third column (0, 0, 1); a turn about a fixed axis multiplies on the left', () => {
    const start = Rz(30 * deg); // the widget's default turn
    for (const theta of [-170, -45, 0, 12, 90, 180]) {
      const R = mul(Rz(theta * deg), start);
      expect(maxDiff([R[2], R[5], R[8]], [0, 0, 1])).toBeLessThan(1e-15);
    }
    // frame 1's axes turned about the fixed i₀ by 40°: each column of R′ turned by Rx, that is Rx(40°) R′
    const chained = mul(Rx(40 * deg), start);
    for (const c of [0, 1, 2])
      expect(
        maxDiff(apply(Rx(40 * deg), [start[c], start[3 + c], start[6 + c]]), [
          chained[c],
          chained[3 + c],
          chained[6 + c],
        ]),
      ).toBeLessThan(1e-15);
    expect(maxDiff(chained, mul(start, Rx(40 * deg)))).toBeGreaterThan(0.1);
    expect(maxDiff(core.matMul(core.rotationX(40 * deg), core.rotationZ(30 * deg)), chained)).toBeLessThan(
      1e-15,
    );
  });
});

describe('frames-cosine: steps 3 to 5 turn frame 1 by elementary turns too, not by Euler angles', () => {
  const SCHEMAS = {
    'cosine-matrix': COSINE_PROPS,
    'inverse-transpose': INVERSE_PROPS,
    'point-two-frames': TWO_FRAMES_PROPS,
  };

  it('their widgets turn by the frame-turn control unless a lesson asks for Euler angles, and lesson 1 does not', () => {
    expect(JSON.stringify(FRAME_TURN)).not.toMatch(/Euler|sequence|séquence/);
    const used = readLesson('frames-cosine')
      .steps.flatMap((s) => s.widgets)
      .filter((w) => SCHEMAS[w.widget]);
    expect(used.map((w) => w.widget).sort()).toEqual(Object.keys(SCHEMAS).sort());
    for (const { widget, props = {} } of used) {
      expect(SCHEMAS[widget].properties.control.default, widget).toBe('turns');
      expect(props.control ?? 'turns', widget).toBe('turns');
    }
    // the cosine step's example, 30° about k₀, is where cosine-matrix and inverse-transpose start
    for (const schema of [COSINE_PROPS, INVERSE_PROPS])
      expect([schema.properties.axis.default, schema.properties.angleDeg.default]).toEqual(['z', 30]);
    const { fr, en } = prose('frames-cosine');
    const steps = (text) =>
      text.slice(text.indexOf('{#cosine-form}'), text.indexOf('{#elementary-rotations}'));
    expect(steps(fr)).not.toMatch(/Euler/);
    expect(steps(en)).not.toMatch(/Euler/);
  });

  it('the cosine step’s three entries of Rz(30°) are the reference’s', () => {
    const R = Rz(30 * deg);
    expect(R[0]).toBeCloseTo(0.866, 3);
    expect(R[1]).toBeCloseTo(Math.cos(120 * deg), 15);
    expect(R[1]).toBeCloseTo(-0.5, 15);
    expect(R[8]).toBe(1);
  });
});

describe('lessons 1 and 2: the quick check of every step', () => {
  // The answers worked out by hand (± an axis of frame 0, or whether M is a rotation), then recomputed below with the
  // reference maths and with the core the widget judges by: a question whose answer is not one of the six axes, or a
  // hand answer the maths contradicts, fails here.
  const BY_HAND = {
    'frames-cosine': {
      'points-frames': 'yes', // two flipped axes: a half-turn about k₀
      'two-frames': '-x', // Rz(90°) j₀ = −i₀
      'cosine-form': '+z', // Ry(−90°) i₀ = (cos, 0, −sin)(−90°) = k₀
      'change-of-frame': '+z', // (Rz(90°) Rx(90°))ᵀ i₀ = the first row (0, 0, 1)
      'inverse-transpose': '-z', // Rx(90°)ᵀ j₀ = Rx(−90°) j₀ = −k₀
      'elementary-rotations': '+y', // Rx(90°) keeps i₀, then Rz(90°) sends it to j₀
      'compose-frames': '-x', // Rz(90°) j₀ = −i₀, which Rx(90°) keeps
      'is-rotation': 'no', // orthonormal columns but det = −1
    },
    'euler-angles': {
      redundancy: 'no', // unit columns, not orthogonal: 0,6·0,8 + 0,8·0,6 ≠ 0
      'euler-sequences': '+y', // Rz(90°) z₀ = z₀, Ry(90°) z₀ = x₀, Rz(90°) x₀ = y₀
      'intrinsic-extrinsic': '-z', // Rx keeps x₀, Ry(90°) x₀ = −z₀, Rz keeps it
      'roll-pitch-yaw': '+y', // the roll keeps the nose x₀, the yaw of 90° turns it to y₀
      'order-matters': '+y', // Ry(90°) x₀ = −z₀, Rx(90°)(−z₀) = y₀
      'gimbal-lock': '+y', // at θ = 0 the turn is Rz(30° + 60°)
      'angles-from-matrix': '+y', // Rz(−90°) keeps z₀, Ry(90°) z₀ = x₀, Rz(90°) x₀ = y₀
    },
  };
  const ELEMENTARY = { x: Rx, y: Ry, z: Rz };
  const UNIT = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
  const signed = (answer) => UNIT[answer[1]].map((c) => (answer[0] === '-' ? -c : c));

  for (const [lesson, answers] of Object.entries(BY_HAND)) {
    const steps = readLesson(lesson).steps;
    it(`${lesson}: one quick check per step, each with a goal in both languages`, () => {
      for (const step of steps) {
        const checks = step.widgets.filter((w) => w.widget === 'quick-check');
        expect(checks, step.id).toHaveLength(1);
        expect(checks[0].props.goal.fr.length, step.id).toBeGreaterThan(10);
        expect(checks[0].props.goal.en.length, step.id).toBeGreaterThan(10);
      }
      expect(steps.map((s) => s.id).sort()).toEqual(Object.keys(answers).sort());
    });

    it(`${lesson}: each step opens on its goal, one sentence, no longer a list of things to do`, () => {
      const { fr, en } = prose(lesson);
      for (const [text, label, old] of [
        [fr, '**Objectif.**', '**À faire.**'],
        [en, '**Goal.**', '**Try it.**'],
      ]) {
        expect(text).not.toContain(old);
        const sections = text.split(/^## /m).slice(1);
        expect(sections).toHaveLength(steps.length);
        for (const section of sections)
          expect(section.split('\n\n')[1].startsWith(label), section.slice(0, 60)).toBe(true);
      }
    });

    for (const step of steps) {
      const q = step.widgets.find((w) => w.widget === 'quick-check')?.props;
      it(`${lesson} / ${step.id}: the hand answer is the reference's and the core's`, () => {
        if (q.ask === 'is-rotation') {
          const M = q.matrix;
          const orthogonal = maxDiff(mul(transpose(M), M), [1, 0, 0, 0, 1, 0, 0, 0, 1]) < 1e-9;
          const reference = orthogonal && Math.abs(det(M) - 1) < 1e-9 ? 'yes' : 'no';
          expect(reference).toBe(answers[step.id]);
          expect(core.rotationDefect(M, 1e-6).isRotation).toBe(reference === 'yes');
          return;
        }
        let R = q.factors.map(({ axis, angleDeg }) => ELEMENTARY[axis](angleDeg * deg)).reduce(mul);
        if (q.transpose) R = transpose(R);
        const image = apply(R, UNIT[q.vector ?? 'x']);
        expect(maxDiff(image, signed(answers[step.id])), 'the reference image').toBeLessThan(1e-12);
        let C = q.factors
          .map(({ axis, angleDeg }) => core[`rotation${axis.toUpperCase()}`](angleDeg * deg))
          .reduce((a, b) => core.matMul(a, b));
        if (q.transpose) C = core.matTranspose(C);
        expect(maxDiff(core.matApply(C, UNIT[q.vector ?? 'x']), image), 'the core agrees').toBeLessThan(
          1e-12,
        );
      });
    }
  }
});

describe('euler-angles: gimbal lock lived through (the lock-pass widget and its prose)', () => {
  // The path of the prose, rebuilt from reference matrices: the body Ry(d)·Rx(s) with s = ω (t − 3 s) turns about the
  // fixed axis Ry(d) i₀ at ω, and its ZYZ angles are read here by atan2 of the third column and row, not by the core:
  // R = Rz(φ) Ry(θ) Rz(ψ) has third column (cos φ sin θ, sin φ sin θ, cos θ), third row (−sin θ cos ψ, sin θ sin ψ, cos θ).
  const omega = 30 * deg;
  const zyz = (m) => [Math.atan2(m[5], m[2]), Math.acos(m[8]), Math.atan2(m[7], -m[6])];
  function unwrapped(series) {
    const out = [series[0]];
    for (let k = 1; k < series.length; k++) {
      const step = series[k] - series[k - 1];
      out.push(out[k - 1] + step - 2 * Math.PI * Math.round(step / (2 * Math.PI)));
    }
    return out;
  }
  const largest = (values) => values.reduce((m, v) => Math.max(m, v), -Infinity);
  /** the peak rates of φ and ψ (deg/s) and the smallest θ (deg) along the path, by central differences */
  function peaks(d, dt = 1e-4) {
    const n = Math.round(6 / dt);
    const triples = Array.from({ length: n + 1 }, (_, k) => zyz(mul(Ry(d), Rx(omega * (k * dt - 3)))));
    const rate = (i) => {
      const s = unwrapped(triples.map((a) => a[i]));
      return largest(s.slice(2).map((v, k) => Math.abs(v - s[k]) / (2 * dt))) / deg;
    };
    return { phi: rate(0), psi: rate(2), closest: -largest(triples.map((a) => -a[1])) / deg };
  }
  const { fr, en } = prose('euler-angles');
  const step = readLesson('euler-angles').steps.find((s) => s.id === 'gimbal-lock');

  it('the step shows the lock-pass widget with the prose’s ω = 30°/s and d = 5°, the quick check last', () => {
    const names = step.widgets.map((w) => w.widget);
    expect(names).toContain('lock-pass');
    expect(names.at(-1)).toBe('quick-check');
    const { props } = step.widgets.find((w) => w.widget === 'lock-pass');
    expect(props).toMatchObject({ sequence: 'ZYZ', closestDeg: 5, speedDeg: 30 });
    expect(fr).toContain('$\\omega = 30°/\\text{s}$');
    expect(en).toContain('$\\omega = 30°/\\text{s}$');
  });

  it('d = 5°: θ comes within 5° of the lock; φ peaks at ω / sin d ≈ 344°/s, 11.5 times ω; ψ almost as fast', () => {
    const { phi, psi, closest } = peaks(5 * deg);
    expect(closest).toBeCloseTo(5, 6);
    expect(Math.abs(phi / (30 / Math.sin(5 * deg)) - 1)).toBeLessThan(1e-3);
    expect(Math.round(phi)).toBe(344);
    expect((phi / 30).toFixed(1)).toBe('11.5');
    expect(psi / phi).toBeGreaterThan(0.99);
    expect(psi).toBeLessThan(phi);
    for (const text of [fr, en]) expect(text).toContain('\\omega / \\sin d \\approx 344°/\\text{s}');
    expect(fr).toContain('$11{,}5$ fois');
    expect(en).toContain('$11.5$ times');
  });

  it('d = 0.5°: about 3,440°/s, ten times more (the peak grows like 1/d)', () => {
    const near = peaks(0.5 * deg, 1e-5).phi;
    expect(Math.abs(near / (30 / Math.sin(0.5 * deg)) - 1)).toBeLessThan(1e-3);
    expect(Math.round(near / 10) * 10).toBe(3440);
    expect(near / peaks(5 * deg).phi).toBeCloseTo(10, 1);
    expect(fr).toContain('$3\\,440°/\\text{s}$');
    expect(en).toContain('$3{,}440°/\\text{s}$');
  });

  it('d = 0: φ and ψ each jump by half a turn as the body passes the lock', () => {
    const dt = 1e-3;
    const series = Array.from({ length: 6001 }, (_, k) => zyz(mul(Ry(0), Rx(omega * (k * dt - 3.0005)))));
    for (const i of [0, 2]) {
      const s = unwrapped(series.map((a) => a[i]));
      const jumps = s.slice(1).map((v, k) => Math.abs(v - s[k]));
      expect(largest(jumps) / deg).toBeCloseTo(180, 6);
    }
  });
});
