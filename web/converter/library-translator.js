import { radToDeg } from '../controls/format/units.js';
import {
  ROS_RPY,
  UNITY_EULER,
  asIntrinsic,
  eigenAxis,
  scipySequence,
  threeEuler,
} from './euler-conventions.js';

/**
 * For the rotation shown, the code that builds it in each library and reads it back, with the convention each call
 * uses. The names come from euler-conventions.js; every claim is checked against the library itself where it can be
 * installed here (tests/site/converter-libraries.test.js: three.js directly, scipy, GLM and Eigen through the table
 * scripts/library-conventions.py wrote). Unity cannot be installed here: its snippet's change of frame is checked as
 * mathematics only, and the page says so.
 *
 * Every number in a snippet comes from the core; it is written with 15 significant digits (what a double keeps
 * exactly through a decimal round trip), and a value below 1e-15 in magnitude as 0.
 */

/**
 * A number as code writes it.
 * @param {number} value
 */
export function codeNumber(value) {
  if (Math.abs(value) < 1e-15) return '0';
  return String(Number(value.toPrecision(15)));
}
const list = (values) => values.map(codeNumber).join(', ');

/**
 * @typedef {{ library: string, language: string, noteKey: string, code: string }} Snippet
 *   noteKey: the convention spelled out, a key of web/converter/strings.js
 */

/**
 * @param {object} core the rotation core
 * @param {number[]} q the rotation, [w, x, y, z] unit
 * @param {{ seq: string, kind: 'intrinsic'|'extrinsic' }} euler the convention the reader picked
 * @param {'deg'|'rad'} unit
 * @returns {Snippet[]}
 */
export function librarySnippets(core, q, euler, unit) {
  const [w, x, y, z] = q;
  const m = core.matrixFromQuat(q);
  const rows = [0, 1, 2].map((r) => m.slice(3 * r, 3 * r + 3));
  const angles = core.eulerFromQuat(euler.seq, euler.kind, q).angles;
  const { axis, angle } = core.axisAngleFromQuat(q);
  const shown = (a) => (unit === 'deg' ? a.map(radToDeg) : a);
  const degrees = unit === 'deg' ? ', degrees=True' : '';
  const scipySeq = scipySequence(euler.seq, euler.kind);

  const scipy = [
    'from scipy.spatial.transform import Rotation',
    `r = Rotation.from_quat([${list([x, y, z, w])}])`,
    `r = Rotation.from_quat([${list([w, x, y, z])}], scalar_first=True)`,
    `r = Rotation.from_matrix([${rows.map((row) => `[${list(row)}]`).join(', ')}])`,
    `r = Rotation.from_rotvec([${list(core.rotationVectorFromQuat(q))}])`,
    `r = Rotation.from_euler('${scipySeq}', [${list(shown(angles))}]${degrees})`,
    `r.as_quat()  # [x, y, z, w]`,
    `r.as_euler('${scipySeq}'${degrees})`,
  ].join('\n');

  const threeOrder = threeEuler(euler.seq, euler.kind, angles);
  // three.js has only intrinsic Tait–Bryan orders: for another convention, the snippet falls back to ZYX.
  const threeShown =
    threeOrder ?? threeEuler('ZYX', 'intrinsic', core.eulerFromQuat('ZYX', 'intrinsic', q).angles);
  const elements = [0, 1, 2, 3].flatMap((c) =>
    [0, 1, 2, 3].map((r) => (r < 3 && c < 3 ? m[3 * r + c] : r === c ? 1 : 0)),
  );
  const three = [
    "import { Euler, Matrix4, Quaternion } from 'three';",
    `const q = new Quaternion(${list([x, y, z, w])});`,
    `const e = new Euler(${list(threeShown.xyz)}, '${threeShown.order}');`,
    'const m = new Matrix4().makeRotationFromQuaternion(q);',
    `// m.elements (column-major): [${list(elements)}]`,
    `new Euler().setFromQuaternion(q, '${threeShown.order}');`,
  ].join('\n');

  const intrinsic = asIntrinsic(euler.seq, euler.kind, angles);
  const glm = [
    '#include <glm/gtc/quaternion.hpp>',
    '#include <glm/gtx/euler_angles.hpp>',
    `glm::dquat q(${list([w, x, y, z])});  // memory: x, y, z, w`,
    `glm::dquat a = glm::angleAxis(${codeNumber(angle)}, glm::dvec3(${list(axis)}));`,
    `glm::dmat4 e = glm::eulerAngle${intrinsic.seq}(${list(intrinsic.angles)});`,
    'glm::dmat3 m = glm::mat3_cast(q);  // m[column][row]',
  ].join('\n');

  const eigenAxes = [...intrinsic.seq].map(eigenAxis);
  const eigen = [
    '#include <Eigen/Geometry>',
    `Eigen::Quaterniond q(${list([w, x, y, z])});  // q.coeffs(): x, y, z, w`,
    `Eigen::AngleAxisd a(${codeNumber(angle)}, Eigen::Vector3d(${list(axis)}));`,
    `Eigen::Matrix3d e = (${intrinsic.angles
      .map((value, i) => `Eigen::AngleAxisd(${codeNumber(value)}, Eigen::Vector3d::Unit(${eigenAxes[i]}))`)
      .join('\n    * ')}).toRotationMatrix();`,
    `Eigen::Vector3d back = q.toRotationMatrix().eulerAngles(${eigenAxes.join(', ')});`,
  ].join('\n');

  const rpy = core.eulerFromQuat(ROS_RPY.seq, ROS_RPY.kind, q).angles;
  const ros = [
    '#include <tf2/LinearMath/Quaternion.h>',
    `tf2::Quaternion q(${list([x, y, z, w])});`,
    `q.setRPY(${list(rpy)});  // roll, pitch, yaw`,
  ].join('\n');

  const uq = unityQuaternion(q);
  const unityAngles = core.eulerFromQuat(UNITY_EULER.seq, UNITY_EULER.kind, uq).angles.map(radToDeg);
  const unity = [
    `var q = new Quaternion(${list([uq[1], uq[2], uq[3], uq[0]])});`,
    `var e = Quaternion.Euler(${list([unityAngles[1], unityAngles[2], unityAngles[0]])});  // x, y, z in degrees`,
  ].join('\n');

  return [
    { library: 'scipy', language: 'python', noteKey: 'converter.lib.scipy', code: scipy },
    {
      library: 'three.js',
      language: 'javascript',
      noteKey: threeOrder ? 'converter.lib.three' : 'converter.lib.threeNoProper',
      code: three,
    },
    { library: 'GLM', language: 'cpp', noteKey: 'converter.lib.glm', code: glm },
    { library: 'Eigen', language: 'cpp', noteKey: 'converter.lib.eigen', code: eigen },
    { library: 'ROS / tf2', language: 'cpp', noteKey: 'converter.lib.ros', code: ros },
    { library: 'Unity', language: 'csharp', noteKey: 'converter.lib.unity', code: unity },
  ];
}

/**
 * The same physical rotation in Unity's frame, with the course's z up becoming Unity's y up: Unity's axes are the
 * course's (x, z, y). That swap S is a reflection (Unity is left-handed), so S R S turns about S u by −θ, that is
 * about −S u by θ: [w, x, y, z] becomes [w, −x, −z, −y] in Unity's (x, y, z).
 * @param {number[]} q [w, x, y, z]
 * @returns {number[]} [w, x, y, z] in Unity's axes
 */
export function unityQuaternion(q) {
  return [q[0], -q[1], -q[3], -q[2]];
}
