import '../styles/site.css';
import './widget-page.css';
import { LANGUAGES } from '../i18n/i18n.js';
import { applyDocumentLanguage } from './language.js';
import { WIDGETS, hasWidget } from '../widgets/registry.js';
import { conforms } from './widget-props.js';
import { WidgetHost } from './widget-host.js';

/**
 * The page that holds one widget and nothing else, for its end-to-end test (tests/e2e/widgets/<name>.test.js) and for
 * working on it: `widget.html?name=<widget>&props=<JSON>&lang=fr|en&saved=<JSON>`. The widget is mounted by the
 * same WidgetHost as on a lesson page, with a store kept in memory (the page reads and writes no localStorage), so
 * `saved` stands for what a lesson page would have saved; every save is shown in `main[data-saved]`.
 * Bad parameters get a message that says what is wrong, never a blank page.
 */

const main = document.getElementById('main');
const params = new URLSearchParams(window.location.search);
const name = params.get('name') ?? '';
let lang = LANGUAGES.includes(params.get('lang')) ? params.get('lang') : 'en';

/** A store with the two calls the host makes, in memory. */
function memoryStore(saved) {
  let state = saved;
  return {
    widgetState: () => state,
    setWidgetState: (lessonId, key, value) => {
      state = value;
      main.dataset.saved = JSON.stringify(value);
    },
  };
}

/** @returns {unknown} the JSON of parameter `key`, or throws a message naming it */
function jsonParam(key, fallback) {
  const text = params.get(key);
  if (text === null) return fallback;
  try {
    return JSON.parse(text);
  } catch {
    throw new Error(`“${key}” is not JSON: ${text}`);
  }
}

/** The props that do not fit the widget's schema, as messages (lesson.json is checked the same way by the tests). */
function propErrors(schema, props) {
  if (!props || typeof props !== 'object' || Array.isArray(props)) return ['props must be a JSON object'];
  return Object.entries(props)
    .filter(([key, value]) => !schema.properties[key] || !conforms(schema.properties[key], value))
    .map(([key, value]) =>
      schema.properties[key]
        ? `prop “${key}” does not fit: ${JSON.stringify(value)}`
        : `unknown prop “${key}”`,
    );
}

function showError(message) {
  const error = document.createElement('p');
  error.className = 'widget-page-error';
  error.setAttribute('role', 'alert');
  error.textContent = message;
  main.append(error);
  main.dataset.ready = 'error';
}

async function build() {
  applyDocumentLanguage(lang);
  document.title = `${name} · widget`;
  main.innerHTML = `
    <div class="widget-page-bar">
      <h1></h1>
      <label>Language <select id="widget-lang">${LANGUAGES.map((l) => `<option>${l}</option>`).join('')}</select></label>
    </div>
    <div class="widget-slot"></div>`;
  main.querySelector('h1').textContent = name;
  if (!hasWidget(name)) {
    showError(`Unknown widget “${name}”. Widgets: ${Object.keys(WIDGETS).join(', ')}.`);
    return;
  }
  let props;
  let saved;
  try {
    props = jsonParam('props', {});
    saved = jsonParam('saved', undefined);
  } catch (error) {
    showError(error.message);
    return;
  }
  await WIDGETS[name].loadSchema();
  const errors = propErrors(WIDGETS[name].props, props);
  if (errors.length) {
    showError(errors.join('\n'));
    return;
  }
  const host = new WidgetHost({ store: memoryStore(saved), lessonId: 'widget-page', lang });
  await host.mountStep(main.querySelector('.widget-slot'), {
    id: 'widget',
    widgets: [{ widget: name, props }],
  });
  const select = main.querySelector('#widget-lang');
  select.value = lang;
  select.addEventListener('change', () => {
    lang = select.value;
    applyDocumentLanguage(lang);
    host.setLanguage(lang);
  });
  main.dataset.ready = host.failures.length ? 'error' : 'true';
}

build().catch((error) => showError(String(error?.message ?? error)));
