/**
 * The drift plot: two series against the number of compositions, on a log scale from 10⁻¹⁰ to 1 (a zero reading,
 * exact in float, is drawn at the floor). SVG made from numbers only; its colours are the widget's CSS classes.
 */

const W = 600;
const H = 190;
const LEFT = 64;
const RIGHT = 12;
const TOP = 10;
const BOTTOM = 26;
const FLOOR = -10;
const CEILING = 0;
const SUPERSCRIPTS = {
  '-': '⁻',
  0: '⁰',
  1: '¹',
  2: '²',
  3: '³',
  4: '⁴',
  5: '⁵',
  6: '⁶',
  7: '⁷',
  8: '⁸',
  9: '⁹',
};
const powerOfTen = (e) => (e === 0 ? '1' : `10${[...String(e)].map((c) => SUPERSCRIPTS[c]).join('')}`);

/** the plot's box, for the widget's <svg viewBox> */
export const VIEW_BOX = `0 0 ${W} ${H}`;

/**
 * @param {number[]} steps the sampled step counts
 * @param {{ name: string, values: number[], label: string }[]} series each drawn as |value|
 * @param {(n: number) => string} formatCount how the axis writes a step count
 * @returns {string} the SVG's inner markup
 */
export function driftPlot(steps, series, formatCount) {
  const last = steps[steps.length - 1] || 1;
  const x = (n) => LEFT + ((W - LEFT - RIGHT) * n) / last;
  const y = (value) => {
    const e = value > 0 ? Math.max(FLOOR, Math.min(CEILING, Math.log10(value))) : FLOOR;
    return TOP + ((H - TOP - BOTTOM) * (CEILING - e)) / (CEILING - FLOOR);
  };
  const ticksY = [0, -2, -4, -6, -8, -10];
  const lines = series.map(
    (s, i) => `<polyline class="series-${s.name}" points="${steps
      .map((n, k) => `${x(n).toFixed(1)},${y(Math.abs(s.values[k])).toFixed(1)}`)
      .join(' ')}"/>
      <text class="label-${s.name}" x="${LEFT + 10}" y="${TOP + 20 + 24 * i}">${s.label}</text>`,
  );
  return `
    <line class="grid" x1="${LEFT}" x2="${LEFT}" y1="${TOP}" y2="${H - BOTTOM}"/>
    <line class="grid" x1="${LEFT}" x2="${W - RIGHT}" y1="${H - BOTTOM}" y2="${H - BOTTOM}"/>
    ${ticksY.map((e) => `<text x="${LEFT - 5}" y="${y(10 ** e) + 4}" text-anchor="end">${powerOfTen(e)}</text>`).join('')}
    <text x="${LEFT}" y="${H - 8}" text-anchor="start">0</text>
    <text x="${W - RIGHT}" y="${H - 8}" text-anchor="end">${formatCount(last)}</text>
    ${lines.join('')}`;
}
