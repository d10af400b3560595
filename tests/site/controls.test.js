import { beforeAll, describe, expect, it } from 'vitest';
import { Object3D, Vector3 } from 'three';
import { loadRotationCore } from '../../web/core/rotation-core.js';
import { formatCombination, formatVector } from '../../web/controls/format/format-vector.js';
import { snapCoordinate } from '../../web/controls/coordinate-input/coordinate-input.js';
import { validAngles } from '../../web/controls/euler-angle-input/euler-angle-input.js';
import { angleBetween } from '../../web/scene/angle-between.js';
import { setObjectLinearMap } from '../../web/scene/adapter.js';

// The pure pieces the first lesson's widgets added to the kit.

let core;
beforeAll(async () => {
  core = await loadRotationCore();
});

describe('vectors and combinations as the readouts print them', () => {
  it('separates coordinates by a comma in English and a semicolon in French', () => {
    expect(formatVector([1, -0.5, 2], 'en')).toBe('(1.000, −0.500, 2.000)');
    expect(formatVector([1, -0.5, 2], 'fr')).toBe('(1,000 ; −0,500 ; 2,000)');
    expect(formatVector([0, -1e-17, 1], 'en', 0)).toBe('(0, 0, 1)');
  });

  it('writes v1 x + v2 y + v3 z with the signs between the terms', () => {
    expect(formatCombination([1.2, -0.8, 0], ['x', 'y', 'z'], 'en')).toBe('1.20 x − 0.80 y + 0.00 z');
    expect(formatCombination([-3, 1, 2], ['i₀', 'j₀', 'k₀'], 'fr')).toBe('−3,00 i₀ + 1,00 j₀ + 2,00 k₀');
  });
});

describe('a dragged coordinate and saved angles', () => {
  it('snaps to the slider grid and stays in range', () => {
    expect(snapCoordinate(1.234, -2, 2)).toBe(1.25);
    expect(snapCoordinate(-7, -2, 2)).toBe(-2);
  });

  it('takes three finite angles in [-180, 180] or nothing', () => {
    expect(validAngles([10, -20, 180])).toEqual([10, -20, 180]);
    expect(validAngles([10, 20])).toBeNull();
    expect(validAngles([10, NaN, 0])).toBeNull();
    expect(validAngles('abc')).toBeNull();
  });
});

describe('the angle between two axes, from the core', () => {
  it('is the angle whose cosine is the entry of ⁰R₁, and turns the first axis onto the second', () => {
    const R = core.matrixFromEuler('ZYX', 'intrinsic', [0.5, -0.7, 1.2]);
    for (let r = 0; r < 3; r++) {
      for (let c = 0; c < 3; c++) {
        const a = [0, 1, 2].map((i) => (i === r ? 1 : 0));
        const b = core.matApply(
          R,
          [0, 1, 2].map((i) => (i === c ? 1 : 0)),
        );
        const { angle, axis } = angleBetween(core, a, b, [0, 0, 1]);
        expect(Math.cos(angle)).toBeCloseTo(R[3 * r + c], 12);
        const turned = core.matApply(core.matrixFromAxisAngle(axis, angle), a);
        turned.forEach((value, i) => expect(value).toBeCloseTo(b[i], 12));
      }
    }
  });

  it('is 0 for the same axis and 180° (about the fallback axis) for opposite ones', () => {
    expect(angleBetween(core, [0, 0, 1], [0, 0, 1], [1, 0, 0]).angle).toBeCloseTo(0, 12);
    const opposite = angleBetween(core, [1, 0, 0], [-1, 0, 0], [0, 1, 0]);
    expect(opposite.angle).toBeCloseTo(Math.PI, 12);
    expect(opposite.axis.map(Math.abs)).toEqual([0, 1, 0]);
  });
});

describe('the adapter with a general matrix', () => {
  it('draws a shear and a mirror exactly as the core applies them', () => {
    for (const m of [
      [1, 0.5, 0, 0, 1, 0, 0, 0, 1],
      [1, 0, 0, 0, 1, 0, 0, 0, -1],
      [2, 0, 0, 0, 2, 0, 0, 0, 2],
    ]) {
      const object = new Object3D();
      setObjectLinearMap(object, m);
      const v = [0.3, -1.1, 0.7];
      const drawn = new Vector3(...v).applyMatrix4(object.matrix);
      const computed = core.matApply(m, v);
      expect(drawn.x).toBeCloseTo(computed[0], 12);
      expect(drawn.y).toBeCloseTo(computed[1], 12);
      expect(drawn.z).toBeCloseTo(computed[2], 12);
      expect(object.matrix.determinant()).toBeCloseTo(core.matDeterminant(m), 12);
    }
  });
});
