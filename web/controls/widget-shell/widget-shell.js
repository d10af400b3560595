import { SceneView } from '../../scene/scene-view.js';
import { t } from '../../i18n/i18n.js';
import './widget-shell.css';

/**
 * The frame every widget is built in, written once: the host element's class (`widget-<name>`), the title, the
 * widget's own layout, the 3-D scene in its `.scene-box` with a label for screen readers, the hint under it, the
 * language switch of those texts, and `destroy`, which gives back every scene's WebGL context.
 *
 * A widget passes its layout (HTML without the title; with a `.scene-box` and a `.scene-hint` where it wants them)
 * and string keys; it keeps only what is its own: its controls, its readouts, its update.
 *
 * @param {HTMLElement} host the element the widget host gave the widget
 * @param {{ name: string, layout: string, title: string, hint?: string | null, sceneLabel?: string,
 *   camera?: number[] }} options title, hint, sceneLabel: keys of the widget's strings (sceneLabel says what the scene
 *   shows; without it the widget builds its scenes itself with addScene); hint null for none
 */
export function widgetShell(host, { name, layout, title, hint = 'scene.hint', sceneLabel, camera }) {
  host.classList.add(`widget-${name}`);
  host.innerHTML = `<h3 class="widget-title"></h3>${layout}`;
  const $ = (selector) => host.querySelector(selector);
  /** @type {{ view: SceneView, label: () => string }[]} */
  const scenes = [];
  const cleanups = [];
  const shell = {
    $,
    /** @param {string} selector */
    $$: (selector) => [...host.querySelectorAll(selector)],
    /**
     * A scene in `box` whose label follows the language.
     * @param {HTMLElement} box @param {(lang: 'fr'|'en') => string} label what it shows
     * @param {{ cameraPosition?: number[] }} [options]
     */
    addScene(box, label, options = {}) {
      const view = new SceneView(box, { label: '', ...options });
      scenes.push({ view, label });
      return view;
    },
    /** Something else to undo on destroy (an animation, a listener). @param {() => void} cleanup */
    onDestroy(cleanup) {
      cleanups.push(cleanup);
    },
    /** The shell's texts in `lang`: title, hint, scene labels. @param {'fr'|'en'} lang */
    setLanguage(lang) {
      $('.widget-title').textContent = t(title, lang);
      const hintElement = $('.scene-hint');
      if (hintElement && hint) hintElement.textContent = t(hint, lang);
      for (const { view, label } of scenes) view.setLabel(t('scene.label', lang, { what: label(lang) }));
    },
    destroy() {
      for (const cleanup of cleanups) cleanup();
      for (const { view } of scenes) view.dispose();
    },
    /** @type {SceneView | null} the scene of the `.scene-box`, when sceneLabel names what it shows */
    view: null,
  };
  if (sceneLabel) {
    const options = camera ? { cameraPosition: camera } : {};
    shell.view = shell.addScene($('.scene-box'), (lang) => t(sceneLabel, lang), options);
  }
  return shell;
}
