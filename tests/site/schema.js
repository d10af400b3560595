// JSON Schema validation for the course's data (lessons, manifest, widget props) with Ajv, in
// strict mode so that a keyword Ajv does not know is an error rather than a silently skipped check.
import Ajv from 'ajv/dist/2020.js';

const ajv = new Ajv({ allErrors: true, strict: true });
const compiled = new WeakMap();

/** The errors of `value` against `schema`, as "path: message" strings ([] when valid). */
export function validate(schema, value) {
  let check = compiled.get(schema);
  if (!check) {
    check = ajv.compile(schema);
    compiled.set(schema, check);
  }
  if (check(value)) return [];
  return check.errors.map((e) => `${e.instancePath || '$'}: ${e.message}`);
}
