import './great-circle.css';

/** the drawing box (SVG user units), the circle's centre and radius */
const SIZE = 240;
const C = SIZE / 2;
const RADIUS = 84;

/**
 * One great circle of the hypersphere S³, drawn flat: every great circle is the unit circle of a plane through the
 * origin of R⁴, so once the caller names two orthonormal quaternions e₁, e₂ of that plane, a point q of the circle
 * is drawn at (q·e₁, q·e₂) and nothing is distorted (unlike a projection of all of S³ into 3-D, which must send
 * one point to infinity). Used to follow q along a turn about one axis (e₁ = 1, e₂ = (0, u)) and to see the
 * geodesic between two rotations (e₁ = q₁, e₂ in the plane of q₁ and q₂).
 *
 * The caller gives plane coordinates it read from the core's quaternions; this control only places them.
 */
export class GreatCircle {
  /** @param {{ name?: string }} [options] name: the panel's data-circle attribute, for tests */
  constructor({ name = 'circle' } = {}) {
    this.element = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
    this.element.setAttribute('class', 'great-circle');
    this.element.setAttribute('viewBox', `0 0 ${SIZE} ${SIZE}`);
    this.element.setAttribute('role', 'img');
    this.element.dataset.circle = name;
  }

  /** @param {string} label what the panel shows, for screen readers */
  setLabel(label) {
    this.element.setAttribute('aria-label', label);
  }

  /**
   * Draws the circle with its two axes, arcs and points.
   * @param {{ axes: { e1: string, e2: string },
   *   arcs?: { from: number, to: number, kind?: string }[],
   *   chords?: { from: number[], to: number[], kind?: string }[],
   *   points: { name: string, at: number[], kind?: 'filled' | 'hollow' | 'muted' }[] }} picture
   *   `arcs` go from angle `from` to angle `to` (radians in the plane, counter-clockwise from e₁, any length);
   *   `chords` are straight segments between plane coordinates, inside the disc (a linear interpolation's path);
   *   `points` are plane coordinates [q·e₁, q·e₂] of unit quaternions, or of others inside the disc
   */
  draw({ axes, arcs = [], chords = [], points }) {
    const x = (u) => C + RADIUS * u;
    const y = (v) => C - RADIUS * v;
    const arc = ({ from, to, kind = 'path' }) => {
      const steps = Math.max(2, Math.ceil((Math.abs(to - from) / Math.PI) * 48));
      const coords = Array.from({ length: steps + 1 }, (_, k) => {
        const a = from + ((to - from) * k) / steps;
        return `${x(Math.cos(a)).toFixed(1)},${y(Math.sin(a)).toFixed(1)}`;
      });
      return `<polyline class="arc arc-${kind}" points="${coords.join(' ')}"/>`;
    };
    const chord = ({ from, to, kind = 'path' }) =>
      `<line class="chord chord-${kind}" x1="${x(from[0]).toFixed(1)}" y1="${y(from[1]).toFixed(1)}" x2="${x(to[0]).toFixed(1)}" y2="${y(to[1]).toFixed(1)}"/>`;
    /** @type {number[][]} the labels placed so far, so that the next one does not sit on them */
    const placed = [];
    const point = ({ name, at, kind = 'filled' }) => {
      const [u, v] = at;
      const r = Math.hypot(u, v) || 1;
      // the name sits just outside the circle beside its point, turned along the circle past earlier names
      const angle = Math.atan2(v / r, u / r);
      const spot = (shift) => [x(1.24 * Math.cos(angle + shift)), y(1.24 * Math.sin(angle + shift)) + 4];
      const shifts = [0, 0.22, -0.22, 0.44, -0.44, 0.66, -0.66];
      const free = (s) => placed.every(([px, py]) => Math.hypot(px - spot(s)[0], py - spot(s)[1]) >= 20);
      const shift = shifts.find(free) ?? 0;
      const [lx, ly] = spot(shift);
      // a name on the left or right of the circle grows away from it, so that it stays inside the picture
      const side = Math.cos(angle + shift);
      const anchor = side > 0.5 ? 'start' : side < -0.5 ? 'end' : 'middle';
      const nudge = anchor === 'start' ? -8 : anchor === 'end' ? 8 : 0;
      placed.push([lx, ly]);
      return `<g class="point point-${kind}" data-point="${name}">
        <circle cx="${x(u).toFixed(2)}" cy="${y(v).toFixed(2)}" r="6"/>
        <text x="${(lx + nudge).toFixed(1)}" y="${ly.toFixed(1)}" text-anchor="${anchor}">${name}</text></g>`;
    };
    this.element.innerHTML = `
      <line class="axis" x1="${C - RADIUS - 14}" x2="${C + RADIUS + 14}" y1="${C}" y2="${C}"/>
      <line class="axis" x1="${C}" x2="${C}" y1="${C + RADIUS + 14}" y2="${C - RADIUS - 14}"/>
      <text class="axis-name" x="${SIZE - 4}" y="${C + 18}" text-anchor="end">${axes.e1}</text>
      <text class="axis-name" x="${C - 8}" y="12" text-anchor="end">${axes.e2}</text>
      <circle class="circle" cx="${C}" cy="${C}" r="${RADIUS}"/>
      ${arcs.map(arc).join('')}
      ${chords.map(chord).join('')}
      ${points.map(point).join('')}`;
    this.element.dataset.points = JSON.stringify(points.map(({ name, at }) => ({ name, at })));
  }
}
