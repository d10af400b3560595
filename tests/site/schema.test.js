import { describe, expect, it } from 'vitest';
import { validate } from './schema.js';
import { lessonSchema } from './course-files.js';

describe('schema validation', () => {
  it('reports what is wrong, and passes what is right', () => {
    const schema = { type: 'object', required: ['id'], properties: { id: { type: 'string' } } };
    expect(validate(schema, { id: 'a' })).toEqual([]);
    expect(validate(schema, {})).toEqual(["$: must have required property 'id'"]);
    expect(validate(schema, { id: 3 })).toEqual(['/id: must be string']);
  });

  it('rejects a lesson without steps', () => {
    expect(validate(lessonSchema, { id: 'x' }).length).toBeGreaterThan(0);
  });
});
