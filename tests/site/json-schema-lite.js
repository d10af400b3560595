/**
 * A small JSON Schema validator for the subset the course's schemas use (lessons/lesson.schema.json,
 * tests/site/manifest.schema.json, the widgets' props in web/widgets/registry.js). A keyword outside the subset is
 * an error, so a schema cannot silently ask for a check that is not made.
 */

const ANNOTATIONS = new Set(['$schema', '$id', 'title', 'description', '$comment', 'default', 'examples']);
const KEYWORDS = new Set([
  'type',
  'enum',
  'const',
  'properties',
  'required',
  'additionalProperties',
  'items',
  'minItems',
  'maxItems',
  'minLength',
  'pattern',
  'minimum',
  'maximum',
  '$ref',
  '$defs',
  'anyOf',
]);

function typeOf(value) {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'array';
  if (Number.isInteger(value)) return 'integer';
  return typeof value;
}

function hasType(value, type) {
  const actual = typeOf(value);
  return actual === type || (type === 'number' && actual === 'integer');
}

/**
 * @param {object} schema the root schema ($ref resolves '#/$defs/<name>' against it)
 * @param {unknown} value
 * @returns {string[]} one message per violation, with the JSON path where it is
 */
export function validate(schema, value) {
  const errors = [];
  check(schema, value, '$', schema, errors);
  return errors;
}

function check(schema, value, path, root, errors) {
  for (const key of Object.keys(schema)) {
    if (!KEYWORDS.has(key) && !ANNOTATIONS.has(key))
      throw new Error(`schema keyword not supported: ${key} at ${path}`);
  }
  if (schema.$ref) {
    const match = schema.$ref.match(/^#\/\$defs\/(.+)$/);
    if (!match || !root.$defs?.[match[1]]) throw new Error(`unresolved $ref ${schema.$ref}`);
    check(root.$defs[match[1]], value, path, root, errors);
  }
  if (schema.type) {
    const types = Array.isArray(schema.type) ? schema.type : [schema.type];
    if (!types.some((t) => hasType(value, t))) {
      errors.push(`${path}: expected ${types.join(' or ')}, got ${typeOf(value)}`);
      return;
    }
  }
  if (schema.enum && !schema.enum.some((e) => e === value))
    errors.push(`${path}: ${JSON.stringify(value)} is not one of ${JSON.stringify(schema.enum)}`);
  if ('const' in schema && schema.const !== value)
    errors.push(`${path}: must be ${JSON.stringify(schema.const)}`);
  if (schema.anyOf) {
    const passing = schema.anyOf.some((option) => {
      const sub = [];
      check(option, value, path, root, sub);
      return sub.length === 0;
    });
    if (!passing) errors.push(`${path}: matches none of the allowed forms`);
  }
  if (typeof value === 'string') {
    if (schema.minLength !== undefined && value.length < schema.minLength)
      errors.push(`${path}: shorter than ${schema.minLength}`);
    if (schema.pattern && !new RegExp(schema.pattern, 'u').test(value))
      errors.push(`${path}: ${JSON.stringify(value)} does not match ${schema.pattern}`);
  }
  if (typeof value === 'number') {
    if (schema.minimum !== undefined && value < schema.minimum)
      errors.push(`${path}: below ${schema.minimum}`);
    if (schema.maximum !== undefined && value > schema.maximum)
      errors.push(`${path}: above ${schema.maximum}`);
  }
  if (Array.isArray(value)) {
    if (schema.minItems !== undefined && value.length < schema.minItems)
      errors.push(`${path}: fewer than ${schema.minItems} items`);
    if (schema.maxItems !== undefined && value.length > schema.maxItems)
      errors.push(`${path}: more than ${schema.maxItems} items`);
    if (schema.items) value.forEach((item, i) => check(schema.items, item, `${path}[${i}]`, root, errors));
  }
  if (typeOf(value) === 'object') {
    for (const key of schema.required ?? []) if (!(key in value)) errors.push(`${path}: missing "${key}"`);
    const properties = schema.properties ?? {};
    for (const [key, item] of Object.entries(value)) {
      if (properties[key]) check(properties[key], item, `${path}.${key}`, root, errors);
      else if (schema.additionalProperties === false) errors.push(`${path}: unexpected "${key}"`);
      else if (typeof schema.additionalProperties === 'object')
        check(schema.additionalProperties, item, `${path}.${key}`, root, errors);
    }
  }
}
