import { LANGUAGES, t } from '../i18n/i18n.js';
import { manifest } from './course-data.js';

/**
 * The header of every page: the course title (a link home) and the fr/en switch, as two toggle buttons.
 * @param {HTMLElement} host
 * @param {{ lang: 'fr'|'en', onLanguage: (lang: 'fr'|'en') => void }} options
 * @returns {{ setLanguage(lang: 'fr'|'en'): void }}
 */
export function mountSiteHeader(host, { lang, onLanguage }) {
  host.className = 'site-header';
  host.innerHTML = `
    <a class="skip-link" href="#main"></a>
    <a class="brand" href="./index.html"></a>
    <div class="language-switch" role="group">
      ${LANGUAGES.map((l) => `<button type="button" lang="${l}" data-lang="${l}">${l.toUpperCase()}</button>`).join('')}
    </div>`;
  const brand = host.querySelector('.brand');
  const group = host.querySelector('.language-switch');
  const buttons = [...group.querySelectorAll('button')];
  for (const button of buttons) button.addEventListener('click', () => onLanguage(button.dataset.lang));

  function setLanguage(next) {
    host.querySelector('.skip-link').textContent = t('site.skip', next);
    brand.textContent = manifest.course.title[next];
    brand.setAttribute('aria-label', `${manifest.course.title[next]} — ${t('site.home', next)}`);
    group.setAttribute('aria-label', t('site.language', next));
    for (const button of buttons) {
      button.setAttribute('aria-pressed', String(button.dataset.lang === next));
      button.title = button.dataset.lang === 'fr' ? 'Français' : 'English';
    }
  }
  setLanguage(lang);
  return { setLanguage };
}

/** @param {HTMLElement} host @param {'fr'|'en'} lang */
export function renderSiteFooter(host, lang) {
  host.className = 'site-footer';
  host.innerHTML =
    '<span></span> · <a class="converter-link" href="./converter.html"></a> · <a class="report-link" href="./report.html"></a>';
  host.querySelector('span').textContent = t('site.footer', lang);
  host.querySelector('.converter-link').textContent = t('converter.link', lang);
  host.querySelector('.report-link').textContent = t('site.classReport', lang);
}
