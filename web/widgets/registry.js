/**
 * The widgets a lesson can embed, by the name lesson.json gives them (`steps[].widgets[].widget`). A widget is one
 * folder of web/widgets/, named like the widget:
 *   widget.js   exports mount(host, context) → { setLanguage(lang), destroy() } (loaded only when a page needs it)
 *   props.js    exports `props`, the JSON Schema of what lesson.json may pass, every property with its `default`,
 *               and `saved`, the props the student's last change overrides (web/app/widget-props.js applies both,
 *               so the widget reads `props.x` and never guesses)
 *   strings.js  exports `STRINGS`, its interface words in French and English (merged by web/i18n/strings.js)
 *   <name>.css  its styles, imported by widget.js (optional)
 * and its end-to-end test, tests/e2e/widgets/<name>.test.js, on the page that holds only that widget
 * (web/widget.html). Adding a widget is adding that folder: nothing here names a widget.
 *
 * context is `{ core, props, lang, saved, save, stepId }` (docs/widgets.md).
 */

import { loadWidgetStrings } from '../i18n/strings.js';

// Neither a widget's code nor its props' schema nor its words are in a page until it mounts one (issue 11).
const schemas = import.meta.glob('./*/props.js');
const modules = import.meta.glob('./*/widget.js');

/**
 * Each widget by name. `load()` brings its code, its schema and its words (web/i18n/strings.js) and resolves to its
 * module; `props` (the schema) and `saved` are set once `load()` or `loadSchema()` has resolved.
 * @type {Record<string, { load: () => Promise<any>, loadSchema: () => Promise<void>, props: object | null,
 *   saved: readonly (string | string[])[] }>}
 */
export const WIDGETS = Object.fromEntries(
  Object.keys(schemas).map((path) => {
    const name = path.slice('./'.length, -'/props.js'.length);
    const code = modules[`./${name}/widget.js`];
    if (!code) throw new Error(`widget ${name} has ${path} but no ${name}/widget.js`);
    let schema = null;
    const entry = {
      props: null,
      saved: [],
      loadSchema: () =>
        (schema ??= schemas[path]().then(({ props, saved = [] }) => {
          entry.props = props;
          entry.saved = saved;
        })),
      load: () =>
        Promise.all([code(), entry.loadSchema(), loadWidgetStrings(name)]).then(([module]) => module),
    };
    return [name, entry];
  }),
);

/** Loads every widget's schema (the tests that read them all). @returns {Promise<void>} */
export async function loadAllWidgetSchemas() {
  await Promise.all(Object.values(WIDGETS).map((widget) => widget.loadSchema()));
}

/** @param {string} name @returns {boolean} */
export const hasWidget = (name) => Object.hasOwn(WIDGETS, name);
