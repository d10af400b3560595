import { FrameTurn } from './frame-turn.js';
import { EULER_ANGLE_TEX, mountEulerAngles } from '../euler-angle-input/euler-angle-input.js';
import { degToRad, radToDeg } from '../format/units.js';

/**
 * How a widget sets frame 1: by elementary turns about frame 0's axes (FrameTurn, the prop `control: "turns"`, for a
 * lesson that has not taught Euler angles yet) or by three Euler angles (`control: "euler"`). Both give the same
 * face, so the widgets that offer the choice do not branch on it.
 * @param {HTMLElement} box where the control goes
 * @param {{ core: any, lang: 'fr'|'en', letters: string, props: { control: 'turns'|'euler', axis: 'x'|'y'|'z',
 *   angleDeg: number, sequence: string, kind: 'intrinsic'|'extrinsic', angles: number[] }, saved?: { kept?: unknown },
 *   onChange: () => void }} options
 */
export function mountFrameSetting(box, { core, lang, letters, props, saved, onChange }) {
  const { sequence, kind } = props;
  if (props.control === 'turns') {
    const turn = new FrameTurn({
      core,
      lang,
      letters,
      axis: props.axis,
      angleDeg: props.angleDeg,
      kept: saved?.kept,
      onChange: () => onChange(),
    });
    box.append(turn.element);
    return {
      /** ⁰R₁, row-major */
      matrix: () => turn.matrix(),
      /** the TeX name of ⁰R₁ as the student built it */
      nameTex: () => `{}^{0}R_{1} = ${turn.tex()}`,
      /** what is saved */
      state: () => turn.state(),
      /** sets ⁰R₁ (kept as R′ by the turns) and calls back */
      setMatrix: (m) => turn.setMatrix(m),
      /** a sideways drag turns about the chosen axis, half a degree a pixel */
      drag: (dx) => turn.nudge(dx * 0.5),
      setLanguage: (next) => turn.setLanguage(next),
    };
  }
  let angles = props.angles;
  const euler = mountEulerAngles(box, { sequence, kind, angles, lang }, (next) => {
    angles = next;
    onChange();
  });
  return {
    matrix: () => core.matrixFromEuler(sequence, kind, angles.map(degToRad)),
    nameTex: () => `{}^{0}R_{1} = R_{${sequence}}(${EULER_ANGLE_TEX})`,
    state: () => ({ angles: [...angles] }),
    // three Euler angles read back by the core from the matrix
    setMatrix: (m) => euler.set(core.eulerFromMatrix(sequence, kind, m).angles.map(radToDeg)),
    drag: (dx, dy) => euler.dragBy(dx, dy),
    setLanguage: (next) => euler.setLanguage(next),
  };
}
