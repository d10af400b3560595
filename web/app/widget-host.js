import { WIDGETS, hasWidget } from '../widgets/registry.js';
import { getCore } from './core.js';
import { propsFor } from './widget-props.js';
import { t } from '../i18n/i18n.js';

/**
 * Mounts the widgets a step names in lesson.json, each in its own host element, looked up by name in the registry.
 * Every widget gets the core, its props (lesson.json's, with the schema's defaults and the student's saved changes
 * applied: web/app/widget-props.js), the language, and its saved state under `<step-id>/<index>`.
 * A widget that is unknown or fails shows a message in its place; the rest of the page keeps working.
 */
export class WidgetHost {
  /**
   * @param {{ store: import('../state/store.js').Store, lessonId: string, lang: 'fr'|'en' }} options
   */
  constructor({ store, lessonId, lang }) {
    this.store = store;
    this.lessonId = lessonId;
    this.lang = lang;
    /** @type {{ setLanguage(lang: string): void, destroy(): void }[]} */
    this.mounted = [];
    this.failures = [];
  }

  /**
   * @param {HTMLElement} container where the step's widgets go
   * @param {{ id: string, widgets?: { widget: string, props?: object }[] }} step
   * @returns {Promise<void>} when all of the step's widgets are mounted
   */
  async mountStep(container, step) {
    container.dataset.widgets = 'loading';
    await Promise.all(
      (step.widgets ?? []).map(async ({ widget, props }, index) => {
        const host = document.createElement('div');
        host.className = 'widget';
        host.dataset.widget = widget;
        container.append(host);
        if (!hasWidget(widget)) return this.fail(host, 'lesson.widgetMissing', { name: widget });
        const key = `${step.id}/${index}`;
        try {
          const [module, core] = await Promise.all([WIDGETS[widget].load(), getCore()]);
          const { props: schema, saved: savedNames } = WIDGETS[widget];
          const saved = this.store.widgetState(this.lessonId, key);
          const instance = module.mount(host, {
            core,
            props: propsFor(schema, props, saved, savedNames),
            lang: this.lang,
            saved,
            save: (value) => this.store.setWidgetState(this.lessonId, key, value),
            stepId: step.id,
          });
          this.mounted.push(instance);
          host.dataset.ready = 'true';
        } catch (error) {
          this.fail(host, 'lesson.coreFailed', { reason: error?.message ?? String(error) });
          console.warn(`widget ${widget} in step ${step.id}:`, error);
        }
      }),
    );
    container.dataset.widgets = 'ready';
  }

  fail(host, key, params) {
    const message = document.createElement('p');
    message.className = 'widget-error';
    message.setAttribute('role', 'note');
    message.dataset.i18n = key;
    message.dataset.i18nParams = JSON.stringify(params);
    message.textContent = t(key, this.lang, params);
    host.append(message);
    this.failures.push(host);
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.lang = lang;
    for (const widget of this.mounted) widget.setLanguage(lang);
  }
}
