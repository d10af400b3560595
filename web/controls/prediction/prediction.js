import { t } from '../../i18n/i18n.js';
import './prediction.css';

/**
 * "Guess first, then see": a question with a few answers as buttons. Until the student picks one, the widget keeps
 * the result hidden (`revealed` false); the pick is final for this question, shown with a verdict once the widget
 * says whether it was right, and "guess again" starts a new question (the widget hides its result again).
 * The words are keys of the widget's strings, or functions of the language for words built from values.
 */
export class Prediction {
  /**
   * @param {{ lang: 'fr'|'en', question: string | ((lang: 'fr'|'en') => string),
   *   choices: { value: string, label: string | ((lang: 'fr'|'en') => string) }[],
   *   onCommit: (value: string) => void, onReset?: () => void, name?: string }} options
   */
  constructor({ lang, question, choices, onCommit, onReset = () => {}, name = 'prediction' }) {
    this.lang = lang;
    this.question = question;
    this.choices = choices;
    this.onCommit = onCommit;
    this.onReset = onReset;
    /** @type {string | null} the answer picked, null while the student has not guessed */
    this.committed = null;
    /** @type {boolean | null} whether the guess was right, once the widget has judged it */
    this.correct = null;
    this.element = document.createElement('fieldset');
    this.element.className = 'prediction';
    this.element.dataset.prediction = name;
    this.element.innerHTML = `<legend class="prediction-question"></legend>
      <div class="prediction-choices"></div>
      <p class="prediction-verdict" aria-live="polite"></p>
      <button type="button" class="prediction-again"></button>`;
    this.legend = this.element.querySelector('legend');
    this.verdict = this.element.querySelector('.prediction-verdict');
    this.again = this.element.querySelector('.prediction-again');
    this.buttons = choices.map(({ value }) => {
      const button = document.createElement('button');
      button.type = 'button';
      button.className = 'prediction-choice';
      button.dataset.value = value;
      button.addEventListener('click', () => this.commit(value));
      return button;
    });
    this.element.querySelector('.prediction-choices').append(...this.buttons);
    this.again.addEventListener('click', () => this.reset());
    this.setLanguage(lang);
    this.render();
  }

  /** @returns {boolean} whether the result may be shown */
  get revealed() {
    return this.committed !== null;
  }

  /** @param {string} value */
  commit(value) {
    if (this.committed !== null) return;
    this.committed = value;
    this.correct = null;
    this.render();
    this.onCommit(value);
  }

  /**
   * The widget's verdict on the committed guess, for the situation it was made in: the first verdict after a commit
   * stays (the student may go on exploring; a new question needs "predict again").
   * @param {boolean} correct
   */
  judge(correct) {
    if (this.committed === null || this.correct !== null) return;
    this.correct = correct;
    this.render();
  }

  reset() {
    this.committed = null;
    this.correct = null;
    this.render();
    this.onReset();
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.lang = lang;
    const words = (w) => (typeof w === 'function' ? w(lang) : t(w, lang));
    this.legend.textContent = words(this.question);
    this.buttons.forEach((button, i) => (button.textContent = words(this.choices[i].label)));
    this.again.textContent = t('prediction.again', lang);
    this.render();
  }

  render() {
    const { committed, correct, lang } = this;
    this.element.dataset.state = committed === null ? 'open' : 'committed';
    if (correct !== null) this.element.dataset.correct = String(correct);
    else delete this.element.dataset.correct;
    for (const button of this.buttons) {
      button.disabled = committed !== null;
      button.setAttribute('aria-pressed', String(button.dataset.value === committed));
    }
    this.again.hidden = committed === null;
    if (committed === null) this.verdict.textContent = t('prediction.ask', lang);
    else if (correct === null) this.verdict.textContent = t('prediction.committed', lang);
    else this.verdict.textContent = t(correct ? 'prediction.right' : 'prediction.wrong', lang);
  }
}
