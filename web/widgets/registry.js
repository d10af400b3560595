/**
 * The widgets a lesson can embed, by the name lesson.json gives them (`steps[].widgets[].widget`). A widget is two
 * files of this folder: `<name>.js` (loaded only when a page needs it) and `<name>.props.js`, which exports `props`,
 * the JSON Schema of what lesson.json may pass (checked by tests/site). Adding a widget is adding those two files:
 * nothing here names a widget.
 *
 * A widget module exports `mount(host, context)` → `{ setLanguage(lang), destroy() }` where context is
 * `{ core, props, lang, saved, save, lessonId, stepId }` (docs/site.md).
 */

const schemas = import.meta.glob('./*.props.js', { eager: true, import: 'props' });
const modules = import.meta.glob(['./*.js', '!./*.props.js', '!./registry.js', '!./prop-types.js']);

/** @type {Record<string, { load: () => Promise<any>, props: object }>} */
export const WIDGETS = Object.fromEntries(
  Object.entries(schemas).map(([path, props]) => {
    const name = path.slice('./'.length, -'.props.js'.length);
    const load = modules[`./${name}.js`];
    if (!load) throw new Error(`widget ${name} has ${path} but no ${name}.js`);
    return [name, { load, props }];
  }),
);

/** @param {string} name @returns {boolean} */
export const hasWidget = (name) => Object.hasOwn(WIDGETS, name);
