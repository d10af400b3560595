import './curve-plot.css';

/** the drawing box (SVG user units) and the margins left for the ticks' numbers and the axes' names */
const W = 320;
const H = 180;
const LEFT = 40;
const RIGHT = 10;
const TOP = 10;
const BOTTOM = 34;

/**
 * A plot of a few curves y(x) that a widget computed with the core (an angular speed along t, an angle left against
 * time): axes with their ticks and names, one polyline per series, and optional vertical marks (the keys of a
 * spline). The caller gives every number and every tick's text already formatted in the reader's language; this
 * control only places them. Each series is a class (`series-<kind>`, coloured in curve-plot.css), so a legend in the
 * page can use the same colour; `dashed` draws a series on top of another one that it may cover.
 */
export class CurvePlot {
  /** @param {{ name?: string }} [options] name: the plot's data-plot attribute, for tests */
  constructor({ name = 'plot' } = {}) {
    this.element = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
    this.element.setAttribute('class', 'curve-plot');
    this.element.setAttribute('viewBox', `0 0 ${W} ${H}`);
    this.element.setAttribute('role', 'img');
    this.element.dataset.plot = name;
  }

  /** @param {string} label what the plot shows, for screen readers */
  setLabel(label) {
    this.element.setAttribute('aria-label', label);
  }

  /**
   * @param {{ x: Axis, y: Axis, series: { name: string, kind: string, points: number[][], dashed?: boolean }[],
   *   marks?: number[], cursor?: number }} picture `points` are [x, y] pairs; `marks` x values drawn as thin dotted
   *   vertical lines (the keys of a spline), `cursor` one x drawn as a solid one (where the widget is now)
   * @typedef {{ min: number, max: number, name: string, ticks: { at: number, text: string }[] }} Axis
   */
  draw({ x, y, series, marks = [], cursor }) {
    const px = (v) => LEFT + ((v - x.min) / (x.max - x.min || 1)) * (W - LEFT - RIGHT);
    // a value beyond the axis is drawn at its edge, so that a spike stays inside the picture
    const py = (v) => {
      const clamped = Math.min(y.max, Math.max(y.min, v));
      return H - BOTTOM - ((clamped - y.min) / (y.max - y.min || 1)) * (H - TOP - BOTTOM);
    };
    const line = (points) =>
      points
        .filter(([, v]) => Number.isFinite(v))
        .map(([u, v]) => `${px(u).toFixed(1)},${py(v).toFixed(1)}`)
        .join(' ');
    const xTicks = x.ticks
      .map(
        ({
          at,
          text,
        }) => `<line class="tick" x1="${px(at)}" x2="${px(at)}" y1="${H - BOTTOM}" y2="${H - BOTTOM + 4}"/>
        <text class="tick-text" x="${px(at)}" y="${H - BOTTOM + 15}" text-anchor="middle">${text}</text>`,
      )
      .join('');
    const yTicks = y.ticks
      .map(
        ({ at, text }) => `<line class="grid" x1="${LEFT}" x2="${W - RIGHT}" y1="${py(at)}" y2="${py(at)}"/>
        <text class="tick-text" x="${LEFT - 4}" y="${py(at) + 4}" text-anchor="end">${text}</text>`,
      )
      .join('');
    this.element.innerHTML = `
      ${yTicks}
      ${xTicks}
      ${marks.map((m) => `<line class="mark" x1="${px(m)}" x2="${px(m)}" y1="${TOP}" y2="${H - BOTTOM}"/>`).join('')}
      ${cursor === undefined ? '' : `<line class="cursor" x1="${px(cursor)}" x2="${px(cursor)}" y1="${TOP}" y2="${H - BOTTOM}"/>`}
      <line class="axis" x1="${LEFT}" x2="${W - RIGHT}" y1="${H - BOTTOM}" y2="${H - BOTTOM}"/>
      <line class="axis" x1="${LEFT}" x2="${LEFT}" y1="${TOP}" y2="${H - BOTTOM}"/>
      <text class="axis-name" x="${W - RIGHT}" y="${H - 4}" text-anchor="end">${x.name}</text>
      <text class="axis-name" x="${LEFT + 4}" y="${TOP + 10}">${y.name}</text>
      ${series
        .map(
          ({ name, kind, points, dashed }) =>
            `<polyline class="series series-${kind}${dashed ? ' dashed' : ''}" data-series="${name}" points="${line(points)}"/>`,
        )
        .join('')}`;
  }
}
