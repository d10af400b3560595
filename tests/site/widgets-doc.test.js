import { describe, expect, it } from 'vitest';
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { WIDGETS, loadAllWidgetSchemas } from '../../web/widgets/registry.js';

// the schemas load with their widget; these tests read them all
await loadAllWidgetSchemas();
import { EULER_SEQUENCES } from '../../web/core/rotation-core.js';

// docs/widgets.md's table of widgets and props is made from the widgets' props schemas (web/widgets/<name>/props.js):
// this test fails when the two differ. After changing a schema: UPDATE_DOCS=1 npx vitest run tests/site/widgets-doc.test.js

const docPath = fileURLToPath(new URL('../../docs/widgets.md', import.meta.url));
const BEGIN = '<!-- widgets table: made from web/widgets/*/props.js by tests/site/widgets-doc.test.js -->';
const END = '<!-- end of the widgets table -->';

/** A prop's type in a few words: its values, its item count, its range. */
function typeOf(schema) {
  if (schema.enum?.length === EULER_SEQUENCES.length) return 'an Euler sequence';
  if (schema.enum) return schema.enum.map((v) => `'${v}'`).join(' \\| ');
  if (schema.type === 'array') {
    const count = schema.minItems === schema.maxItems ? `${schema.minItems} × ` : '';
    return `[${count}${schema.items ? typeOf(schema.items) : 'any'}]`;
  }
  if (schema.type === 'object') {
    const keys = Object.keys(schema.properties ?? {});
    return keys.length ? `{ ${keys.join(', ')} }` : 'object';
  }
  const range = schema.minimum !== undefined ? ` in [${schema.minimum}, ${schema.maximum}]` : '';
  return `${schema.type}${range}`;
}

const show = (value) => (value === null ? 'none' : `\`${JSON.stringify(value)}\``);

/** @returns {string} the markdown table of every widget and its props with their defaults */
export function widgetsTable() {
  const rows = Object.entries(WIDGETS)
    .sort(([a], [b]) => a.localeCompare(b))
    .map(([name, { props, saved }]) => {
      const list = Object.entries(props.properties)
        .map(([prop, schema]) => `\`${prop}\`: ${typeOf(schema)} = ${show(schema.default)}`)
        .join('<br>');
      const restored = saved.map((entry) => (typeof entry === 'string' ? entry : entry[0])).join(', ');
      return `| \`${name}\` | ${props.description} | ${list} | ${restored || '—'} |`;
    });
  return [
    '| widget | what | props: type = default | restored from saved state |',
    '| --- | --- | --- | --- |',
    ...rows,
  ].join('\n');
}

describe('docs/widgets.md', () => {
  it('lists every widget with its props and their defaults, as the schemas say', () => {
    const doc = readFileSync(docPath, 'utf8');
    const start = doc.indexOf(BEGIN);
    const end = doc.indexOf(END);
    expect(start, `docs/widgets.md has the marker ${BEGIN}`).toBeGreaterThanOrEqual(0);
    const table = widgetsTable();
    if (process.env.UPDATE_DOCS) {
      writeFileSync(docPath, `${doc.slice(0, start + BEGIN.length)}\n\n${table}\n\n${doc.slice(end)}`);
      return;
    }
    expect(doc.slice(start + BEGIN.length, end).trim()).toBe(table);
  });

  it('describes every widget', () => {
    for (const [name, { props }] of Object.entries(WIDGETS)) {
      expect(props.description?.length, `${name}/props.js has a description`).toBeGreaterThan(10);
    }
  });
});
