import { courseConfig } from '../app/course-config.js';
import { t } from '../i18n/i18n.js';
import { escapeHtml as esc } from '../lib/html.js';

/**
 * Who the exercises are for. A student types their student id (and name) once; their variants derive from it
 * (docs/exercises.md, deriveSeed), so they see the same numbers in every browser and the instructor's grader can
 * regrade them. Until then the browser gets an anonymous id of its own, so that neighbours still see different
 * variants; answers given under it stay with it.
 * What the student types is the identifier the course matches them on (course.json "studentIdentifier": the
 * student number, the email address or the username the LMS knows them by), asked for with that label, so the
 * instructor's grader finds them on the roster (docs/submissions.md).
 */

/** The identifier this course asks for: 'idnumber' (default), 'email' or 'username'. */
export const courseIdentifier = () => courseConfig.studentIdentifier ?? 'idnumber';

/**
 * Ids are typed by people: anything printable, trimmed, up to 64 characters; an email address or a username is
 * also lower-cased (the LMS compares them so), so the same student gets the same variants whatever they type.
 * @param {unknown} text
 * @param {'idnumber'|'email'|'username'} [identifier]
 * @returns {string|null} null: not a valid identifier
 */
export function cleanStudentId(text, identifier = 'idnumber') {
  const id = String(text ?? '').trim();
  if (id.length === 0 || /[\p{Cc}]/u.test(id)) return null;
  if (identifier === 'email')
    return id.length <= 254 && /^[^\s@]+@[^\s@]+\.[^\s@]+$/u.test(id) ? id.toLowerCase() : null;
  if (identifier === 'username') return id.length <= 100 && !/\s/u.test(id) ? id.toLowerCase() : null;
  return id.length > 64 ? null : id;
}

/** The interface strings of the panel for the course's identifier (the student number's are the exercises'). */
export const identityWords = (identifier) =>
  identifier === 'idnumber'
    ? {
        label: 'exercises.identity.id',
        intro: 'exercises.identity.intro',
        invalid: 'exercises.identity.invalid',
      }
    : {
        label: `identity.label.${identifier}`,
        intro: `identity.intro.${identifier}`,
        invalid: `identity.invalid.${identifier}`,
      };

/** What the browser may offer to fill in, and the keyboard a phone shows. */
const INPUT_ATTRIBUTES = {
  idnumber: 'autocomplete="off"',
  email: 'type="email" inputmode="email" autocomplete="email"',
  username: 'autocomplete="username" autocapitalize="none"',
};

function anonymousId() {
  const bytes = new Uint8Array(6);
  globalThis.crypto.getRandomValues(bytes);
  return `anonymous-${[...bytes].map((b) => b.toString(16).padStart(2, '0')).join('')}`;
}

/**
 * The student the page works for, creating this browser's anonymous id the first time.
 * @param {import('../state/store.js').Store} store
 * @returns {{ id: string, name: string|null, anonymous: boolean }}
 */
export function currentStudent(store) {
  const student = store.student();
  if (student.id) return { id: student.id, name: student.name, anonymous: false };
  if (!student.localId) store.proposeLocalId(anonymousId());
  return { id: store.student().localId, name: null, anonymous: true };
}

/**
 * The small identity panel: the form until the student has given an id, then who they are with a Change button.
 * @param {HTMLElement} host
 * @param {{ store: import('../state/store.js').Store, lang: 'fr'|'en', onChange: () => void }} options
 *   onChange: called after the id changed (the exercises then make the new student's variants)
 */
export function mountIdentityPanel(host, { store, lang, onChange, identifier = courseIdentifier() }) {
  const say = identityWords(identifier);
  const panel = document.createElement('section');
  panel.className = 'ex-identity';
  host.append(panel);
  let editing = false;
  let message = '';

  const render = () => {
    const student = currentStudent(store);
    if (!editing && !student.anonymous) {
      const who = student.name ? `${student.name} (${student.id})` : student.id;
      panel.innerHTML = `<p class="ex-identity-who"><span class="ex-identity-label"></span> <strong></strong>
        <button type="button" class="ex-identity-change"></button></p>`;
      panel.querySelector('.ex-identity-label').textContent = t('exercises.identity.as', lang);
      panel.querySelector('strong').textContent = who;
      const change = panel.querySelector('.ex-identity-change');
      change.textContent = t('exercises.identity.change', lang);
      change.addEventListener('click', () => {
        editing = true;
        render();
        panel.querySelector('input')?.focus();
      });
      return;
    }
    const saved = store.student();
    panel.innerHTML = `<form class="ex-identity-form" novalidate>
        <p class="ex-identity-intro"></p>
        <div class="ex-identity-fields">
          <label><span class="ex-identity-id-label"></span>
            <input name="studentId" ${INPUT_ATTRIBUTES[identifier] ?? INPUT_ATTRIBUTES.idnumber} spellcheck="false"
              value="${esc(saved.id ?? '')}"></label>
          <label><span class="ex-identity-name-label"></span>
            <input name="studentName" autocomplete="name" value="${esc(saved.name ?? '')}"></label>
          <button type="submit" class="ex-identity-save"></button>
          ${editing ? '<button type="button" class="ex-identity-cancel"></button>' : ''}
        </div>
        <p class="ex-identity-message" role="alert"></p>
      </form>`;
    panel.querySelector('.ex-identity-intro').textContent = t(
      student.anonymous ? say.intro : 'exercises.identity.changeNote',
      lang,
    );
    panel.querySelector('.ex-identity-id-label').textContent = t(say.label, lang);
    panel.querySelector('.ex-identity-name-label').textContent = t('exercises.identity.name', lang);
    panel.querySelector('.ex-identity-save').textContent = t('exercises.identity.save', lang);
    panel.querySelector('.ex-identity-message').textContent = message;
    const cancel = panel.querySelector('.ex-identity-cancel');
    if (cancel) {
      cancel.textContent = t('exercises.identity.cancel', lang);
      cancel.addEventListener('click', () => {
        editing = false;
        message = '';
        render();
      });
    }
    panel.querySelector('form').addEventListener('submit', (event) => {
      event.preventDefault();
      const form = event.currentTarget;
      const id = cleanStudentId(form.studentId.value, identifier);
      if (!id) {
        // No re-render: what the student typed stays in the boxes.
        message = t(say.invalid, lang);
        panel.querySelector('.ex-identity-message').textContent = message;
        form.studentId.setAttribute('aria-invalid', 'true');
        form.studentId.focus();
        return;
      }
      const name = form.studentName.value.trim().slice(0, 120) || null;
      const changed = id !== store.student().id;
      store.setStudent({ id, name });
      editing = false;
      message = '';
      render();
      if (changed) onChange();
    });
  };
  render();

  return {
    setLanguage(next) {
      lang = next;
      if (message) message = t(say.invalid, lang);
      render();
    },
  };
}
