import './exercises.css';
import misconceptions from '../../lessons/misconceptions.json';
import { courseId, exerciseSettings, showSolutions } from '../app/course-config.js';
import { getCore } from '../app/core.js';
import { t } from '../i18n/i18n.js';
import { currentStudent, mountIdentityPanel } from './identity.js';
import { mountExercise } from './panel.js';

/**
 * The exercises of a lesson page: each step's exercises ("step" in lesson.json) after that step's text, and one
 * identity panel before the first of them. Changing the student id remakes every panel with that student's variants.
 */

/**
 * @param {{
 *   lesson: { id: string, exercises?: object[] },
 *   steps: { step: { id: string }, section: HTMLElement }[],
 *   store: import('../state/store.js').Store,
 *   lang: 'fr'|'en'
 * }} options
 * @returns {{ ready: Promise<void>, setLanguage(lang: 'fr'|'en'): void }}
 */
export function mountLessonExercises({ lesson, steps, store, lang }) {
  // In the order the page shows them (step by step), which is also how they are numbered.
  const exercises = steps.flatMap(({ step }) => (lesson.exercises ?? []).filter((e) => e.step === step.id));
  const hosts = new Map(); // step id → its exercises' container
  for (const { step, section } of steps) {
    if (!exercises.some((e) => e.step === step.id)) continue;
    const host = document.createElement('div');
    host.className = 'step-exercises';
    // After the step's text and widgets, before its "understood" foot.
    section.insertBefore(host, section.querySelector('.step-foot'));
    hosts.set(step.id, host);
  }
  let mounted = [];
  let identity = null;

  const ready = (async () => {
    if (hosts.size === 0) return;
    let core;
    try {
      core = await getCore();
    } catch (error) {
      for (const host of hosts.values())
        host.textContent = t('exercises.broken', lang, { reason: error.message });
      return;
    }
    const first = [...hosts.values()][0];
    const identityHost = document.createElement('div');
    first.prepend(identityHost);
    const mountAll = () => {
      for (const panel of mounted) panel.destroy();
      const student = currentStudent(store);
      mounted = exercises.map((exercise, i) =>
        mountExercise(hosts.get(exercise.step), {
          exercise,
          number: i + 1,
          core,
          table: misconceptions,
          lang,
          courseId,
          // points, attempts and whether it counts: the course configuration's, over the lesson's own
          settings: { ...exerciseSettings(lesson.id, exercise), showSolutions },
          student,
          lessonId: lesson.id,
          store,
        }),
      );
    };
    identity = mountIdentityPanel(identityHost, { store, lang, onChange: mountAll });
    mountAll();
  })();

  return {
    ready,
    setLanguage(next) {
      lang = next;
      identity?.setLanguage(next);
      for (const panel of mounted) panel.setLanguage(next);
    },
  };
}
