/**
 * The keyframes' presets, intrinsic ZYX Euler angles in degrees, one triple per key.
 * `zigzag`: the body swings left and right while pitching, so each key changes the axis of the turn.
 * `oneAxis`: five keys 40° apart about z, on one great circle of S³ at equal steps: piecewise SLERP runs at one
 * constant speed and has nothing to smooth. `tumble`: large turns about changing axes.
 */
export const PRESETS = {
  zigzag: [
    [0, 0, 0],
    [50, 20, 0],
    [0, 40, 30],
    [-50, 20, 60],
    [0, 0, 90],
  ],
  oneAxis: [
    [-80, 0, 0],
    [-40, 0, 0],
    [0, 0, 0],
    [40, 0, 0],
    [80, 0, 0],
  ],
  tumble: [
    [0, 0, 0],
    [90, 0, 0],
    [90, 80, 0],
    [-30, 60, 120],
    [-120, -20, 150],
  ],
};
export const PRESET_NAMES = Object.keys(PRESETS);
