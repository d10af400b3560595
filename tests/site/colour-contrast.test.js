// The site's colours against WCAG 2.2 AA, computed from web/styles/base.css itself: text colours at least 4.5:1
// and the focus ring at least 3:1 on every background a text or a control sits on; the scene's CSS axis colours
// (its labels) are the page's.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { AXIS_CSS } from '../../web/scene/colors.js';

const css = readFileSync(new URL('../../web/styles/base.css', import.meta.url), 'utf8');
const root = css.slice(css.indexOf(':root'), css.indexOf('}', css.indexOf(':root')));
const vars = Object.fromEntries(
  [...root.matchAll(/--([\w-]+):\s*(#[0-9a-f]{6})/gi)].map((m) => [m[1], m[2]]),
);

/** WCAG relative luminance of #rrggbb */
function luminance(hex) {
  const [r, g, b] = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);
  const lin = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
  return 0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b);
}
const contrast = (a, b) => {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
};

const BACKGROUNDS = ['paper', 'card', 'accent-soft'];

it('computes contrast as WCAG does (black on white 21:1, a grey of known ratio)', () => {
  expect(contrast('#000000', '#ffffff')).toBeCloseTo(21, 6);
  expect(contrast('#767676', '#ffffff')).toBeCloseTo(4.54, 2);
});

describe.each(['ink', 'muted', 'accent', 'link', 'x', 'y', 'z', 'error'])('text colour --%s', (name) => {
  it.each(BACKGROUNDS)('is at least 4.5:1 on --%s', (bg) => {
    expect(vars[name], `--${name} is defined`).toMatch(/^#/);
    expect(contrast(vars[name], vars[bg])).toBeGreaterThanOrEqual(4.5);
  });
});

it.each(BACKGROUNDS)('the focus ring is at least 3:1 on --%s, and every focus outline uses it', (bg) => {
  expect(contrast(vars.focus, vars[bg])).toBeGreaterThanOrEqual(3);
  expect(css).toMatch(/:focus-visible\s*\{\s*outline:\s*3px solid var\(--focus\)/);
});

it('the scene labels its axes in the page colours', () => {
  expect(AXIS_CSS).toEqual({ x: vars.x, y: vars.y, z: vars.z });
});
