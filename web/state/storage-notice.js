import './storage-notice.css';
import { languageFromBrowser, t } from '../i18n/i18n.js';

/**
 * The line a page shows when the saved progress is not what the student left: damaged and repaired, unreadable,
 * saved by a newer version, storage disabled, or storage full. It says what was kept and what to do; it is absent
 * when all is well. One per page, right under the site header, updated after every change of the store (a write
 * that fails shows it, the next write that succeeds takes the "full" line away).
 */

/**
 * @param {import('./store.js').Store} store
 * @returns {{ key: string, params: object } | null} the message to show, null for none
 */
export function storageMessage(store) {
  const { status, dropped, kept } = store.loadReport;
  if (store.readOnly) return { key: 'storage.newer', params: {} };
  if (status === 'unavailable') return { key: 'storage.unavailable', params: {} };
  if (!store.lastWriteOk) return { key: 'storage.full', params: {} };
  if (status === 'repaired')
    return {
      key: 'storage.repaired',
      params: { lessons: kept.lessons, answers: kept.answers, dropped: dropped.length },
    };
  if (status === 'unreadable') return { key: 'storage.unreadable', params: {} };
  return null;
}

/**
 * Shows the store's message on the page and keeps it current.
 * @param {import('./store.js').Store} store
 * @param {Document} doc
 */
export function watchStorage(store, doc) {
  const line = doc.createElement('p');
  line.className = 'storage-notice';
  line.setAttribute('role', 'status');
  line.hidden = true;
  const header = doc.getElementById('site-header');
  if (header) header.after(line);
  else doc.body.prepend(line);
  const render = () => {
    const message = storageMessage(store);
    line.hidden = !message;
    line.dataset.status = message ? message.key.slice('storage.'.length) : '';
    if (!message) return (line.textContent = '');
    const lang =
      store.state.settings.lang ?? languageFromBrowser(navigator.languages ?? [navigator.language]);
    // Text, never markup: the counts are numbers, the words come from the strings table.
    line.textContent = t(message.key, lang, message.params);
  };
  store.subscribe(render);
  render();
}
