import { Group } from 'three';
import { makePoint, makeSegment } from '../../scene/point-marker.js';
import { makePolyline } from '../../scene/polyline.js';
import { makeTextSprite } from '../../scene/text-sprite.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { disposeObject } from '../../scene/angle-arc.js';

/** equal steps of t whose points are ticked on each path: t = 0, 0.1, …, 1 */
export const TICKS = 11;
/** points of the great arc drawn (SLERP's path, densely) */
const ARC_POINTS = 65;
/**
 * the methods, their colours (the speed plot's series a, b, c) and the side of the path their ticks stand on: SLERP's
 * on one side, NLERP's on the other, LERP's a bead on NLERP's
 */
const METHODS = {
  lerp: { color: 0xe08a00, label: 'L', css: '#9a5c00', turn: Math.PI },
  nlerp: { color: 0x1f6fd1, label: 'N', css: '#1f6fd1', turn: Math.PI },
  slerp: { color: 0x8e44ad, label: 'S', css: '#8e44ad', turn: 0 },
};
/** LERP's beads on the longest arc (a half turn: q₁ on the unit sphere), scene units */
const BEAD = 0.022;
/**
 * a tick's length, as a part of the arc's length (at least of ARC_FLOOR, so that a short arc keeps readable ticks);
 * LERP's is this times its |q|
 */
const TICK = 0.15;
const ARC_FLOOR = 0.3;
/** the racers' arms are longer than the ticks, so that the moving points stand out */
const ARM = 0.25;
/** the height of the names, scene units */
const LABEL = 0.12;
/** how far the first view stands from the arc's middle, scene units */
const VIEW_DISTANCE = 2.1;

const sub = (a, b) => a.map((c, i) => c - b[i]);
const add = (a, b) => a.map((c, i) => c + b[i]);
const scale = (a, s) => a.map((c) => c * s);
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a) => scale(a, 1 / Math.hypot(...a));

/**
 * Directions across the projected path for each method's ticks, so that the rulers do not hide one another: SLERP's
 * and NLERP's ticks start on the path and point away from it on opposite sides.
 * @param {number[]} along the path's direction (q₀ = 1 projects to the centre, so the arc is a segment from it)
 */
function sides(along) {
  const d = unit(along);
  // the coordinate axis least along the path gives the first side; the second completes the frame
  const axis = [0, 1, 2].reduce((best, k) => (Math.abs(d[k]) < Math.abs(d[best]) ? k : best), 0);
  const e = [0, 0, 0];
  e[axis] = 1;
  const a = unit(cross(d, e));
  const b = cross(d, a);
  return Object.fromEntries(
    Object.entries(METHODS).map(([name, { turn }]) => [
      name,
      add(scale(a, Math.cos(turn)), scale(b, Math.sin(turn))),
    ]),
  );
}

/** the 3 numbers of point i of a batch of points */
const pointOf = (points, i) => Array.from(points.subarray(3 * i, 3 * i + 3));

/**
 * LERP, NLERP and SLERP from q₀ = 1 to q₁ seen on lesson 4's stereographic projection of S³ from the pole −1
 * (core.batch.stereographicFromQuats: the identity at the centre, the half turns on the unit sphere): the great arc
 * of q₀ and q₁ (a segment from the centre, since q₀ = 1: a meridian of lesson 4), and each method's points at
 * t = 0, 0.1, …, 1 (core.interpolationPath) ticked on it in its colour. SLERP's and NLERP's points are on S³ and
 * are projected as they are; LERP's are inside S³, where the projection is not defined: divided by their norm
 * (core.quatNormalize) they are NLERP's points, so LERP's marks are beads on NLERP's ticks, at |q| of the tick's
 * length from the path. The three racers' points at the current t ride on longer arms (LERP's at |q| of NLERP's).
 * @param {import('../../core/rotation-core').RotationCore} core
 */
export function makeProjectedPaths(core) {
  const group = new Group();
  group.add(makeUnitSphere({ opacity: 0.12 }));
  /** a name beside a point, smaller than makePoint's: this view is close */
  const named = (point, text, color) => {
    const label = makeTextSprite(text, color, LABEL);
    point.add(label);
    return label;
  };
  const centre = makePoint({ radius: 0.03, color: 0x55575f });
  const centreLabel = named(centre, 'q₀ = 1', '#55575f');
  const q1Marker = makePoint({ radius: 0.03, color: 0x55575f });
  const q1Label = named(q1Marker, 'q₁', '#55575f');
  group.add(centre, q1Marker);
  /** what depends on θ only: the arc and the ticks, rebuilt when θ changes */
  const drawn = new Group();
  /** the racers' arms, rebuilt at every t (three thin cylinders); their named points, moved */
  const arms = new Group();
  const balls = Object.fromEntries(
    Object.keys(METHODS).map((name) => [name, makePoint({ radius: 0.045, color: METHODS[name].color })]),
  );
  const ballLabels = Object.fromEntries(
    Object.entries(METHODS).map(([name, { label, css }]) => [name, named(balls[name], label, css)]),
  );
  group.add(drawn, arms, ...Object.values(balls));
  let key = '';
  let end = [0, 0, 0];
  let size = ARC_FLOOR;
  /** @type {Record<string, number[]>} */
  let across = {};
  let ticks = null;

  const project = (quats) => core.batch.stereographicFromQuats(quats);
  const clear = (g) => {
    for (const child of [...g.children]) {
      g.remove(child);
      disposeObject(child);
    }
  };
  const tick = (root, method, length, radius = 0.012) =>
    makeSegment(root, add(root, scale(across[method], length)), { color: METHODS[method].color, radius });
  /** LERP's mark: a bead on NLERP's tick of the same root, at `length` from the path (|q| of the tick) */
  const bead = (root, length, radius) => {
    const ball = makePoint({ radius, color: METHODS.lerp.color });
    ball.position.set(...add(root, scale(across.lerp, length)));
    return ball;
  };

  /** The arc and the ticks of the turn from q0 to q1 (redrawn only when q1 moves). */
  function drawPaths(q0, q1) {
    clear(drawn);
    const arc = project(core.interpolationPath('slerp', q0, q1, ARC_POINTS, {}).quats);
    const arcPoints = Array.from({ length: ARC_POINTS }, (_, i) => pointOf(arc, i));
    end = arcPoints[ARC_POINTS - 1];
    q1Marker.position.set(...end);
    across = sides(sub(end, arcPoints[0]));
    size = Math.max(ARC_FLOOR, Math.hypot(...sub(end, arcPoints[0])));
    // the names of q₀ and q₁ beyond the arc's ends, the racers' beyond their points, on their side
    const d = unit(sub(end, arcPoints[0]));
    centreLabel.position.set(...scale(d, -0.1));
    q1Label.position.set(...scale(d, 0.1));
    for (const name of ['slerp', 'nlerp']) ballLabels[name].position.set(...scale(across[name], 0.1));
    // LERP's point is on NLERP's arm: its name below it, off the arm
    ballLabels.lerp.position.set(...scale(d, -0.1));
    drawn.add(makePolyline(arcPoints, { color: 0x55575f }));

    const slerp = core.interpolationPath('slerp', q0, q1, TICKS, {});
    const nlerp = core.interpolationPath('nlerp', q0, q1, TICKS, {});
    const lerp = core.interpolationPath('lerp', q0, q1, TICKS, {});
    const radial = new Float64Array(4 * TICKS);
    for (let i = 0; i < TICKS; i++)
      radial.set(core.quatNormalize(Array.from(lerp.quats.subarray(4 * i, 4 * i + 4))), 4 * i);
    const at = { slerp: project(slerp.quats), nlerp: project(nlerp.quats), lerp: project(radial) };
    ticks = {
      slerp: Array.from({ length: TICKS }, (_, i) => pointOf(at.slerp, i)),
      nlerp: Array.from({ length: TICKS }, (_, i) => pointOf(at.nlerp, i)),
      lerp: Array.from({ length: TICKS }, (_, i) => pointOf(at.lerp, i)),
      lerpNorms: Array.from(lerp.norms),
      // the rotation from each tick to the next (radians): SLERP's all equal, NLERP's short at the ends
      steps: Object.fromEntries(
        [
          ['slerp', slerp],
          ['nlerp', nlerp],
        ].map(([name, path]) => [
          name,
          Array.from({ length: TICKS - 1 }, (_, i) =>
            core.geodesicAngle(
              Array.from(path.quats.subarray(4 * i, 4 * i + 4)),
              Array.from(path.quats.subarray(4 * i + 4, 4 * i + 8)),
            ),
          ),
        ]),
      ),
    };
    // on a short arc the ticks are closer: thinner, and smaller beads, so that neighbours stay apart
    const thin = Math.max(0.006, 0.012 * size);
    for (let i = 0; i < TICKS; i++) {
      drawn.add(tick(ticks.slerp[i], 'slerp', TICK * size, thin));
      drawn.add(tick(ticks.nlerp[i], 'nlerp', TICK * size, thin));
      drawn.add(bead(ticks.lerp[i], TICK * size * ticks.lerpNorms[i], BEAD * size));
    }
  }

  return {
    object: group,
    /**
     * Where to look from first, once update has run: half way from the centre to the unit sphere along the arc
     * (whatever θ, so that the picture keeps its scale: a small turn is a short arc near the centre), seen from
     * beside it with SLERP's ticks on one side and NLERP's on the other, a little from above.
     * @returns {{ target: number[], position: number[] }}
     */
    viewpoint() {
      const target = scale(unit(end), 0.5);
      const d = unit(end);
      const facing = unit(cross(d, across.slerp));
      return { target, position: add(target, scale(unit(add(facing, scale(d, 0.35))), VIEW_DISTANCE)) };
    },
    /**
     * The picture for q₀, q₁ and the racers' current points.
     * @param {number[]} q0 @param {number[]} q1
     * @param {{ lerp: number[], nlerp: number[], slerp: number[] }} now the three quaternions at the current t
     *   (LERP's as computed, not unit)
     * @returns {{ end: number[], ticks: { slerp: number[][], nlerp: number[][], lerp: number[][],
     *   lerpNorms: number[], steps: { slerp: number[], nlerp: number[] } }, current: Record<string, number[]>,
     *   lerpNorm: number }} the projected points drawn (q₁'s, the ticks', the racers'), LERP's norms, and the
     *   rotation angle from each tick to the next
     */
    update(q0, q1, now) {
      const next = JSON.stringify([q0, q1]);
      if (next !== key) {
        key = next;
        drawPaths(q0, q1);
      }
      clear(arms);
      const lerpNorm = core.quatNorm(now.lerp);
      const unitNow = { slerp: now.slerp, nlerp: now.nlerp, lerp: core.quatNormalize(now.lerp) };
      const current = {};
      for (const method of Object.keys(METHODS)) {
        const point = Array.from(core.stereographicFromQuat(unitNow[method]));
        current[method] = point;
        const length = ARM * size * (method === 'lerp' ? lerpNorm : 1);
        if (method !== 'lerp') arms.add(tick(point, method, length, 0.016));
        balls[method].position.set(...add(point, scale(across[method], length)));
      }
      return { end, ticks, current, lerpNorm };
    },
  };
}
