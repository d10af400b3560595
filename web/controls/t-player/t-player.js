import { formatNumber } from '../format/format.js';
import { t as tr } from '../../i18n/i18n.js';

/** With reduced motion the run moves in this many jumps instead of sliding. */
const JUMPS = 8;
const reducedMotion = () => window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;

/**
 * The progress t of an interpolation, 0 to 1, on a slider (hundredths) with a play/pause button beside it: the
 * button runs t from where it is (from 0 when it is at the end) to 1 in `durationMs` for the whole way, by
 * requestAnimationFrame, in a few jumps when the reader asks for reduced motion; the slider stops the run. The
 * widget keeps t and is told each change (`onChange`), then shows it back with `show`. Both elements are the
 * widget's own, in its layout.
 */
export class TPlayer {
  /**
   * @param {{ input: HTMLInputElement, button: HTMLButtonElement, durationMs: number, current: () => number,
   *   onChange: (t: number) => void, words: { play: string, pause: string, spoken: string } }} options
   *   `words`: the string keys of the button's two states and of the slider's spoken name
   */
  constructor({ input, button, durationMs, current, onChange, words }) {
    this.input = input;
    this.button = button;
    this.durationMs = durationMs;
    this.current = current;
    this.onChange = onChange;
    this.words = words;
    this.lang = 'fr';
    this.frame = 0;
    input.addEventListener('input', () => {
      this.stop();
      onChange(Number(input.value) / 100);
    });
    button.addEventListener('click', () => (this.frame ? this.stop() : this.play()));
  }

  /** whether t is running */
  get playing() {
    return this.frame !== 0;
  }

  play() {
    const along = this.current();
    const from = along >= 1 ? 0 : along;
    const start = performance.now();
    const ms = this.durationMs * (1 - from);
    const jumps = reducedMotion() ? JUMPS : 0;
    const tick = (now) => {
      let f = Math.min(1, (now - start) / ms);
      if (jumps) f = Math.min(1, Math.ceil(f * jumps) / jumps);
      this.onChange(Math.round((from + (1 - from) * f) * 100) / 100);
      this.frame = f < 1 ? requestAnimationFrame(tick) : (this.stop(), 0);
    };
    this.frame = requestAnimationFrame(tick);
    this.button.setAttribute('aria-pressed', 'true');
    this.button.textContent = tr(this.words.pause, this.lang);
  }

  stop() {
    if (this.frame) cancelAnimationFrame(this.frame);
    this.frame = 0;
    this.button.setAttribute('aria-pressed', 'false');
    this.button.textContent = tr(this.words.play, this.lang);
  }

  /** The slider at `along`, read out in `lang`. @param {number} along @param {'fr'|'en'} lang */
  show(along, lang) {
    this.input.value = String(Math.round(along * 100));
    this.input.setAttribute('aria-valuetext', formatNumber(along, lang, 2));
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.lang = lang;
    this.button.textContent = tr(this.frame ? this.words.pause : this.words.play, lang);
    this.input.setAttribute('aria-label', tr(this.words.spoken, lang));
  }
}
