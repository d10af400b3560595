import { t } from '../i18n/i18n.js';
import { getCore } from './core.js';
import { exportSubmission } from '../exercises/export-submission.js';
import { importRefusal } from '../state/import-refusal.js';

/**
 * Export, import and erase of the whole saved state. Export downloads a JSON file; import reads one, checks it
 * (format, schema version, shape) and refuses it with a message if anything is wrong, changing nothing.
 * @param {HTMLElement} host
 * @param {{ store: import('../state/store.js').Store, lang: 'fr'|'en', onChanged: () => void }} options
 */
export function renderStatePanel(host, { store, lang, onChanged }) {
  host.className = 'state-panel';
  host.innerHTML = `
    <h2 id="state-title"></h2>
    <p class="state-explain"></p>
    <div class="state-actions">
      <button type="button" data-action="submit" class="primary"></button>
      <button type="button" data-action="export"></button>
      <label class="file-button"><input type="file" accept="application/json,.json" data-action="import"><span></span></label>
      <button type="button" data-action="reset" class="danger"></button>
    </div>
    <p class="state-message" role="status" aria-live="polite"></p>`;
  host.setAttribute('aria-labelledby', 'state-title');
  host.querySelector('h2').textContent = t('state.title', lang);
  host.querySelector('.state-explain').textContent = t('state.explain', lang);
  const submitButton = host.querySelector('[data-action=submit]');
  submitButton.textContent = t('state.submit', lang);
  const exportButton = host.querySelector('[data-action=export]');
  const importInput = host.querySelector('[data-action=import]');
  const resetButton = host.querySelector('[data-action=reset]');
  const message = host.querySelector('.state-message');
  exportButton.textContent = t('state.export', lang);
  host.querySelector('.file-button span').textContent = t('state.import', lang);
  resetButton.textContent = t('state.reset', lang);

  exportButton.addEventListener('click', () =>
    download(store.exportText(), `mouvements-3d-progress-${new Date().toISOString().slice(0, 10)}.json`),
  );

  // The file to hand in: answers only, for the instructor's grader (docs/submissions.md).
  // At any time: before the student gave their id the file is anonymous, says so, and the message says what to do.
  submitButton.addEventListener('click', async () => {
    let file;
    try {
      file = exportSubmission(store, await getCore());
    } catch (error) {
      message.textContent = t('state.exportFailed', lang, { reason: error?.message ?? String(error) });
      message.className = 'state-message error';
      return;
    }
    download(file.text, file.fileName);
    const key = file.anonymous ? 'state.submittedAnonymous' : 'state.submitted';
    message.textContent = t(key, lang, { file: file.fileName, count: file.count });
    message.className = `state-message ${file.anonymous ? 'error' : 'ok'}`;
  });

  importInput.addEventListener('change', async () => {
    const file = importInput.files?.[0];
    if (!file) return;
    const text = await file.text();
    const problems = store.importText(text);
    importInput.value = '';
    if (problems.length) {
      const { key, params } = importRefusal(text, problems);
      message.textContent = t(key, lang, params);
      message.className = 'state-message error';
      return;
    }
    onChanged(t('state.imported', lang));
  });

  resetButton.addEventListener('click', () => {
    if (!window.confirm(t('state.resetConfirm', lang))) return;
    store.reset();
    onChanged(t('state.erased', lang));
  });

  return {
    /** @param {string} text shown after the page re-rendered */
    say(text) {
      message.textContent = text;
      message.className = 'state-message ok';
    },
  };
}

function download(text, fileName) {
  const blob = new Blob([text], { type: 'application/json' });
  const link = document.createElement('a');
  link.href = URL.createObjectURL(blob);
  link.download = fileName;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 1000);
}
