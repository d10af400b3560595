import { STRINGS } from './strings.js';
import { typeset } from '../content/french-typography.js';

/** The languages of the course, the lecture's first. */
export const LANGUAGES = /** @type {const} */ (['fr', 'en']);

/**
 * The interface string `key` in `lang`, with `{name}` placeholders replaced from `params`.
 * An unknown key is returned as itself (visible in the page, and caught by the strings test). French strings get
 * French typography (web/content/french-typography.js) before the placeholders are filled: a parameter is inserted
 * as given (it may be what the reader typed).
 * @param {string} key
 * @param {'fr'|'en'} lang
 * @param {Record<string, string|number>} [params]
 * @returns {string}
 */
export function t(key, lang, params = {}) {
  const entry = STRINGS[key];
  const text = entry ? typesetTemplate(key, entry[lang], lang) : key;
  return text.replace(/\{(\w+)\}/g, (whole, name) => (name in params ? String(params[name]) : whole));
}

const typesetCache = new Map();
/** A string of the table in its language's typography, computed once per key and language. */
function typesetTemplate(key, text, lang) {
  if (lang !== 'fr' || typeof text !== 'string') return text;
  if (!typesetCache.has(key)) typesetCache.set(key, typeset(text, lang));
  return typesetCache.get(key);
}

/**
 * The course language a browser asks for: the first of its preferred languages that the course has,
 * else English (a reader whose browser asks for neither is likelier to read English).
 * @param {readonly string[]} preferred e.g. navigator.languages
 * @returns {'fr'|'en'}
 */
export function languageFromBrowser(preferred) {
  for (const tag of preferred ?? []) {
    const base = String(tag).toLowerCase().split('-')[0];
    if (base === 'fr' || base === 'en') return base;
  }
  return 'en';
}

/**
 * Fills every element under `root` that names a string: `data-i18n` sets its text, `data-i18n-<attr>` sets that
 * attribute (e.g. `data-i18n-aria-label`). Placeholders come from `data-i18n-params` (JSON).
 * @param {ParentNode} root
 * @param {'fr'|'en'} lang
 */
export function applyStrings(root, lang) {
  for (const el of root.querySelectorAll('[data-i18n], [data-i18n-aria-label], [data-i18n-title]')) {
    const params = el.dataset.i18nParams ? JSON.parse(el.dataset.i18nParams) : {};
    if (el.dataset.i18n) el.textContent = t(el.dataset.i18n, lang, params);
    if (el.dataset.i18nAriaLabel) el.setAttribute('aria-label', t(el.dataset.i18nAriaLabel, lang, params));
    if (el.dataset.i18nTitle) el.setAttribute('title', t(el.dataset.i18nTitle, lang, params));
  }
}

/**
 * A bilingual value from lesson data (`{fr, en}`) in `lang`.
 * @param {{fr: string, en: string}} value
 * @param {'fr'|'en'} lang
 */
export function pick(value, lang) {
  return value?.[lang] ?? value?.fr ?? '';
}
