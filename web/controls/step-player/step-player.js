import { t } from '../../i18n/i18n.js';
import './step-player.css';

/**
 * Step-by-step playback of a sequence of `steps` motions: back to the start, one step back, one step on, and
 * play/pause. The progress is a number in [0, steps] (2.5 = halfway through the third step); the owner draws it.
 * Animation frames are requested only while moving, so an idle widget draws nothing. Every control is a native
 * button (keyboard-operable); the status line is announced politely. A reader who asks for less motion
 * (prefers-reduced-motion: reduce) sees whole steps instead: a step at once, then one per stepMs while playing.
 */

/** @returns {boolean} whether the reader's system asks for less motion */
const reducedMotion = () => window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
export class StepPlayer {
  /**
   * @param {{ steps: number, lang: 'fr'|'en', onProgress: (progress: number) => void, stepMs?: number,
   *   progress?: number }} options stepMs: how long one step takes to play
   */
  constructor({ steps, lang, onProgress, stepMs = 900, progress = 0 }) {
    this.steps = steps;
    this.lang = lang;
    this.onProgress = onProgress;
    this.stepMs = stepMs;
    this.progress = progress;
    this.target = progress;
    this.frame = 0;
    this.last = 0;
    this.element = document.createElement('div');
    this.element.className = 'step-player';
    this.element.innerHTML = `
      <div class="step-buttons" role="group">
        <button type="button" data-action="start"></button>
        <button type="button" data-action="back"></button>
        <button type="button" data-action="forward"></button>
        <button type="button" data-action="play" aria-pressed="false"></button>
      </div>
      <p class="step-status" aria-live="polite"></p>`;
    this.buttons = Object.fromEntries(
      [...this.element.querySelectorAll('button')].map((b) => [b.dataset.action, b]),
    );
    this.status = this.element.querySelector('.step-status');
    this.buttons.start.addEventListener('click', () => this.jump(0));
    this.buttons.back.addEventListener('click', () => this.moveTo(Math.ceil(this.progress - 1e-9) - 1));
    this.buttons.forward.addEventListener('click', () => this.moveTo(Math.floor(this.progress + 1e-9) + 1));
    this.buttons.play.addEventListener('click', () => (this.playing ? this.pause() : this.play()));
    this.setLanguage(lang);
  }

  get playing() {
    return this.frame !== 0;
  }

  /** Plays to the end (from the start if already there). */
  play() {
    if (this.progress >= this.steps - 1e-9) this.jump(0);
    this.animateTo(this.steps);
  }

  /** Stops where it is (possibly in the middle of a step). */
  pause() {
    cancelAnimationFrame(this.frame);
    this.frame = 0;
    this.target = this.progress;
    this.refresh();
  }

  /** Animates to the step boundary `step`, clamped to [0, steps]. */
  moveTo(step) {
    this.animateTo(Math.max(0, Math.min(this.steps, step)));
  }

  /** Goes to `progress` at once. */
  jump(progress) {
    this.pause();
    this.progress = progress;
    this.target = progress;
    this.onProgress(progress);
    this.refresh();
  }

  animateTo(target) {
    this.target = target;
    if (this.frame) return;
    this.last = performance.now();
    const still = reducedMotion();
    let shown = -Infinity; // when the last whole step was shown (reduced motion)
    const tick = (now) => {
      if (still) return this.stepOn(now, shown, (at) => (shown = at), tick);
      // a frame's timestamp can precede the performance.now() read when the motion started: never step backwards
      const elapsed = Math.max(0, now - this.last);
      this.last = Math.max(this.last, now);
      const direction = Math.sign(this.target - this.progress);
      const next = this.progress + (elapsed / this.stepMs) * direction;
      const arrived = direction === 0 || (direction > 0 ? next >= this.target : next <= this.target);
      this.progress = arrived ? this.target : next;
      this.onProgress(this.progress);
      this.frame = arrived ? 0 : requestAnimationFrame(tick);
      this.refresh();
    };
    this.frame = requestAnimationFrame(tick);
    this.refresh();
  }

  /** Reduced motion: the next whole step towards the target, once a step's time has passed since the last. */
  stepOn(now, shown, setShown, tick) {
    const direction = Math.sign(this.target - this.progress);
    if (direction !== 0 && now - shown >= this.stepMs) {
      const boundary =
        direction > 0 ? Math.floor(this.progress + 1e-9) + 1 : Math.ceil(this.progress - 1e-9) - 1;
      this.progress = direction > 0 ? Math.min(boundary, this.target) : Math.max(boundary, this.target);
      setShown(now);
      this.onProgress(this.progress);
    }
    const arrived = Math.abs(this.target - this.progress) < 1e-9;
    this.frame = arrived ? 0 : requestAnimationFrame(tick);
    this.refresh();
  }

  refresh() {
    const done = Math.floor(this.progress + 1e-9);
    const moving = this.playing;
    // A whole step reads as such only once it is reached: rounded, 1.9996 would read "2" while the owner still
    // draws the last frame before it (a test waiting for "2" then read that frame).
    this.element.dataset.progress = Number.isInteger(this.progress)
      ? String(this.progress)
      : this.progress.toFixed(4);
    this.element.dataset.playing = String(moving);
    this.buttons.play.setAttribute('aria-pressed', String(moving));
    this.buttons.play.textContent = `${moving ? '❚❚' : '▶'} ${t(moving ? 'stepPlayer.pause' : 'stepPlayer.play', this.lang)}`;
    this.buttons.start.disabled = this.progress <= 1e-9 && !moving;
    this.buttons.back.disabled = this.progress <= 1e-9;
    this.buttons.forward.disabled = this.progress >= this.steps - 1e-9;
    this.status.textContent =
      Math.abs(this.progress - done) < 1e-9
        ? t('stepPlayer.stepsDone', this.lang, { done, total: this.steps })
        : t('stepPlayer.stepMoving', this.lang, { n: done + 1, total: this.steps });
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.lang = lang;
    this.element.querySelector('.step-buttons').setAttribute('aria-label', t('stepPlayer.playback', lang));
    this.buttons.start.textContent = `↺ ${t('stepPlayer.toStart', lang)}`;
    this.buttons.back.textContent = `◀ ${t('stepPlayer.stepBack', lang)}`;
    this.buttons.forward.textContent = `${t('stepPlayer.stepForward', lang)} ▶`;
    this.refresh();
  }

  destroy() {
    cancelAnimationFrame(this.frame);
    this.frame = 0;
  }
}
