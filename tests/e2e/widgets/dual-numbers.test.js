import { describe, expect, it } from 'vitest';
import { expectClose, itFitsBothSizesAndLanguages, json, lastSaved, widgetTestbed } from './kit.js';

// The dual-numbers widget alone on its page. Every number is recomputed here from the rules ε² = 0 and
// f(a + εb) = f(a) + ε f′(a) b with the derivatives written out by hand, not by the core.

const NAME = 'dual-numbers';
const bed = widgetTestbed(NAME, {});
const open = bed.open;

/** (a + εb)(c + εd) expanded by hand, ε² = 0 */
const product = ([a, b], [c, d]) => [a * c, a * d + b * c];
/** f and f′, from a table of derivatives */
const CALCULUS = {
  sin: [Math.sin, Math.cos],
  cos: [Math.cos, (x) => -Math.sin(x)],
  exp: [Math.exp, Math.exp],
  sqrt: [Math.sqrt, (x) => 1 / (2 * Math.sqrt(x))],
  square: [(x) => x * x, (x) => 2 * x],
  inverse: [(x) => 1 / x, (x) => -1 / (x * x)],
};

function expectReference(v) {
  expectClose(v.product, product(v.left, v.right));
  expect(v.epsSquared).toBeCloseTo(v.left[1] * v.right[1], 12);
  const [f, df] = CALCULUS[v.f];
  const [a, b] = v.at;
  expectClose(v.result, [f(a), df(a) * b]);
  expect(v.slope).toBeCloseTo(df(a), 12);
  expect(v.epsOfSquare).toBe(4); // (2 + ε)² = 4 + 4ε
}

const typeInto = (widget, name, text) => widget.locator(`[data-field="${name}"]`).fill(text);

describe('the dual-numbers widget', () => {
  it('hides the results until the guess; (2 + ε)(3 − ε) = 6 + ε, the ε² term struck; sin at 0.5 + 2ε; refusals', async () => {
    const { page, errors, widget } = await open();
    const results = widget.locator('.dual-results');
    const productLine = widget.locator('[data-readout="product"]');
    expect(await results.isVisible()).toBe(false);
    expect(await productLine.isVisible()).toBe(false);
    const prediction = widget.locator('[data-prediction="eps-of-square"]');
    await prediction.locator('button[data-value="four"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await results.isVisible()).toBe(true);
    let v = await json(results);
    expectReference(v);
    expect(v.product).toEqual([6, 1]);
    expect(v.epsSquared).toBe(-1);
    expect(await productLine.textContent()).toContain('= 6 + ε·1');
    expect(await productLine.locator('s.dual-struck').textContent()).toBe('ε²·1·(−1)');
    expect(await widget.locator('[data-readout="apply"]').textContent()).toBe('(2 + ε·1)² = 4 + ε·4');

    await widget.locator('[data-input="f"]').selectOption('sin');
    await typeInto(widget, 'at-a', '0,5');
    await typeInto(widget, 'at-b', '2');
    v = await json(results);
    expect(v.f).toBe('sin');
    expect(v.at).toEqual([0.5, 2]);
    expectReference(v);
    expect(await widget.locator('[data-readout="apply"]').textContent()).toBe(
      'sin(0,5 + ε·2) = 0,4794 + ε·1,7552',
    );
    expect(await widget.locator('[data-plot="tangent"] [data-series="tangent"]').count()).toBe(1);

    // the left factor −1 + ε·4: (−1 + 4ε)(3 − ε) = −3 + 13ε
    await typeInto(widget, 'left-a', '-1');
    await typeInto(widget, 'left-b', '4');
    v = await json(results);
    expectReference(v);
    expect(v.product).toEqual([-3, 13]);
    // what the reader refuses is worded under the boxes, and the last good values stay
    await typeInto(widget, 'right-c', '3,,1');
    const error = widget.locator('[data-error="product"]');
    expect(await error.isVisible()).toBe(true);
    expect(await error.textContent()).toContain('Case c');
    expect((await json(results)).right).toEqual([3, -1]);
    await typeInto(widget, 'right-c', '3');
    expect(await error.isVisible()).toBe(false);

    // √ has no derivative at 0 or below: said, not crashed
    await widget.locator('[data-input="f"]').selectOption('sqrt');
    await typeInto(widget, 'at-a', '-1');
    const outside = widget.locator('[data-error="function"]');
    expect(await outside.textContent()).toContain(
      'La fonction racine carrée √x n’a pas de dérivée en a = −1',
    );
    await typeInto(widget, 'at-a', '4');
    expect(await outside.isVisible()).toBe(false);
    v = await json(results);
    expectReference(v);
    expectClose(v.result, [2, 0.5]);

    expect(await lastSaved(page)).toEqual({
      left: [-1, 4],
      right: [3, -1],
      f: 'sqrt',
      at: [4, 2],
      done: true,
    });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a wrong guess is told so; 1/(−0.5 + 3ε) = −2 − 12ε; exp and cos by their derivatives', async () => {
    const { page, errors, widget } = await open({ props: { f: 'inverse', at: [-0.5, 3] } });
    await widget.locator('[data-prediction="eps-of-square"] button[data-value="two"]').click();
    expect(await widget.locator('[data-prediction="eps-of-square"]').getAttribute('data-correct')).toBe(
      'false',
    );
    const results = widget.locator('.dual-results');
    let v = await json(results);
    expectReference(v);
    expectClose(v.result, [-2, -12]);
    expect(await widget.locator('[data-readout="apply"]').textContent()).toBe('1/(−0,5 + ε·3) = −2 − ε·12');
    for (const f of ['exp', 'cos', 'square']) {
      await widget.locator('[data-input="f"]').selectOption(f);
      v = await json(results);
      expect(v.f).toBe(f);
      expectReference(v);
    }
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="eps-of-square"] button[data-value="four"]').click();
    return opened;
  }, NAME);
});
