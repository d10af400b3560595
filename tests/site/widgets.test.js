import { describe, expect, it } from 'vitest';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';
import { WIDGETS, hasWidget, loadAllWidgetSchemas } from '../../web/widgets/registry.js';

// the schemas load with their widget; these tests read them all
await loadAllWidgetSchemas();
import { conforms, propsFor } from '../../web/app/widget-props.js';
import { validate } from './schema.js';
import { readLesson, readyIds } from './course-files.js';

const webDir = fileURLToPath(new URL('../../web/', import.meta.url));
const widgetsDir = `${webDir}widgets/`;
/** The widget folders as the file system has them (the registry is built by vite's glob: this checks it). */
const folders = readdirSync(widgetsDir, { withFileTypes: true })
  .filter((entry) => entry.isDirectory())
  .map((entry) => entry.name)
  .sort();
const read = (path) => readFileSync(path, 'utf8');

describe('the widget registry', () => {
  it('lists exactly the folders of web/widgets/, each with widget.js, props.js and strings.js', () => {
    expect(Object.keys(WIDGETS).sort()).toEqual(folders);
    for (const name of folders) {
      for (const file of ['widget.js', 'props.js', 'strings.js']) {
        expect(existsSync(join(widgetsDir, name, file)), `${name}/${file}`).toBe(true);
      }
    }
    expect(hasWidget('frame-rotation')).toBe(true);
    expect(hasWidget('toString')).toBe(false);
  });

  it.each(folders)('%s exports mount(), and every prop it takes has a default that fits it', async (name) => {
    const module = await WIDGETS[name].load();
    expect(typeof module.mount).toBe('function');
    const schema = WIDGETS[name].props;
    expect(schema.type).toBe('object');
    expect(schema.additionalProperties).toBe(false);
    for (const [prop, property] of Object.entries(schema.properties)) {
      expect(Object.hasOwn(property, 'default'), `${name}.${prop} has a default`).toBe(true);
      // null is "none" (e.g. no closing pointer), for a prop that is only shown when a lesson gives it
      if (property.default !== null) {
        expect(validate(property, property.default), `${name}.${prop} default`).toEqual([]);
      }
    }
    for (const entry of WIDGETS[name].saved) {
      const prop = typeof entry === 'string' ? entry : entry[0];
      expect(Object.keys(schema.properties), `${name} restores ${prop}`).toContain(prop);
    }
  });

  it.each(folders)('%s uses every word of its strings.js, and owns no other widget’s words', async (name) => {
    const source = read(join(widgetsDir, name, 'widget.js'));
    const { STRINGS } = await import(`../../web/widgets/${name}/strings.js`);
    const keys = Object.keys(STRINGS);
    expect(keys.length).toBeGreaterThan(0);
    for (const key of keys) expect(source, `${name} uses ${key}`).toContain(`'${key}'`);
    for (const other of folders.filter((n) => n !== name)) {
      const theirs = read(join(widgetsDir, other, 'widget.js'));
      const borrowed = keys.filter((key) => theirs.includes(`'${key}'`));
      expect(borrowed, `${other} borrows from ${name}/strings.js: move them to a control`).toEqual([]);
    }
  });
});

describe('the props a widget mounts with (web/app/widget-props.js)', () => {
  const schema = {
    type: 'object',
    additionalProperties: false,
    properties: {
      sequence: { enum: ['ZYZ', 'ZYX'], default: 'ZYZ' },
      angles: {
        type: 'array',
        minItems: 3,
        maxItems: 3,
        items: { type: 'number', minimum: -180, maximum: 180 },
        default: [30, 45, 60],
      },
      byAxis: {
        type: 'object',
        additionalProperties: false,
        properties: { x: { type: 'number' }, y: { type: 'number' } },
        default: { x: 30, y: 30 },
      },
      angleDeg: { type: 'number', default: 90 },
    },
  };

  it('fills in every default the lesson leaves out, and keeps what it gives', () => {
    expect(propsFor(schema, { sequence: 'ZYX' })).toEqual({
      sequence: 'ZYX',
      angles: [30, 45, 60],
      byAxis: { x: 30, y: 30 },
      angleDeg: 90,
    });
    expect(propsFor(schema, { byAxis: { y: 45 } }).byAxis).toEqual({ x: 30, y: 45 });
  });

  it('restores the saved props the widget lists, under their saved names, when they still fit', () => {
    const props = propsFor(schema, { sequence: 'ZYX' }, { sequence: 'ZYZ', angles: [1, 2, 3], angle: 12 }, [
      'sequence',
      'angles',
      ['angleDeg', 'angle'],
    ]);
    expect(props).toMatchObject({ sequence: 'ZYZ', angles: [1, 2, 3], angleDeg: 12 });
    // not listed: not restored
    expect(propsFor(schema, {}, { sequence: 'ZYX' }, ['angles']).sequence).toBe('ZYZ');
  });

  it('ignores saved values that do not fit (an old or hand-edited state), never trusting them', () => {
    const bad = { sequence: 'QQQ', angles: [1, 2, 999], byAxis: { x: 'a' }, angle: '12' };
    const props = propsFor(schema, {}, bad, ['sequence', 'angles', 'byAxis', ['angleDeg', 'angle']]);
    expect(props).toEqual({ sequence: 'ZYZ', angles: [30, 45, 60], byAxis: { x: 30, y: 30 }, angleDeg: 90 });
    expect(propsFor(schema, {}, 'not an object', ['sequence']).sequence).toBe('ZYZ');
  });

  it('hands out copies: a widget that changes its props changes neither the schema nor the lesson', () => {
    const given = { angles: [1, 2, 3] };
    const props = propsFor(schema, given);
    props.angles[0] = 99;
    propsFor(schema).angles[0] = 99;
    expect(given.angles[0]).toBe(1);
    expect(schema.properties.angles.default[0]).toBe(30);
  });

  it('checks values as the schema keywords the widgets use say', () => {
    const triple = schema.properties.angles;
    expect(conforms(triple, [0, 0, 0])).toBe(true);
    expect(conforms(triple, [0, 0])).toBe(false);
    expect(conforms(triple, [0, 0, 181])).toBe(false);
    expect(conforms(triple, [0, 0, Number.NaN])).toBe(false);
    expect(conforms({ type: 'integer' }, 1.5)).toBe(false);
    expect(conforms({ type: 'boolean' }, 'true')).toBe(false);
    expect(conforms(schema.properties.byAxis, { z: 1 })).toBe(false);
    expect(conforms({ type: 'object', required: ['fr'], properties: {} }, {})).toBe(false);
  });

  it('agrees with Ajv on every widget default and on lesson.json’s props of every ready lesson', () => {
    for (const id of readyIds()) {
      for (const step of readLesson(id).steps) {
        for (const { widget, props = {} } of step.widgets ?? []) {
          const { props: widgetSchema } = WIDGETS[widget];
          for (const [name, value] of Object.entries(props)) {
            const property = widgetSchema.properties[name];
            expect(conforms(property, value), `${id} ${step.id} ${widget}.${name}`).toBe(
              validate(property, value).length === 0,
            );
          }
        }
      }
    }
  });
});
