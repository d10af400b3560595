import { languageFromBrowser } from '../i18n/i18n.js';

/**
 * The page's language: the student's choice if saved, else the browser's.
 * @param {import('../state/store.js').Store} store
 * @returns {'fr'|'en'}
 */
export function currentLanguage(store) {
  return store.state.settings.lang ?? languageFromBrowser(navigator.languages ?? [navigator.language]);
}

/** Sets the document's language (screen readers, hyphenation, the :lang() CSS). @param {'fr'|'en'} lang */
export function applyDocumentLanguage(lang) {
  document.documentElement.lang = lang;
}
