import { t } from '../../i18n/i18n.js';
import './step-goal.css';

/**
 * A step's goal in one sentence, with a visible "done" once the student has reached it. The sentence is lesson data
 * ({ fr, en } from lesson.json); the widget that carries the goal decides when it is reached (for the quick check:
 * the question answered) and keeps that in its saved state, so the "done" comes back on the next visit.
 */
export class StepGoal {
  /** @param {{ lang: 'fr'|'en', text: { fr: string, en: string } }} options */
  constructor({ lang, text }) {
    this.text = text;
    this.done = false;
    this.element = document.createElement('p');
    this.element.className = 'step-goal';
    this.element.innerHTML = `<span class="step-goal-label"></span> <span class="step-goal-text"></span>
      <span class="step-goal-status" aria-live="polite"></span>`;
    this.setLanguage(lang);
  }

  /** @param {boolean} done */
  setDone(done) {
    this.done = done;
    this.render();
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.lang = lang;
    this.element.querySelector('.step-goal-label').textContent = t('goal.label', lang);
    this.element.querySelector('.step-goal-text').textContent = this.text[lang];
    this.render();
  }

  render() {
    this.element.dataset.done = String(this.done);
    this.element.querySelector('.step-goal-status').textContent = t(
      this.done ? 'goal.done' : 'goal.todo',
      this.lang,
    );
  }
}
