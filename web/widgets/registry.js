/**
 * The widgets a lesson can embed, by the name lesson.json gives them (`steps[].widgets[].widget`). A widget is one
 * folder of web/widgets/, named like the widget:
 *   widget.js   exports mount(host, context) → { setLanguage(lang), destroy() } (loaded only when a page needs it)
 *   props.js    exports `props`, the JSON Schema of what lesson.json may pass, every property with its `default`
 *               (the host fills the defaults in, so the widget reads `props.x` and never guesses)
 *   strings.js  exports `STRINGS`, its interface words in French and English (merged by web/i18n/strings.js)
 *   <name>.css  its styles, imported by widget.js (optional)
 * and its end-to-end test, tests/e2e/widgets/<name>.test.js, on the page that holds only that widget
 * (web/widget.html). Adding a widget is adding that folder: nothing here names a widget.
 *
 * context is `{ core, props, lang, saved, save, stepId }` (docs/widgets.md).
 */

const schemas = import.meta.glob('./*/props.js', { eager: true, import: 'props' });
const modules = import.meta.glob('./*/widget.js');

/** @type {Record<string, { load: () => Promise<any>, props: object }>} */
export const WIDGETS = Object.fromEntries(
  Object.entries(schemas).map(([path, props]) => {
    const name = path.slice('./'.length, -'/props.js'.length);
    const load = modules[`./${name}/widget.js`];
    if (!load) throw new Error(`widget ${name} has ${path} but no ${name}/widget.js`);
    return [name, { load, props }];
  }),
);

/** @param {string} name @returns {boolean} */
export const hasWidget = (name) => Object.hasOwn(WIDGETS, name);

/**
 * The props a widget mounts with: what lesson.json gives, and the schema's default for every property it leaves out
 * (one level deep, as the schemas are: objects and arrays are copied, so a widget may keep them).
 * @param {{ properties?: Record<string, { default?: unknown }> }} schema
 * @param {Record<string, unknown>} [given]
 * @returns {Record<string, unknown>}
 */
export function withDefaults(schema, given = {}) {
  const props = {};
  for (const [name, property] of Object.entries(schema.properties ?? {})) {
    const value = Object.hasOwn(given, name) ? given[name] : property.default;
    if (value !== undefined) props[name] = structuredClone(value);
  }
  return props;
}
