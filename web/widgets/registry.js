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

const schemas = import.meta.glob('./*/props.js', { eager: true });
const modules = import.meta.glob('./*/widget.js');

/** @type {Record<string, { load: () => Promise<any>, props: object, saved: readonly (string | string[])[] }>} */
export const WIDGETS = Object.fromEntries(
  Object.entries(schemas).map(([path, { props, saved = [] }]) => {
    const name = path.slice('./'.length, -'/props.js'.length);
    const code = modules[`./${name}/widget.js`];
    if (!code) throw new Error(`widget ${name} has ${path} but no ${name}/widget.js`);
    // its words with its code (web/i18n/strings.js)
    const load = () => Promise.all([code(), loadWidgetStrings(name)]).then(([module]) => module);
    return [name, { load, props, saved }];
  }),
);

/** @param {string} name @returns {boolean} */
export const hasWidget = (name) => Object.hasOwn(WIDGETS, name);
