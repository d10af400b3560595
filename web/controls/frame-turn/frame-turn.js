import { AngleInput } from '../angle-input/angle-input.js';
import { degToRad } from '../format/units.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './frame-turn.css';

const AXES = ['x', 'y', 'z'];
const ELEMENTARY = { x: 'rotationX', y: 'rotationY', z: 'rotationZ' };
export const IDENTITY = Object.freeze([1, 0, 0, 0, 1, 0, 0, 0, 1]);

/**
 * Frame 1 turned by elementary rotations about frame 0's axes, the way lesson 1 turns it before Euler angles are
 * taught: an axis (a choice), an angle θ (a slider and field, or `nudge` from a drag), and the orientation kept from
 * earlier turns, R′. Choosing another axis keeps the orientation reached and starts a new turn at 0°, so
 * ⁰R₁ = R_axis(θ) R′ (core.matMul: a turn about a fixed axis of frame 0 multiplies on the left).
 * The control owns the matrix; the widget reads `matrix()` in its `onChange` and saves `state()`.
 */
export class FrameTurn {
  /**
   * @param {{ core: any, lang: 'fr'|'en', letters: string, axis: 'x'|'y'|'z', angleDeg: number, kept?: unknown,
   *   onChange: () => void }} options kept: a saved R′, used only if the core finds it a rotation
   */
  constructor({ core, lang, letters, axis, angleDeg, kept, onChange }) {
    this.core = core;
    this.lang = lang;
    this.names0 = [...letters].map((letter) => `${letter}₀`);
    this.axis = axis;
    this.angleDeg = angleDeg;
    this.kept = validRotation(core, kept) ?? [...IDENTITY];
    this.onChange = onChange;
    this.element = document.createElement('div');
    this.element.className = 'frame-turn';
    this.element.innerHTML = `<label class="turn-axis"><span></span><select></select></label>
      <div class="angle-slot"></div>
      <p class="turn-note" data-readout="chain"></p>
      <button type="button" class="turn-reset"></button>`;
    this.select = this.element.querySelector('select');
    this.select.innerHTML = AXES.map((a) => `<option value="${a}"></option>`).join('');
    this.select.value = axis;
    this.angleInput = new AngleInput({
      labelHtml: renderTex('\\theta'),
      labelText: 'θ',
      spoken: (l) => t('turn.angleSpoken', l),
      lang,
      value: angleDeg,
      name: 'turn',
      onChange: (degrees) => {
        this.angleDeg = degrees;
        this.changed();
      },
    });
    this.element.querySelector('.angle-slot').append(this.angleInput.element);
    this.select.addEventListener('change', () => {
      this.kept = this.matrix();
      this.axis = this.select.value;
      this.showAngle(0);
      this.changed();
    });
    this.element.querySelector('.turn-reset').addEventListener('click', () => this.setMatrix(IDENTITY));
    this.setLanguage(lang);
  }

  /** @returns {number[]} ⁰R₁ = R_axis(θ) R′ from the core */
  matrix() {
    return this.core.matMul(this.core[ELEMENTARY[this.axis]](degToRad(this.angleDeg)), this.kept);
  }

  /** @returns {boolean} whether earlier turns are kept (R′ is not the identity) */
  keepsSomething() {
    return this.core.geodesicAngleMatrices(this.kept, IDENTITY) > 1e-12;
  }

  /** ⁰R₁ as the caption writes it: R_z(θ), or R_z(θ) R′ after a change of axis */
  tex() {
    return `R_{${this.axis}}(\\theta)${this.keepsSomething() ? "\\,R'" : ''}`;
  }

  /** @returns {{ axis: string, angleDeg: number, kept: number[] }} what a widget saves */
  state() {
    return { axis: this.axis, angleDeg: this.angleDeg, kept: [...this.kept] };
  }

  /** Starts from the rotation `m` (kept), the current turn at 0°, e.g. a preset frame. @param {number[]} m */
  setMatrix(m) {
    this.kept = [...m];
    this.showAngle(0);
    this.changed();
  }

  /** Turns θ by `degrees` (a sideways drag of the body), wrapped into [−180°, 180°) to a tenth. */
  nudge(degrees) {
    this.showAngle(wrap(this.angleDeg + degrees));
    this.changed();
  }

  showAngle(degrees) {
    this.angleDeg = degrees;
    this.angleInput.show(degrees);
  }

  changed() {
    this.element.querySelector('.turn-note').textContent = t(
      this.keepsSomething() ? 'turn.kept' : 'turn.chain',
      this.lang,
    );
    this.onChange();
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.lang = lang;
    this.element.querySelector('.turn-axis span').textContent = t('turn.about', lang);
    [...this.select.options].forEach((option, i) => (option.textContent = this.names0[i]));
    this.element.querySelector('.turn-reset').textContent = t('turn.reset', lang);
    this.element.querySelector('.turn-note').textContent = t(
      this.keepsSomething() ? 'turn.kept' : 'turn.chain',
      lang,
    );
    this.angleInput.setLanguage(lang);
  }
}

/** A saved R′ if it is 9 finite numbers that the core finds a rotation, else null. */
function validRotation(core, value) {
  if (!Array.isArray(value) || value.length !== 9 || !value.every(Number.isFinite)) return null;
  return core.rotationDefect(value).isRotation ? [...value] : null;
}

/** degrees wrapped into [−180°, 180°), to a tenth (a drag keeps turning past a half turn) */
const wrap = (degrees) => Math.round((((((degrees + 180) % 360) + 360) % 360) - 180) * 10) / 10;
