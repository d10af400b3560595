import { AngleInput } from '../angle-input/angle-input.js';
import { makeAxisInput } from '../axis-input/axis-input.js';

/**
 * The axis and angle of one rotation, typed by the student: the course's angle field (AngleInput, degrees) in
 * `angleSlot` and the axis' three coordinates (makeAxisInput: the zero vector refused) in `axisSlot`, the widget's
 * own places in its layout, with one language switch. Each field tells its own change (`onAngle`, `onAxis`; the axis
 * as typed: the core normalizes it) and keeps no copy of the other's, so a widget may also set the angle itself
 * (`angleInput.show`). A widget whose angle comes from elsewhere gives no `angle` and gets the axis field alone.
 * @param {{ lang: 'fr'|'en', axis: number[], axisSlot: HTMLElement, onAxis: (axis: number[]) => void,
 *   angleSlot?: HTMLElement, angle?: Omit<ConstructorParameters<typeof AngleInput>[0], 'lang' | 'onChange'>,
 *   onAngle?: (degrees: number) => void }} options `angle`: the angle field's options (its label, spoken name,
 *   value, range, step, digits, name)
 * @returns {{ angleInput: AngleInput | null, axisInput: ReturnType<typeof makeAxisInput>,
 *   setLanguage: (lang: 'fr'|'en') => void }}
 */
export function mountAxisAngle({ lang, axis, axisSlot, onAxis, angleSlot, angle, onAngle }) {
  const angleInput = angle ? new AngleInput({ ...angle, lang, onChange: onAngle }) : null;
  if (angleInput) angleSlot.append(angleInput.element);
  const axisInput = makeAxisInput({ lang, value: axis, onChange: onAxis });
  axisSlot.append(axisInput.element);
  return {
    angleInput,
    axisInput,
    setLanguage(next) {
      angleInput?.setLanguage(next);
      axisInput.setLanguage(next);
    },
  };
}
