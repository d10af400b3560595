import { StepGoal } from '../step-goal/step-goal.js';
import { widgetShell } from '../widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';
import './two-scenes.css';

/**
 * The frame of lesson 4's widgets that show a body beside its point in a picture of the space of rotations (the
 * ball, the globe, the projection of S³): the goal, two titled scenes side by side once there is room, the hint,
 * and under them the controls (`.angles-box`, `.prediction-box`) beside the readouts, the last of which wait in
 * `.revealed` (data-reveal) until the student has guessed. Each widget keeps its scenes' contents, its controls,
 * its readouts' words and its update.
 *
 * @param {HTMLElement} host the element the widget host gave the widget
 * @param {{ name: string, title: string, hint: string, lang: 'fr' | 'en', goal?: { fr: string, en: string } | null,
 *   scenes: { key: string, title: string, label: string, camera: number[] }[], readouts: string,
 *   revealed: string }} options `scenes`: the two scenes, left (or top) first, each with the key of its
 *   `data-scene`, the string keys of its title and of what it shows (for screen readers), and where its camera
 *   starts; `readouts`: the readout lines always shown, `revealed`: those shown once the student has guessed (HTML)
 * @returns {{ shell: ReturnType<typeof widgetShell>, views: import('../../scene/scene-view.js').SceneView[],
 *   revealed: HTMLElement, readout: (name: string) => HTMLElement, stepGoal: StepGoal | null,
 *   setLanguage: (lang: 'fr' | 'en') => void }} setLanguage: the shell's, the titles' and the goal's texts
 */
export function twoScenesShell(host, { name, title, hint, lang, goal = null, scenes, readouts, revealed }) {
  const shell = widgetShell(host, {
    name,
    title,
    hint,
    layout: `
    <div class="goal-box"></div>
    <div class="two-scenes">${scenes
      .map(
        ({ key }) => `
      <section class="two-scenes-scene" data-scene="${key}">
        <h4 class="two-scenes-title" data-label="${key}Title"></h4>
        <div class="scene-box"></div>
      </section>`,
      )
      .join('')}
    </div>
    <p class="scene-hint"></p>
    <div class="controls-readout two-scenes-controls">
      <div class="controls-column">
        <div class="angles-box"></div>
        <div class="prediction-box"></div>
      </div>
      <div class="readout-column" aria-live="polite">${readouts}
        <div class="revealed" data-reveal="hidden">${revealed}</div>
      </div>
    </div>`,
  });
  const stepGoal = goal ? new StepGoal({ lang, text: goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);
  const views = scenes.map(({ key, label, camera }) =>
    shell.addScene(shell.$(`[data-scene="${key}"] .scene-box`), (l) => t(label, l), {
      cameraPosition: camera,
    }),
  );
  return {
    shell,
    views,
    revealed: shell.$('.revealed'),
    readout: (readoutName) => shell.$(`[data-readout="${readoutName}"]`),
    stepGoal,
    setLanguage(next) {
      shell.setLanguage(next);
      for (const { key, title: sceneTitle } of scenes)
        shell.$(`[data-label="${key}Title"]`).textContent = t(sceneTitle, next);
      stepGoal?.setLanguage(next);
    },
  };
}
