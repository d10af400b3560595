/**
 * The code the quat-glm-code widget prints, as lines of text with the core's numbers in them: the slide's GLM
 * code (its errata kept, each marked), the corrected GLM code, and three.js. Numbers are written as C++ and
 * JavaScript read them (a decimal point, `f` for a C++ float); comments are in the reader's language.
 */

/** a number as code writes it: at most 4 decimals, no "-0" */
function literal(x) {
  const text = String(Number(x.toFixed(4)));
  return text === '-0' ? '0' : text;
}
/** a C++ float literal: 1.f, 0.7071f */
const float = (x) => {
  const text = literal(x);
  return `${text.includes('.') ? text : `${text}.`}f`;
};
/** the slide writes doubles: 1., 90. */
const double = (x) => {
  const text = literal(x);
  return text.includes('.') ? text : `${text}.`;
};

/**
 * @param {{ axis: number[], angleDeg: number, unitAxis: number[], q: number[], matrix: number[],
 *   slideNorm: number }} n the core's numbers: the axis as typed, the unit axis, q = [w, x, y, z], the
 *   row-major matrix of q, and the norm of the slide's quaternion
 * @param {(comment: string, params?: object) => string} say a comment's words in the reader's language, by the
 *   comment's name (slideAxis, radians…: the widget's COMMENTS)
 * @returns {{ slide: string, glm: string, three: string }}
 */
export function codeText(n, say) {
  const [w, x, y, z] = n.q;
  const a = n.axis;
  const u = n.unitAxis;
  const m = n.matrix;
  // value_ptr reads a glm::mat4 column by column: column j is (m[j], m[3 + j], m[6 + j], 0)
  const columns = [0, 1, 2].map((j) => `${float(m[j])}, ${float(m[3 + j])}, ${float(m[6 + j])}, 0.f`);
  const slide = [
    `q0 = angleAxis((float)radians(${double(n.angleDeg)}), vec3(${a.map(double).join(', ')}));`,
    `//   ${say('slideAxis', { norm: literal(n.slideNorm) })}`,
    `quad q = q0 * q1;`,
    `mat4 myMatriceRotation = mat4_cast(q0);`,
    `glmMultMatrixf(&myMatriceRotation[0][0]);`,
    `//   ${say('slideTypos')}`,
  ];
  const glm = [
    '#include <glm/gtc/quaternion.hpp>',
    '#include <glm/gtc/type_ptr.hpp>',
    'using namespace glm;',
    '',
    `// ${say('unit')}`,
    `vec3 u = normalize(vec3(${a.map(float).join(', ')}));  // (${u.map(literal).join(', ')})`,
    `// ${say('radians')}`,
    `quat q0 = angleAxis(radians(${float(n.angleDeg)}), u);`,
    `// ${say('constructor')}`,
    `//   q0 ≈ quat(${[w, x, y, z].map(float).join(', ')})`,
    `// ${say('memory')}`,
    `//   q0[0], q0[1], q0[2], q0[3] ≈ ${[x, y, z, w].map(float).join(', ')}`,
    `quat q = q0 * q1;  // ${say('order')}`,
    '',
    'mat4 R = mat4_cast(q0);',
    `// ${say('columns')}`,
    ...columns.map((c, j) => `//   ${j === 0 ? '{ ' : '  '}${c},`),
    '//     0.f, 0.f, 0.f, 1.f }',
    'glMultMatrixf(value_ptr(R));',
    `// ${say('glRotate')}`,
    `glRotatef(${float(n.angleDeg)}, ${a.map(float).join(', ')});`,
  ];
  const three = [
    "import { MathUtils, Quaternion, Vector3 } from 'three';",
    '',
    `// ${say('threeRadians')}`,
    `const u = new Vector3(${a.map(literal).join(', ')}).normalize();`,
    `const q0 = new Quaternion().setFromAxisAngle(u, MathUtils.degToRad(${literal(n.angleDeg)}));`,
    `// ${say('threeOrder')}`,
    `//   q0 ≈ new Quaternion(${[x, y, z, w].map(literal).join(', ')})`,
    'mesh.quaternion.copy(q0);',
  ];
  return { slide: slide.join('\n'), glm: glm.join('\n'), three: three.join('\n') };
}
