/**
 * The props a widget mounts with, decided once for every widget (web/widgets/<name>/props.js):
 *   1. what the student changed last time (saved state), for the props the widget lists in `saved`, when the saved
 *      value still fits the prop's schema (an old or hand-edited state is ignored, never trusted);
 *   2. else what lesson.json gives;
 *   3. else the schema's `default`.
 * So a widget reads `props.x` and never re-implements `saved?.x ?? props.x ?? default`.
 */

/**
 * Whether `value` fits `schema`, for the JSON Schema keywords the widgets' props use (type, enum, minimum, maximum,
 * minItems, maxItems, items, properties, additionalProperties: false). lesson.json itself is validated in full by
 * the tests (tests/site/lessons.test.js, with Ajv); this guards saved state in the page.
 * @param {any} schema @param {unknown} value @returns {boolean}
 */
export function conforms(schema, value) {
  if (!schema || typeof schema !== 'object') return true;
  if (schema.enum && !schema.enum.some((option) => option === value)) return false;
  switch (schema.type) {
    case 'number':
      if (!Number.isFinite(value)) return false;
      break;
    case 'integer':
      if (!Number.isInteger(value)) return false;
      break;
    case 'boolean':
      if (typeof value !== 'boolean') return false;
      break;
    case 'string':
      if (typeof value !== 'string') return false;
      break;
    case 'array':
      if (!Array.isArray(value)) return false;
      if (schema.minItems !== undefined && value.length < schema.minItems) return false;
      if (schema.maxItems !== undefined && value.length > schema.maxItems) return false;
      if (schema.items && !value.every((item) => conforms(schema.items, item))) return false;
      break;
    case 'object':
      if (!value || typeof value !== 'object' || Array.isArray(value)) return false;
      for (const [key, item] of Object.entries(value)) {
        const property = schema.properties?.[key];
        if (!property && schema.additionalProperties === false) return false;
        if (property && !conforms(property, item)) return false;
      }
      for (const key of schema.required ?? []) if (!Object.hasOwn(value, key)) return false;
      break;
    default:
  }
  if (typeof value === 'number') {
    if (schema.minimum !== undefined && value < schema.minimum) return false;
    if (schema.maximum !== undefined && value > schema.maximum) return false;
  }
  return true;
}

/**
 * @param {{ properties?: Record<string, any> }} schema the widget's props schema, with defaults
 * @param {Record<string, unknown> | undefined} given what lesson.json passes
 * @param {unknown} saved the widget's saved state, if any
 * @param {readonly (string | readonly [string, string])[]} [savedNames] the props restored from saved state: a name,
 *   or [prop, name in the saved state] where an older state named it otherwise
 * @returns {Record<string, any>} fresh copies: a widget may keep and change them. An object prop (e.g. angles by
 *   axis, `{ y: 45 }`) is laid over its default key by key; arrays and plain values replace it.
 */
export function propsFor(schema, given = {}, saved = undefined, savedNames = []) {
  const props = {};
  for (const [name, property] of Object.entries(schema.properties ?? {})) {
    const value = Object.hasOwn(given ?? {}, name) ? over(property.default, given[name]) : property.default;
    if (value !== undefined) props[name] = structuredClone(value);
  }
  if (saved && typeof saved === 'object') {
    for (const entry of savedNames) {
      const [name, savedName] = typeof entry === 'string' ? [entry, entry] : entry;
      const value = saved[savedName];
      if (value !== undefined && conforms(schema.properties?.[name], value))
        props[name] = over(props[name], value);
    }
  }
  return props;
}

const isPlainObject = (value) => Boolean(value) && typeof value === 'object' && !Array.isArray(value);

/** `value` over `base`: key by key for two objects, else `value`; always a fresh copy. */
function over(base, value) {
  return structuredClone(isPlainObject(base) && isPlainObject(value) ? { ...base, ...value } : value);
}
