import { Group, Plane, Vector3 } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeDashedLine, makePoint, makeProjections, makeSegment } from '../../scene/point-marker.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { makeVectorInputs, snapCoordinate } from '../../controls/coordinate-input/coordinate-input.js';
import { formatCombination, formatVector } from '../../controls/format/format-vector.js';
import { formatNumber } from '../../controls/format/format.js';
import { renderTex } from '../../content/tex.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';

const AXES = ['x', 'y', 'z'];
const RANGE = 2;
const horizontal = new Plane(new Vector3(0, 0, 1), 0);
const scratchHit = new Vector3();

/**
 * A point and its coordinates in the frame x, y, z: v = v1 x + v2 y + v3 z. The student moves the point with three
 * coordinate controls or by dragging it (in its horizontal plane; Shift+drag moves it up and down). The point's
 * position is A v and its coordinates are read back as dot products with the axes, Aᵀ p, both by the core (A: the
 * matrix whose columns are the axes); the scene draws each projection: the segment v_i e_i along axis i, in its
 * colour, and the dashed line from the point to it.
 *
 * Props and their defaults: props.js. Saved: { point: [v1, v2, v3] }.
 */
export function mount(host, { core, props, lang, save }) {
  let v = props.point;
  let language = lang;
  const axes = core.matrixFromFrameAxes([1, 0, 0], [0, 1, 0], [0, 0, 1]);

  const shell = widgetShell(host, {
    name: 'point-in-frame',
    title: 'pointInFrame.title',
    hint: 'pointInFrame.hint',
    sceneLabel: 'pointInFrame.scene',
    camera: [3.2, 2.4, 2.0],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <fieldset class="coordinates"><legend></legend></fieldset>
      <div class="readout-column" aria-live="polite">
        <p class="readout-formula" data-readout="combination"></p>
        <p class="readout-line" data-readout="dots"></p>
      </div>
    </div>`,
  });
  const legend = host.querySelector('legend');
  const combination = host.querySelector('[data-readout="combination"]');
  const dots = host.querySelector('[data-readout="dots"]');

  const { view } = shell;
  const point = makePoint({ label: 'v' });
  const drawn = new Group(); // projections, rebuilt when the point moves
  view.scene.add(makeFrameAxes({ labelHeight: 0.26 }), point, drawn);

  const inputs = makeVectorInputs({
    lang,
    value: v,
    min: -RANGE,
    max: RANGE,
    label: (i) => ({ html: renderTex(`v_${i + 1}`), text: `v${i + 1}` }),
    spoken: (l, i) => t('pointInFrame.coordinateSpoken', l, { n: i + 1, axis: AXES[i] }),
    name: (i) => `v${i + 1}`,
    onChange: (next) => {
      v = next;
      update();
    },
  });
  host.querySelector('.coordinates').append(...inputs.elements);

  // Dragging: the pointer's ray meets the horizontal plane through the point (Shift: the vertical motion of the
  // pointer lifts it). This only turns the pointer into a typed position; the coordinates are the core's.
  view.enableObjectDrag([point], (dx, dy, event) => {
    const p = core.matApply(axes, v);
    let next;
    if (event.shiftKey) {
      next = [p[0], p[1], p[2] - dy * 0.01];
    } else {
      horizontal.constant = -p[2];
      if (!view.pointerRay(event).ray.intersectPlane(horizontal, scratchHit)) return;
      next = [scratchHit.x, scratchHit.y, p[2]];
    }
    const coordinates = core.matApply(core.matTranspose(axes), next);
    v = coordinates.map((c) => snapCoordinate(c, -RANGE, RANGE));
    inputs.show(v);
    update();
  });

  function update() {
    const p = core.matApply(axes, v);
    // each coordinate read back as a dot product with its axis: v_i = v · e_i, the rows of Aᵀ
    const read = core.matApply(core.matTranspose(axes), p);
    const feet = [0, 1, 2].map((i) =>
      core.matApply(
        axes,
        [0, 1, 2].map((j) => (j === i ? read[i] : 0)),
      ),
    );
    point.position.set(...p);
    for (const child of [...drawn.children]) {
      drawn.remove(child);
      disposeObject(child);
    }
    drawn.add(
      makeProjections(p, feet, { radius: 0.045, opacity: 0.85 }),
      makeSegment([0, 0, 0], p, { color: 0x2b2b33, radius: 0.012 }),
      // the point's shadow on the (x, y) plane: where it is when v3 = 0
      makeDashedLine(p, [p[0], p[1], 0], { color: 0x9aa0a6 }),
      makeDashedLine([p[0], p[1], 0], feet[0], { color: 0x9aa0a6 }),
      makeDashedLine([p[0], p[1], 0], feet[1], { color: 0x9aa0a6 }),
    );
    combination.textContent = `v = ${formatCombination(read, AXES, language)} = ${formatVector(read, language, 2)}`;
    dots.textContent = read
      .map((value, i) => `v${'₁₂₃'[i]} = v · ${AXES[i]} = ${formatNumber(value, language, 2)}`)
      .join('   ');
    view.requestRender();
    save({ point: [...v] });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    legend.textContent = t('pointInFrame.legend', next);
    inputs.setLanguage(next);
    update();
  }

  setLanguage(language);
  return { setLanguage, destroy: shell.destroy };
}
