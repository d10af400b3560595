import { describe, expect, it } from 'vitest';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { WIDGETS, hasWidget } from '../../web/widgets/registry.js';

describe('the widget registry', () => {
  it.each(Object.keys(WIDGETS))('%s is one file in web/widgets/ exporting mount()', async (name) => {
    expect(existsSync(fileURLToPath(new URL(`../../web/widgets/${name}.js`, import.meta.url)))).toBe(true);
    const module = await WIDGETS[name].load();
    expect(typeof module.mount).toBe('function');
    expect(WIDGETS[name].props.type).toBe('object');
  });

  it('has the two widgets the first lesson needs, and nothing under an unknown name', () => {
    expect(hasWidget('frame-rotation')).toBe(true);
    expect(hasWidget('elementary-rotations')).toBe(true);
    expect(hasWidget('toString')).toBe(false);
  });
});
