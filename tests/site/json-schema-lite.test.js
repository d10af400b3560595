import { describe, expect, it } from 'vitest';
import { validate } from './json-schema-lite.js';

const schema = {
  type: 'object',
  required: ['id', 'steps'],
  additionalProperties: false,
  properties: {
    id: { $ref: '#/$defs/slug' },
    steps: { type: 'array', minItems: 1, items: { type: 'object', required: ['id'] } },
    kind: { enum: ['a', 'b'] },
    angle: { type: 'number', minimum: -180, maximum: 180 },
    code: { anyOf: [{ type: 'boolean' }, { type: 'string', pattern: '\\.cpp$' }] },
  },
  $defs: { slug: { type: 'string', pattern: '^[a-z]+(-[a-z]+)*$' } },
};

describe('the schema validator used by the site tests', () => {
  it('accepts a valid document', () => {
    expect(
      validate(schema, { id: 'two-frames', steps: [{ id: 'a' }], kind: 'a', angle: 30, code: true }),
    ).toEqual([]);
  });

  it('reports each kind of violation with its path', () => {
    const errors = validate(schema, {
      id: 'Two Frames',
      steps: [{}],
      kind: 'c',
      angle: 200,
      code: 'x.py',
      extra: 1,
    });
    expect(errors).toEqual(
      expect.arrayContaining([
        expect.stringContaining('$.id'),
        expect.stringContaining('$.steps[0]: missing "id"'),
        expect.stringContaining('$.kind'),
        expect.stringContaining('$.angle: above 180'),
        expect.stringContaining('$.code: matches none'),
        expect.stringContaining('unexpected "extra"'),
      ]),
    );
  });

  it('reports missing required keys and wrong types', () => {
    expect(validate(schema, { steps: [] })).toEqual(['$: missing "id"', '$.steps: fewer than 1 items']);
    expect(validate(schema, [])).toEqual(['$: expected object, got array']);
  });

  it('refuses a schema keyword it does not implement, rather than skip the check', () => {
    expect(() => validate({ type: 'string', format: 'email' }, 'x')).toThrow(/not supported: format/);
  });
});
