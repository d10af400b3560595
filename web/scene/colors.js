/**
 * The course's colours. Axes: x red, y green, z blue (always also labelled with their letter, for readers who do
 * not see the colours). Hex numbers for three.js, CSS strings for the page (styles/base.css mirrors them).
 */
export const AXIS_COLORS = { x: 0xd62728, y: 0x2ca02c, z: 0x1f5fd6 };
export const AXIS_CSS = { x: '#c21f1f', y: '#197a19', z: '#1f5fd6' };
/** the highlight of a rotation axis or an angle arc */
export const ACCENT = 0xe08a00;
export const BODY_COLORS = { hull: 0xe9e2cf, nose: 0x4a4a55, fin: 0x8e44ad, wingTip: 0xf2b632 };
export const BACKGROUND = 0xf7f7f4;
/** the cross product x × y of the handedness widget (the lesson's "yellow arrow") */
export const CROSS_COLOR = 0xe3b200;
export const CROSS_CSS = '#8a6a00';
