import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeArrow, pointArrow } from '../../scene/arrow.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { formatNumber } from '../../controls/format/format.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { renderTex } from '../../content/tex.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { EULER_SEQUENCES } from '../../core/euler-sequences.js';
import { t } from '../../i18n/i18n.js';
import { DURATION, SAMPLES, lockPath } from './lock-path.js';
import './lock-pass.css';

/** the colours of φ, θ, ψ in both plots */
const COLORS = ['#1f6fd1', '#5d8f3a', '#c2410c'];
const NAMES = ['φ', 'θ', 'ψ'];
const ACCENT = 0xe08a1e;
/** the plots' drawing box (SVG user units) and margins */
const W = 600;
const H = 170;
const LEFT = 58;
const RIGHT = 10;
const TOP = 10;
const BOTTOM = 24;

/**
 * Gimbal lock lived through: a body turns at a constant angular speed ω about a fixed axis, on a path whose middle
 * angle comes within d of its lock value (lock-path.js builds it with the core); the three intrinsic angles the core
 * reads back (core.eulerFromMatrix), unwrapped, and their rates by finite differences are plotted against time. Near
 * the lock φ and ψ swing by about half a turn while the body moves on steadily: their peak rate grows like ω / sin d.
 * The student first guesses what φ and ψ do; the plots stay hidden until then.
 *
 * Props and their defaults: props.js. Saved: { sequence, closestDeg, time }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let { sequence, closestDeg } = props;
  const speed = degToRad(props.speedDeg);
  let index = Number.isInteger(saved?.time) && saved.time >= 0 && saved.time < SAMPLES ? saved.time : 0;
  let language = lang;
  let path = null;
  let frame = 0;
  let last = 0;

  const shell = widgetShell(host, {
    name: 'lock-pass',
    title: 'lockPass.title',
    hint: 'lockPass.hint',
    sceneLabel: 'lockPass.scene',
    camera: [3.2, 2.3, 1.8],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="lock-controls">
      <label class="sequence-choice"><span data-label="sequence"></span>
        <select data-choice="sequence">${EULER_SEQUENCES.map((s) => `<option value="${s}">${s}</option>`).join('')}</select></label>
      <div class="closest-slot"></div>
      <div class="lock-time">
        <button type="button" data-action="play" aria-pressed="false"></button>
        <label><span data-label="time"></span> <input type="range" data-input="time" min="0" max="${SAMPLES - 1}" step="1"></label>
      </div>
    </div>
    <p class="readout-line" data-readout="now" aria-live="polite"></p>
    <div class="prediction-box"></div>
    <div class="lock-plots" data-reveal="hidden">
      <figure><figcaption data-label="anglesPlot"></figcaption>
        <svg class="lock-plot" data-plot="angles" viewBox="0 0 ${W} ${H}" role="img"></svg></figure>
      <figure><figcaption data-label="ratesPlot"></figcaption>
        <svg class="lock-plot" data-plot="rates" viewBox="0 0 ${W} ${H}" role="img"></svg></figure>
      <p class="readout-line" data-readout="peak"></p>
      <p class="readout-line" data-readout="verdict"></p>
    </div>`,
  });
  const plots = shell.$('.lock-plots');
  const select = shell.$('[data-choice="sequence"]');
  const timeInput = shell.$('[data-input="time"]');
  const playButton = shell.$('[data-action="play"]');
  const readout = (name) => shell.$(`[data-readout="${name}"]`);

  const { view } = shell;
  const body = makeAsymmetricBody();
  const axisArrow = makeArrow([1, 0, 0], { length: 1.6, color: ACCENT });
  view.scene.add(makeFrameAxes({ labelHeight: 0.24 }), body, axisArrow);

  const prediction = new Prediction({
    lang,
    name: 'outer-angles',
    question: 'lockPass.question',
    choices: [
      { value: 'smooth', label: 'lockPass.smooth' },
      { value: 'fast', label: 'lockPass.fast' },
      { value: 'stop', label: 'lockPass.stop' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);

  const closestInput = new AngleInput({
    labelHtml: renderTex('d'),
    labelText: 'd',
    spoken: (l) => t('lockPass.closest', l),
    lang,
    value: closestDeg,
    min: 0,
    max: 45,
    step: 0.5,
    name: 'closest',
    onChange: (degrees) => {
      closestDeg = degrees;
      rebuild();
    },
  });
  shell.$('.closest-slot').append(closestInput.element);

  select.value = sequence;
  select.addEventListener('change', () => {
    sequence = select.value;
    rebuild();
  });
  timeInput.value = String(index);
  timeInput.addEventListener('input', () => {
    index = Number(timeInput.value);
    stop();
    draw();
  });
  playButton.addEventListener('click', () => (frame ? stop() : play()));

  function play() {
    if (index >= SAMPLES - 1) index = 0;
    last = performance.now();
    playButton.setAttribute('aria-pressed', 'true');
    playButton.textContent = t('lockPass.pause', language);
    const tick = (now) => {
      const steps = Math.floor((now - last) / 1000 / path.dt);
      if (steps > 0) {
        last += steps * path.dt * 1000;
        index = Math.min(SAMPLES - 1, index + steps);
        draw();
      }
      frame = index < SAMPLES - 1 ? requestAnimationFrame(tick) : (stop(), 0);
    };
    frame = requestAnimationFrame(tick);
  }

  function stop() {
    if (frame) cancelAnimationFrame(frame);
    frame = 0;
    playButton.setAttribute('aria-pressed', 'false');
    playButton.textContent = t('lockPass.play', language);
  }
  shell.onDestroy(stop);

  /** A new path for the sequence and closest approach; the plots drawn once. */
  function rebuild() {
    path = lockPath(core, sequence, degToRad(closestDeg), speed);
    pointArrow(axisArrow, path.axis);
    plot(shell.$('[data-plot="angles"]'), path.angles);
    plot(shell.$('[data-plot="rates"]'), path.rates);
    update();
  }

  /** The curves of one plot (degrees, or degrees per second) against time, with their scale and a cursor. */
  function plot(svg, series) {
    const values = series.map((s) => s.map(radToDeg));
    let low = Math.min(...values.flat());
    let high = Math.max(...values.flat());
    if (high - low < 1) [low, high] = [low - 1, high + 1];
    const x = (k) => LEFT + ((W - LEFT - RIGHT) * k) / (SAMPLES - 1);
    const y = (v) => TOP + ((H - TOP - BOTTOM) * (high - v)) / (high - low);
    const label = (v) => formatNumber(v, language, Math.abs(v) < 10 ? 1 : 0);
    const zero =
      low < 0 && high > 0
        ? `<line class="grid" x1="${LEFT}" x2="${W - RIGHT}" y1="${y(0)}" y2="${y(0)}"/>`
        : '';
    svg.innerHTML = `
      <line class="grid" x1="${LEFT}" x2="${LEFT}" y1="${TOP}" y2="${H - BOTTOM}"/>
      <line class="grid" x1="${LEFT}" x2="${W - RIGHT}" y1="${H - BOTTOM}" y2="${H - BOTTOM}"/>${zero}
      <text x="${LEFT - 6}" y="${y(high) + 10}" text-anchor="end">${label(high)}</text>
      <text x="${LEFT - 6}" y="${y(low)}" text-anchor="end">${label(low)}</text>
      <text x="${LEFT}" y="${H - 6}">0 s</text>
      <text x="${W - RIGHT}" y="${H - 6}" text-anchor="end">${DURATION} s</text>
      ${values
        .map((s, i) => {
          const points = s.map((v, k) => `${x(k).toFixed(1)},${y(v).toFixed(1)}`).join(' ');
          return `<polyline data-series="${i}" stroke="${COLORS[i]}" points="${points}"/>
            <text x="${LEFT + 8 + 28 * i}" y="${TOP + 14}" fill="${COLORS[i]}" style="fill:${COLORS[i]}">${NAMES[i]}</text>`;
        })
        .join('')}
      <line class="cursor" y1="${TOP}" y2="${H - BOTTOM}"/>`;
    svg.dataset.low = String(low);
    svg.dataset.high = String(high);
  }

  /** The body, the cursor and the readouts at the current time. */
  function draw() {
    setObjectRotation(body, path.matrices[index]);
    timeInput.value = String(index);
    // the slider moves by samples; a screen reader says the time they stand for, in seconds (its name says the unit)
    timeInput.setAttribute('aria-valuetext', formatNumber(path.times[index], language, 2));
    const x = LEFT + ((W - LEFT - RIGHT) * index) / (SAMPLES - 1);
    for (const line of shell.$$('.lock-plot .cursor')) {
      line.setAttribute('x1', String(x));
      line.setAttribute('x2', String(x));
    }
    const angle = (a) => `${formatNumber(radToDeg(a), language, 1)}°`;
    const [phi, theta, psi] = path.angles.map((s) => s[index]);
    const now = readout('now');
    now.dataset.values = JSON.stringify([phi, theta, psi]);
    now.dataset.time = String(path.times[index]);
    now.textContent = t('lockPass.now', language, {
      time: formatNumber(path.times[index], language, 2),
      phi: angle(phi),
      theta: angle(theta),
      psi: angle(psi),
      distance: angle(path.distance[index]),
    });
    view.requestRender();
    save({ sequence, closestDeg, time: index });
  }

  function update() {
    const shown = prediction.revealed;
    plots.dataset.reveal = shown ? 'shown' : 'hidden';
    const peakDeg = radToDeg(path.peak);
    const speedDeg = radToDeg(speed);
    const peak = readout('peak');
    peak.dataset.peak = String(peakDeg);
    const predicted = closestDeg > 0 ? speedDeg / Math.sin(degToRad(closestDeg)) : Infinity;
    const through = closestDeg === 0;
    peak.textContent = through
      ? t('lockPass.through', language, { peak: `${formatNumber(peakDeg, language, 0)}°` })
      : t('lockPass.peak', language, {
          peak: `${formatNumber(peakDeg, language, 0)}°`,
          speed: `${formatNumber(speedDeg, language, 0)}°`,
          ratio: formatNumber(peakDeg / speedDeg, language, 1),
          predicted: `${formatNumber(predicted, language, 0)}°`,
        });
    readout('verdict').textContent = t('lockPass.right', language);
    // the core's numbers decide: φ and ψ outrun the body many times over near the lock
    if (shown) prediction.judge((prediction.committed === 'fast') === peakDeg > 3 * speedDeg);
    draw();
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    const labels = {
      sequence: 'lockPass.sequence',
      time: 'lockPass.time',
      anglesPlot: 'lockPass.anglesPlot',
      ratesPlot: 'lockPass.ratesPlot',
    };
    for (const [key, words] of Object.entries(labels))
      shell.$(`[data-label="${key}"]`).textContent = t(words, next);
    shell.$('[data-plot="angles"]').setAttribute('aria-label', t('lockPass.anglesPlot', next));
    shell.$('[data-plot="rates"]').setAttribute('aria-label', t('lockPass.ratesPlot', next));
    timeInput.setAttribute('aria-label', t('lockPass.timeSpoken', next));
    playButton.textContent = t(frame ? 'lockPass.pause' : 'lockPass.play', next);
    prediction.setLanguage(next);
    closestInput.setLanguage(next);
    rebuild();
  }

  setLanguage(language);
  if (!props.predict) {
    // no question asked: the plots are shown at once
    prediction.element.hidden = true;
    prediction.commit('fast');
  }
  return { setLanguage, destroy: shell.destroy };
}
