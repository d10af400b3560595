/**
 * The one table of the rotation core's JS API. Each function appears here once, with its arguments (name, kind,
 * default), its return type and a one-line reference. Everything else is derived from it:
 *  - the facade (rotation-core.js) checks every call's arguments against `args` at run time;
 *  - scripts/generate-core-api.js writes rotation-core.d.ts and the reference tables of docs/core-api.md from it
 *    (`--check` fails when the committed files differ: `npm run lint`, tests/core/api-table.test.js);
 *  - tests/core/api-table.test.js checks that the WebAssembly module binds exactly these functions and that every
 *    result has the shape `returns` declares.
 * The C++ side (wasm/bindings/glue.*, bindings.cpp) is written by hand; that test keeps it and this table in step.
 *
 * Argument kinds: v3 [x, y, z]; q [w, x, y, z]; m 9 numbers row-major; rad a number in radians; num a number; int an
 * integer; bool; str; seq an Euler sequence name; kind 'intrinsic' | 'extrinsic'; method an interpolation method;
 * dq a dual quaternion { real, dual }; unit the unit a typed number is asked in; q[] a list of quaternions;
 * pathMethod, keyframeMethod the methods of interpolationPath and keyframePath; pathOptions { seq, kind } for the
 * 'euler' path; m4 a 4×4 matrix (16 numbers row-major); dn a dual number [a, b] = a + εb; motion a rigid motion
 * { q, t } (p ↦ R p + t); screw { angle, slide, direction, point }; dualFunction, rigidPathMethod the names
 * dualNumberApply and rigidInterpolationPath take. An optional third element gives the default: { default: value }.
 */

/** @typedef {'v3' | 'q' | 'm' | 'rad' | 'num' | 'int' | 'str' | 'bool' | 'dq' | 'seq' | 'kind' | 'method' | 'dq[]' | 'num[]' | 'unit' | 'q[]' | 'pathMethod' | 'pathOptions' | 'keyframeMethod' | 'm4' | 'dn' | 'motion' | 'motion[]' | 'screw' | 'dualFunction' | 'rigidPathMethod'} ArgKind */
/** @typedef {[string, ArgKind] | [string, ArgKind, { default: unknown }]} ArgSpec */
/**
 * @typedef {object} CoreFunction
 * @property {string} name
 * @property {ArgSpec[]} args
 * @property {string} returns a type of TYPE_FIELDS, Vec3, Quat, Mat3, number, boolean, number[] or EulerSequence[]
 * @property {string} doc Markdown with KaTeX, one line
 * @property {boolean} [custom] bound under another name (batch_…) and wrapped by hand in the facade
 */

/** The TypeScript type of each argument kind (the .d.ts uses these). */
export const KIND_TYPES = Object.freeze({
  v3: 'Vec3',
  q: 'Quat',
  m: 'Mat3',
  rad: 'number',
  num: 'number',
  int: 'number',
  str: 'string',
  bool: 'boolean',
  dq: 'DualQuat',
  seq: 'EulerSequence',
  kind: 'EulerKind',
  method: 'InterpolationMethod',
  'dq[]': 'DualQuat[]',
  'num[]': 'number[]',
  unit: "'plain' | 'degrees' | 'radians'",
  'q[]': 'Quat[]',
  pathMethod: "'lerp' | 'nlerp' | 'slerp' | 'slerp-long' | 'euler'",
  pathOptions: '{ seq?: EulerSequence; kind?: EulerKind }',
  keyframeMethod: "'piecewise-slerp' | 'squad'",
  m4: 'number[]',
  dn: '[number, number]',
  motion: 'RigidMotion',
  'motion[]': 'RigidMotion[]',
  screw: "Pick<Screw, 'angle' | 'slide' | 'direction' | 'point'>",
  dualFunction: "'sin' | 'cos' | 'exp' | 'sqrt' | 'square' | 'inverse'",
  rigidPathMethod: "'sclerp' | 'separate' | 'dlb'",
});

/** The fields of the objects the core returns (value objects in bindings.cpp). */
export const TYPE_FIELDS = Object.freeze({
  RotationDefect: { orthogonality: 'number', determinant: 'number', isRotation: 'boolean' },
  AxisAngle: { axis: 'Vec3', angle: 'number' },
  EulerAngles: { angles: 'Vec3', alternative: 'Vec3', gimbalLock: 'boolean' },
  EulerReading: { sequence: 'EulerSequence', kind: 'EulerKind', angles: 'Vec3' },
  LockFamilyMember: { angles: 'Vec3', relation: "'sum' | 'difference'", error: 'number' },
  RodriguesParts: { along: 'Vec3', across: 'Vec3', turned: 'Vec3', image: 'Vec3' },
  RodriguesTerms: { cross: 'Mat3', crossSquared: 'Mat3', sinTerm: 'Mat3', cosTerm: 'Mat3', matrix: 'Mat3' },
  AxisAngleByTrace: { angle: 'number', axis: 'Vec3', axisDefined: 'boolean' },
  DualQuat: { real: 'Quat', dual: 'Quat' },
  NumberReading: { ok: 'boolean', value: 'number', code: 'string', fragment: 'string', at: 'number' },
  QuatProductParts: { scalar: 'number', sym: 'Vec3', cross: 'Vec3' },
  OperationCountRow: {
    operation: "'compose' | 'rotate'",
    form: "'matrix' | 'quaternion' | 'cross-form' | 'hamilton-products'",
    batch: 'string',
    multiplications: 'number',
    additions: 'number',
  },
  FloatDrift: {
    steps: 'number[]',
    quatNormError: 'number[]',
    matrixDefect: 'number[]',
    quat: 'Quat',
    matrix: 'Mat3',
  },
  DriftReport: {
    floatMatrixDefect: 'number',
    doubleMatrixDefect: 'number',
    floatQuatNormError: 'number',
    doubleQuatNormError: 'number',
    floatMatrixAngleError: 'number',
    doubleMatrixAngleError: 'number',
    floatQuatAngleError: 'number',
    doubleQuatAngleError: 'number',
  },
  InterpolationPath: { quats: 'Float64Array', norms: 'Float64Array', angularSpeed: 'Float64Array' },
  KeyframePath: { quats: 'Float64Array', angularVelocity: 'Float64Array', angularSpeed: 'Float64Array' },
  TurnTowardsFrames: { quats: 'Float64Array', angleToTarget: 'Float64Array' },
  RigidMotion: { q: 'Quat', t: 'Vec3' },
  DualQuatNorm: { real: 'number', dual: 'number' },
  Screw: {
    angle: 'number',
    slide: 'number',
    direction: 'Vec3',
    moment: 'Vec3',
    point: 'Vec3',
    pitch: 'number',
    pureTranslation: 'boolean',
  },
  LinearBlendRigid: { matrix: 'number[]', determinant: 'number', orthogonalityError: 'number' },
  RigidInterpolationPath: { quats: 'Float64Array', translations: 'Float64Array' },
});

/** @type {readonly { title: string, functions: CoreFunction[] }[]} */
export const CORE_API = [
  {
    title: 'Matrices',
    functions: [
      {
        name: 'rotationX',
        args: [['angle', 'rad']],
        returns: 'Mat3',
        doc: 'the elementary rotation $R_x$ of the slide "Rotation autour des axes"',
      },
      { name: 'rotationY', args: [['angle', 'rad']], returns: 'Mat3', doc: '$R_y$' },
      { name: 'rotationZ', args: [['angle', 'rad']], returns: 'Mat3', doc: '$R_z$' },
      {
        name: 'matrixFromFrameAxes',
        args: [
          ['i1', 'v3'],
          ['j1', 'v3'],
          ['k1', 'v3'],
        ],
        returns: 'Mat3',
        doc: "${}^0R_1$, **columns** $i_1, j_1, k_1$ (frame 1's axes in frame 0); $p^0 = {}^0R_1 p^1$. Not orthonormalised: check with `rotationDefect`.",
      },
      {
        name: 'matMul',
        args: [
          ['a', 'm'],
          ['b', 'm'],
        ],
        returns: 'Mat3',
        doc: 'the product $ab$ (plain linear algebra, so that no page computes a number itself)',
      },
      {
        name: 'matApply',
        args: [
          ['m', 'm'],
          ['v', 'v3'],
        ],
        returns: 'Vec3',
        doc: '$m\\,v$',
      },
      { name: 'matTranspose', args: [['m', 'm']], returns: 'Mat3', doc: '$m^T$' },
      { name: 'matDeterminant', args: [['m', 'm']], returns: 'number', doc: '$\\det m$' },
      {
        name: 'rotationDefect',
        args: [
          ['m', 'm'],
          ['tolerance', 'num', { default: 1e-6 }],
        ],
        returns: 'RotationDefect',
        doc: '$\\lVert m^Tm - I\\rVert_F$, $\\det m$, and whether both are within `tolerance` of a rotation',
      },
      {
        name: 'nearestRotation',
        args: [['m', 'm']],
        returns: 'Mat3',
        doc: '$m(m^Tm)^{-1/2}$, the nearest rotation in the Frobenius norm (for $\\det m<0$ the nearest rotation, not the reflection); throws for a singular `m`',
      },
      {
        name: 'slideNormalization',
        args: [['m', 'm']],
        returns: 'Mat3',
        doc: "the slide's $m(m^Tm)^{1/2}$, kept to show that it is **not** orthogonal",
      },
      {
        name: 'crossMatrix',
        args: [['u', 'v3']],
        returns: 'Mat3',
        doc: '$U$ with $Uv = u\\times v$ (Rodrigues)',
      },
    ],
  },
  {
    title: 'Euler angles',
    functions: [
      {
        name: 'eulerSequences',
        args: [],
        returns: 'EulerSequence[]',
        doc: 'the 12 sequences as the core defines them, proper Euler first (the list `EULER_SEQUENCES` is checked against)',
      },
      {
        name: 'matrixFromEuler',
        args: [
          ['seq', 'seq'],
          ['kind', 'kind'],
          ['angles', 'v3'],
        ],
        returns: 'Mat3',
        doc: 'intrinsic: $R_A(a)R_B(b)R_C(c)$; extrinsic: $R_C(c)R_B(b)R_A(a)$ (angles in radians)',
      },
      {
        name: 'quatFromEuler',
        args: [
          ['seq', 'seq'],
          ['kind', 'kind'],
          ['angles', 'v3'],
        ],
        returns: 'Quat',
        doc: 'the same rotation, $q_A q_B q_C$ for intrinsic',
      },
      {
        name: 'eulerFromMatrix',
        args: [
          ['seq', 'seq'],
          ['kind', 'kind'],
          ['m', 'm'],
        ],
        returns: 'EulerAngles',
        doc: 'ranges and the lock convention: conventions.md claim 9; `alternative` is the other triple (equal to `angles` at the lock); `m` must be a rotation',
      },
      {
        name: 'eulerFromQuat',
        args: [
          ['seq', 'seq'],
          ['kind', 'kind'],
          ['q', 'q'],
        ],
        returns: 'EulerAngles',
        doc: 'the same, through the matrix of `q`',
      },
      { name: 'wrapAngle', args: [['angle', 'rad']], returns: 'number', doc: 'into $(-\\pi, \\pi]$' },
      {
        name: 'otherReading',
        args: [
          ['seq', 'seq'],
          ['kind', 'kind'],
          ['angles', 'v3'],
        ],
        returns: 'EulerReading',
        doc: 'the same matrix read the other way (claim 8): intrinsic ABC $(a,b,c)$ = extrinsic CBA $(c,b,a)$, and back',
      },
      {
        name: 'eulerPartialProduct',
        args: [
          ['seq', 'seq'],
          ['kind', 'kind'],
          ['angles', 'v3'],
          ['progress', 'num'],
        ],
        returns: 'Mat3',
        doc: 'the orientation after `progress` steps, clamped to $[0, 3]$ (a fraction turns the current step that part of its angle); intrinsic: each factor on the right, extrinsic: on the left',
      },
      {
        name: 'eulerStepAxis',
        args: [
          ['seq', 'seq'],
          ['kind', 'kind'],
          ['angles', 'v3'],
          ['index', 'int'],
        ],
        returns: 'Vec3',
        doc: 'the axis step `index` (0, 1, 2) turns about, in frame 0: the moving axis (intrinsic) or the fixed unit axis (extrinsic)',
      },
      {
        name: 'eulerLockFamilyMember',
        args: [
          ['seq', 'seq'],
          ['kind', 'kind'],
          ['m', 'm'],
          ['lockAngles', 'v3'],
          ['free', 'rad'],
        ],
        returns: 'LockFamilyMember',
        doc: 'at gimbal lock, the triple of the family of `m` whose free angle (the one `eulerFromMatrix` sets to 0) is `free`, the other outer angle compensating by `relation`; `error` is the geodesic angle to `m`',
      },
    ],
  },
  {
    title: 'Axis–angle and the three "Rodrigues" vectors',
    functions: [
      {
        name: 'matrixFromAxisAngle',
        args: [
          ['axis', 'v3'],
          ['angle', 'rad'],
        ],
        returns: 'Mat3',
        doc: 'Rodrigues: $I + \\sin\\theta\\,U + (1-\\cos\\theta)U^2$; `axis` any non-zero vector (normalized here)',
      },
      {
        name: 'axisAngleFromMatrix',
        args: [['m', 'm']],
        returns: 'AxisAngle',
        doc: '`angle` in $[0,\\pi]$, precise near 0 and π; axis `[1, 0, 0]` for the identity',
      },
      {
        name: 'rodriguesParts',
        args: [
          ['axis', 'v3'],
          ['angle', 'rad'],
          ['v', 'v3'],
        ],
        returns: 'RodriguesParts',
        doc: 'the pieces of $Rv = Pv + \\cos\\theta\\,(I-P)v + \\sin\\theta\\,u\\times v$: `along` $= u(u^Tv)$ (fixed), `across` $= v -$ `along` (turns in the plane $\\perp u$), `turned` $= u\\times v$ (`across` turned by 90°), `image` $= Rv$',
      },
      {
        name: 'rodriguesTerms',
        args: [
          ['axis', 'v3'],
          ['angle', 'rad'],
        ],
        returns: 'RodriguesTerms',
        doc: 'the matrix form term by term: `cross` $U$, `crossSquared` $U^2 = uu^T - I$, `sinTerm` $\\sin\\theta\\,U$, `cosTerm` $(1-\\cos\\theta)U^2$, `matrix` $I +$ `sinTerm` $+$ `cosTerm`',
      },
      {
        name: 'axisAngleByTrace',
        args: [['m', 'm']],
        returns: 'AxisAngleByTrace',
        doc: 'the naive recipe, kept naive: $\\theta = \\arccos\\frac{\\operatorname{tr} m - 1}{2}$ (clamped), `axis` $= \\operatorname{vee}(m - m^T)/(2\\sin\\theta)$ unnormalized; loses digits near 0 and π; `axisDefined` false (axis `[0, 0, 0]`) when $\\sin\\theta = 0$',
      },
      {
        name: 'axisAngleByAtan2',
        args: [['m', 'm']],
        returns: 'AxisAngle',
        doc: 'the robust recipe: $\\theta = \\operatorname{atan2}(\\lVert w\\rVert, \\frac{\\operatorname{tr} m - 1}{2})$, $w = \\operatorname{vee}(m - m^T)/2$; axis $w/\\lVert w\\rVert$, or from the symmetric part beyond $\\pi/2$ (either sign at π); `[1, 0, 0]` for the identity',
      },
      {
        name: 'matrixFromRotationVector',
        args: [['v', 'v3']],
        returns: 'Mat3',
        doc: 'the rotation of angle $\\lVert v\\rVert$ about $v$; Taylor terms near 0',
      },
      {
        name: 'rotationVectorFromMatrix',
        args: [['m', 'm']],
        returns: 'Vec3',
        doc: 'the rotation vector $\\theta u$, $\\theta\\in[0,\\pi]$',
      },
      { name: 'quatFromRotationVector', args: [['v', 'v3']], returns: 'Quat', doc: '$\\exp([0, v/2])$' },
      { name: 'rotationVectorFromQuat', args: [['q', 'q']], returns: 'Vec3', doc: '$\\theta u$ of `q`' },
      {
        name: 'gibbsVectorFromQuat',
        args: [['q', 'q']],
        returns: 'Vec3',
        doc: '$\\tan(\\theta/2)u = v/w$; infinite at 180° (throws)',
      },
      {
        name: 'quatFromGibbsVector',
        args: [['g', 'v3']],
        returns: 'Quat',
        doc: '$[1, g]/\\sqrt{1+\\lVert g\\rVert^2}$',
      },
      {
        name: 'mrpFromQuat',
        args: [['q', 'q']],
        returns: 'Vec3',
        doc: 'modified Rodrigues parameters $\\tan(\\theta/4)u = v/(1+w)$',
      },
      { name: 'quatFromMrp', args: [['p', 'v3']], returns: 'Quat', doc: 'and back' },
    ],
  },
  {
    title: 'Quaternions',
    functions: [
      {
        name: 'quatAdd',
        args: [
          ['a', 'q'],
          ['b', 'q'],
        ],
        returns: 'Quat',
        doc: '$a + b$',
      },
      {
        name: 'quatMultiply',
        args: [
          ['a', 'q'],
          ['b', 'q'],
        ],
        returns: 'Quat',
        doc: 'Hamilton product: `quatMultiply(q2, q1)` is $q_1$ then $q_2$',
      },
      { name: 'quatConjugate', args: [['q', 'q']], returns: 'Quat', doc: '$q^*$' },
      { name: 'quatNorm', args: [['q', 'q']], returns: 'number', doc: '$\\lVert q\\rVert$' },
      {
        name: 'quatInverse',
        args: [['q', 'q']],
        returns: 'Quat',
        doc: '$q^*/\\lVert q\\rVert^2$ (non-zero `q`)',
      },
      {
        name: 'quatNormalize',
        args: [['q', 'q']],
        returns: 'Quat',
        doc: '$q/\\lVert q\\rVert$ (non-zero `q`)',
      },
      { name: 'quatExp', args: [['q', 'q']], returns: 'Quat', doc: 'the quaternion exponential' },
      { name: 'quatLog', args: [['q', 'q']], returns: 'Quat', doc: 'the principal logarithm (non-zero `q`)' },
      {
        name: 'quatPow',
        args: [
          ['q', 'q'],
          ['t', 'num'],
        ],
        returns: 'Quat',
        doc: '$q^t = \\exp(t\\log q)$',
      },
      {
        name: 'quatFromAxisAngle',
        args: [
          ['axis', 'v3'],
          ['angle', 'rad'],
        ],
        returns: 'Quat',
        doc: '$[\\cos\\frac\\theta2, \\sin\\frac\\theta2 u]$, axis normalized (unlike `glm::angleAxis`)',
      },
      {
        name: 'axisAngleFromQuat',
        args: [['q', 'q']],
        returns: 'AxisAngle',
        doc: "$\\theta = 2\\,\\mathrm{atan2}(\\lVert v\\rVert, \\lvert w\\rvert)$: right for $w<0$ (the slide's $\\cos^{-1}(w^2-\\lVert v\\rVert^2)$ is not)",
      },
      {
        name: 'matrixFromQuat',
        args: [['q', 'q']],
        returns: 'Mat3',
        doc: '`q` unit (within 1e-6; normalized before use)',
      },
      {
        name: 'quatFromMatrix',
        args: [['m', 'm']],
        returns: 'Quat',
        doc: "Shepperd's method, $w\\ge0$: exact at every trace including 180° rotations; `m` must be a rotation",
      },
      {
        name: 'quatRotate',
        args: [
          ['q', 'q'],
          ['p', 'v3'],
        ],
        returns: 'Vec3',
        doc: "$q\\,p\\,q^*$ for a unit `q`, via $t = 2v\\times p$, $p' = p + wt + v\\times t$ (15M 15A)",
      },
      {
        name: 'rotateAboutPoint',
        args: [
          ['q', 'q'],
          ['c', 'v3'],
          ['p', 'v3'],
        ],
        returns: 'Vec3',
        doc: '$c + q(p-c)q^*$: the rotation about the axis through `c`',
      },
      {
        name: 'quatCanonical',
        args: [['q', 'q']],
        returns: 'Quat',
        doc: 'the sign with $w > 0$ (first non-zero component positive): one of $\\pm q$',
      },
      {
        name: 'geodesicAngle',
        args: [
          ['a', 'q'],
          ['b', 'q'],
        ],
        returns: 'number',
        doc: 'angle in $[0,\\pi]$ of the rotation from `a` to `b`; the same for `b` and `-b`',
      },
      {
        name: 'geodesicAngleMatrices',
        args: [
          ['a', 'm'],
          ['b', 'm'],
        ],
        returns: 'number',
        doc: 'the same for two rotation matrices',
      },
      {
        name: 'quatShortestArc',
        args: [
          ['a', 'v3'],
          ['b', 'v3'],
          ['fallbackAxis', 'v3'],
        ],
        returns: 'Quat',
        doc: 'the shortest-arc rotation taking the direction of `a` onto that of `b`: $[1 + a\\cdot b, a\\times b]$ normalized; for $b = -a$ the half-turn about `fallbackAxis` made orthogonal to `a`',
      },
      {
        name: 'isUnitQuat',
        args: [
          ['q', 'q'],
          ['tolerance', 'num', { default: 1e-6 }],
        ],
        returns: 'boolean',
        doc: '$\\lvert\\lVert q\\rVert - 1\\rvert \\le$ tolerance',
      },
    ],
  },
  {
    title: 'The space of rotations (S³)',
    functions: [
      {
        name: 'stereographicFromQuat',
        args: [['q', 'q']],
        returns: 'Vec3',
        doc: 'the stereographic projection from the pole $-1$ onto $w = 0$: $p = (x, y, z)/(1 + w) = \\tan\\frac\\theta4\\,u$; identity → origin, half turns → unit sphere, $-q$ → $-p/\\lvert p\\rvert^2$; refuses $q = -1$',
      },
      {
        name: 'quatFromStereographic',
        args: [['p', 'v3']],
        returns: 'Quat',
        doc: 'its inverse $q = (1 - \\lvert p\\rvert^2, 2p)/(1 + \\lvert p\\rvert^2)$, any finite `p` (sign kept: $w < 0$ outside the unit sphere)',
      },
      {
        name: 'angleFromQuatByAcos',
        args: [['q', 'q']],
        returns: 'number',
        doc: "the slide's $\\theta = 2\\cos^{-1} w$ in $[0, 2\\pi]$: only about $10^{-8}$ absolute precision near the identity (every $\\theta \\lesssim 2\\cdot10^{-8}$ reads 0)",
      },
      {
        name: 'angleFromQuatByAtan2',
        args: [['q', 'q']],
        returns: 'number',
        doc: '$\\theta = 2\\,\\mathrm{atan2}(\\lVert v\\rVert, w)$ in $[0, 2\\pi]$: the same angle, precise everywhere',
      },
    ],
  },
  {
    title: 'Quaternions: the slides, right and wrong, and what they cost (lesson 5)',
    functions: [
      {
        name: 'quatFromMatrixBySlide',
        args: [['m', 'm']],
        returns: 'Quat',
        doc: "the slide's formula as written, **wrong**: $w = \\sqrt{(1 + m_{11}^2 + m_{22}^2 + m_{33}^2)/4}$, then $x = (m_{32} - m_{23})/4w$, $y = (m_{13} - m_{31})/4w$, $z = (m_{21} - m_{12})/4w$; not normalized",
      },
      {
        name: 'quatFromMatrixByTrace',
        args: [['m', 'm']],
        returns: 'Quat',
        doc: 'the right trace formula $w = \\sqrt{1 + \\operatorname{tr} m}/2$, the same divisions by $4w$; not normalized; unstable as $\\operatorname{tr} m \\to -1$ (near 180°), throws at $\\operatorname{tr} m = -1$',
      },
      {
        name: 'quatFromMatrixBranch',
        args: [['m', 'm']],
        returns: "'w' | 'x' | 'y' | 'z'",
        doc: 'the component `quatFromMatrix` (Shepperd) computes first and divides by: the one with the largest square ($4w^2 = 1 + \\operatorname{tr} m$, $4x^2 = 1 + 2m_{11} - \\operatorname{tr} m$, …)',
      },
      {
        name: 'angleFromQuatBySlide',
        args: [['q', 'q']],
        returns: 'number',
        doc: "the slide's $\\theta = \\cos^{-1}(w^2 - \\lVert v\\rVert^2)$ in $[0, \\pi]$, **wrong** for $w < 0$: 270° reads 90° (use `angleFromQuatByAtan2`)",
      },
      {
        name: 'quatProductParts',
        args: [
          ['a', 'q'],
          ['b', 'q'],
        ],
        returns: 'QuatProductParts',
        doc: '$ab = [$`scalar`$, $`sym`$ + $`cross`$]$: `scalar` $= w_1w_2 - v_1\\cdot v_2$, `sym` $= w_1v_2 + w_2v_1$, `cross` $= v_1\\times v_2$ (the part that changes sign in $ba$)',
      },
      {
        name: 'quatCommutatorAngle',
        args: [
          ['a', 'q'],
          ['b', 'q'],
        ],
        returns: 'number',
        doc: 'the angle in $[0, \\pi]$ between the rotations $ab$ and $ba$ (unit `a`, `b`): 0 when they commute',
      },
      {
        name: 'operationCounts',
        args: [],
        returns: 'OperationCountRow[]',
        doc: "the cost table, counted by running the core's own kernels over a number type that counts its operations: compose `matrix` (`batch.matMul`) 27M 18A, compose `quaternion` (`batch.quatMultiply`) 16M 12A, rotate `matrix` (`batch.matApply`) 9M 6A, rotate `cross-form` ($t = 2v\\times p$, `batch.quatRotate`) 15M 15A, rotate `hamilton-products` ($qpq^*$ as two products) 32M 24A",
      },
      {
        name: 'compositionDriftFloat',
        args: [
          ['q', 'q'],
          ['steps', 'int'],
          ['renormaliseEvery', 'int'],
        ],
        returns: 'FloatDrift',
        doc: 'composes unit `q` with itself `steps` times (1 to $10^6$) in **float**, as a quaternion and as its matrix; every `renormaliseEvery` steps (0: never) divides $q$ by its norm and replaces $R$ by $R(R^TR)^{-1/2}$; sampled at the `steps` that are multiples of $\\lceil$`steps`/100$\\rceil$ and the last: `quatNormError` $\\lVert q_n\\rVert - 1$, `matrixDefect` $\\lVert R_n^TR_n - I\\rVert_F$; `quat`, `matrix`: the last float values',
        custom: true,
      },
    ],
  },
  {
    title: 'Interpolation',
    functions: [
      {
        name: 'lerp',
        args: [
          ['q0', 'q'],
          ['q1', 'q'],
          ['t', 'num'],
        ],
        returns: 'Quat',
        doc: '$(1-t)q_0 + tq_1$, **not** normalized',
      },
      {
        name: 'nlerp',
        args: [
          ['q0', 'q'],
          ['q1', 'q'],
          ['t', 'num'],
        ],
        returns: 'Quat',
        doc: 'LERP normalized, short path',
      },
      {
        name: 'slerp',
        args: [
          ['q0', 'q'],
          ['q1', 'q'],
          ['t', 'num'],
          ['longWay', 'bool', { default: false }],
        ],
        returns: 'Quat',
        doc: 'constant angular speed; short path unless `longWay`',
      },
      {
        name: 'slerpByPower',
        args: [
          ['q0', 'q'],
          ['q1', 'q'],
          ['t', 'num'],
        ],
        returns: 'Quat',
        doc: "the lecture's $q_0(q_0^{-1}q_1)^t$: follows `q1` as given (the long way when $q_0\\cdot q_1<0$)",
      },
      {
        name: 'interpolate',
        args: [
          ['method', 'method'],
          ['q0', 'q'],
          ['q1', 'q'],
          ['t', 'num'],
        ],
        returns: 'Quat',
        doc: "`method`: `'lerp'` (normalized) `'nlerp'` `'slerp'` `'slerp-long'`",
      },
      {
        name: 'angularSpeedAlong',
        args: [
          ['method', 'method'],
          ['q0', 'q'],
          ['q1', 'q'],
          ['samples', 'int'],
        ],
        returns: 'number[]',
        doc: 'angular speed (rad per unit t) at `samples` evenly spaced t in [0, 1]',
        custom: true,
      },
      {
        name: 'slerpNaive',
        args: [
          ['q0', 'q'],
          ['q1', 'q'],
          ['t', 'num'],
        ],
        returns: 'Quat',
        doc: 'the textbook $\\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega}q_0 + \\frac{\\sin(t\\Omega)}{\\sin\\Omega}q_1$, $\\Omega = \\cos^{-1}(q_0\\cdot q_1)$, kept naive: no sign check (the long way when $q_0\\cdot q_1<0$), no small-angle fallback, not renormalized; its relative precision collapses as $\\Omega\\to0$; throws when $\\sin\\Omega$ rounds to 0',
      },
      {
        name: 'interpolationPath',
        args: [
          ['method', 'pathMethod'],
          ['q0', 'q'],
          ['q1', 'q'],
          ['n', 'int'],
          ['options', 'pathOptions', { default: {} }],
        ],
        returns: 'InterpolationPath',
        doc: "the path at `n` (2 to 100000) evenly spaced $t_i = i/(n-1)$: `quats` (4 per point; `'lerp'` as computed, no sign check, its norm sagging below 1), `norms`, `angularSpeed` (rad per unit t, as `angularSpeedAlong`); `'euler'` interpolates the angles `eulerFromQuat(seq, kind, ·)` reads linearly (`options.seq`, `options.kind` required), signed to start at `q0`",
        custom: true,
      },
    ],
  },
  {
    title: 'Keyframes and animation',
    functions: [
      {
        name: 'alignKeySigns',
        args: [['keys', 'q[]']],
        returns: 'Quat[]',
        doc: 'the keys (2 to 64 unit quaternions) each negated when its dot product with the one before is negative: the same rotations, every segment the short way',
        custom: true,
      },
      {
        name: 'squadControlPoints',
        args: [['keys', 'q[]']],
        returns: 'Quat[]',
        doc: "Shoemake's $s_i = q_i\\exp\\bigl(-\\tfrac14(\\log(q_i^{-1}q_{i+1}) + \\log(q_i^{-1}q_{i-1}))\\bigr)$ of the aligned keys; $s_0 = q_0$, $s_{K-1} = q_{K-1}$",
        custom: true,
      },
      {
        name: 'squad',
        args: [
          ['keys', 'q[]'],
          ['controls', 'q[]'],
          ['t', 'num'],
        ],
        returns: 'Quat',
        doc: 'SQUAD at $t\\in[0,1]$, key $i$ at $t = i/(K-1)$: on segment $i$, $\\mathrm{slerp}(\\mathrm{slerp}(q_i,q_{i+1},h), \\mathrm{slerp}(s_i,s_{i+1},h), 2h(1-h))$, $h = (K-1)t - i$, keys aligned first',
        custom: true,
      },
      {
        name: 'piecewiseSlerp',
        args: [
          ['keys', 'q[]'],
          ['t', 'num'],
        ],
        returns: 'Quat',
        doc: '$\\mathrm{slerp}(q_i, q_{i+1}, h)$ on segment $i$ of the aligned keys, $t\\in[0,1]$',
        custom: true,
      },
      {
        name: 'keyframePath',
        args: [
          ['method', 'keyframeMethod'],
          ['keys', 'q[]'],
          ['n', 'int'],
        ],
        returns: 'KeyframePath',
        doc: 'the curve at `n` evenly spaced t in [0, 1]: `quats` (4 per point), `angularVelocity` $\\omega$ in the fixed frame ($\\dot q = \\frac12\\omega q$, 3 per point, rad per unit t, of the segment starting at a key), `angularSpeed` $\\lVert\\omega\\rVert$: piecewise SLERP jumps at the keys, SQUAD does not',
        custom: true,
      },
      {
        name: 'keyframeAngularVelocity',
        args: [
          ['method', 'keyframeMethod'],
          ['keys', 'q[]'],
          ['t', 'num'],
          ['fromLeft', 'bool', { default: false }],
        ],
        returns: 'Vec3',
        doc: '$\\omega$ at `t`; at a key, of the segment ending there (`fromLeft`) or starting there',
        custom: true,
      },
      {
        name: 'dampedSlerpFactor',
        args: [
          ['k', 'num'],
          ['dt', 'num'],
        ],
        returns: 'number',
        doc: '$1 - e^{-k\\,dt}$ (`k` ≥ 0 per second, `dt` ≥ 0 seconds): the frame-rate-independent $t$ of "turn towards a target"',
      },
      {
        name: 'turnTowards',
        args: [
          ['q', 'q'],
          ['target', 'q'],
          ['k', 'num'],
          ['dt', 'num'],
          ['frames', 'int'],
          ['naive', 'bool', { default: false }],
        ],
        returns: 'TurnTowardsFrames',
        doc: '`frames` (0 to 100000) steps of $q \\leftarrow \\mathrm{slerp}(q, \\text{target}, 1 - e^{-k\\,dt})$ from `q`, or of the naive $\\mathrm{slerp}(q, \\text{target}, k\\,dt)$: `quats` (4 per frame, after each frame), `angleToTarget` (rad) after each frame',
        custom: true,
      },
    ],
  },
  {
    title: 'Drift, rigid motions',
    functions: [
      {
        name: 'compositionDrift',
        args: [
          ['axis', 'v3'],
          ['stepAngle', 'rad'],
          ['steps', 'int'],
        ],
        returns: 'DriftReport',
        doc: 'composes one small rotation `steps` times in float and double, as matrices and quaternions',
      },
      {
        name: 'dualQuatFromRotationTranslation',
        args: [
          ['q', 'q'],
          ['t', 'v3'],
        ],
        returns: 'DualQuat',
        doc: 'rotate by `q`, then translate by `t`: $\\sigma = q + \\varepsilon\\frac12 t q$',
      },
      { name: 'dualQuatTranslation', args: [['dq', 'dq']], returns: 'Vec3', doc: '$t = 2\\,d\\,r^*$' },
      {
        name: 'dualQuatMultiply',
        args: [
          ['a', 'dq'],
          ['b', 'dq'],
        ],
        returns: 'DualQuat',
        doc: '`b` first, then `a`',
      },
      {
        name: 'dualQuatTransformPoint',
        args: [
          ['dq', 'dq'],
          ['p', 'v3'],
        ],
        returns: 'Vec3',
        doc: '$r p r^* + t$',
      },
      {
        name: 'dualQuatBlend',
        args: [
          ['dqs', 'dq[]'],
          ['weights', 'num[]'],
        ],
        returns: 'DualQuat',
        doc: "Kavan et al.'s linear blending, signs aligned with `dqs[0]`, normalized",
        custom: true,
      },
    ],
  },
  {
    title: 'Rigid motions, dual numbers, screws (lesson 7)',
    functions: [
      {
        name: 'rigidMotionMatrix',
        args: [
          ['q', 'q'],
          ['t', 'v3'],
        ],
        returns: 'number[]',
        doc: 'the 4×4 matrix $\\begin{bmatrix} R & t \\\\ 0 & 1 \\end{bmatrix}$, 16 numbers row-major',
      },
      {
        name: 'rigidMotionFromMatrix',
        args: [['m', 'm4']],
        returns: 'RigidMotion',
        doc: '`{ q, t }` of a 4×4 matrix; refuses a last row other than 0 0 0 1 or a 3×3 block that is not a rotation',
      },
      {
        name: 'rigidMotionCompose',
        args: [
          ['a', 'motion'],
          ['b', 'motion'],
        ],
        returns: 'RigidMotion',
        doc: '`b` first, then `a` (the matrix product $AB$): $q_a q_b$, $R_a t_b + t_a$',
      },
      {
        name: 'rotationAboutPoint',
        args: [
          ['q', 'q'],
          ['c', 'v3'],
        ],
        returns: 'RigidMotion',
        doc: 'the rotation by `q` about the point `c`: $t = c - R c$',
      },
      {
        name: 'dualNumberProduct',
        args: [
          ['x', 'dn'],
          ['y', 'dn'],
        ],
        returns: 'number[]',
        doc: '$(a + \\varepsilon b)(c + \\varepsilon d) = ac + \\varepsilon(ad + bc)$, as `[real, dual]` ($\\varepsilon^2 = 0$)',
      },
      {
        name: 'dualNumberApply',
        args: [
          ['name', 'dualFunction'],
          ['x', 'dn'],
        ],
        returns: 'number[]',
        doc: "$f(a + \\varepsilon b) = f(a) + \\varepsilon f'(a)\\,b$ for sin, cos, exp, sqrt, square, inverse",
      },
      {
        name: 'dualQuatConjugate',
        args: [['dq', 'dq']],
        returns: 'DualQuat',
        doc: '$\\sigma^* = r^* + \\varepsilon d^*$ (quaternion conjugate of both parts): the inverse motion',
      },
      {
        name: 'dualQuatConjugateCombined',
        args: [['dq', 'dq']],
        returns: 'DualQuat',
        doc: '$\\bar\\sigma^* = r^* - \\varepsilon d^*$: $\\sigma (1 + \\varepsilon p) \\bar\\sigma^*$ moves the point $p$',
      },
      {
        name: 'dualQuatNorm',
        args: [['dq', 'dq']],
        returns: 'DualQuatNorm',
        doc: '$\\lVert\\sigma\\rVert = \\lvert r\\rvert + \\varepsilon\\, r\\cdot d/\\lvert r\\rvert$; unit: real 1, dual 0',
      },
      {
        name: 'dualQuatNormalize',
        args: [['dq', 'dq']],
        returns: 'DualQuat',
        doc: '$\\sigma / \\lVert\\sigma\\rVert$ (dual division): $\\lvert r\\rvert = 1$ and $r \\cdot d = 0$',
      },
      { name: 'dualQuatToMatrix', args: [['dq', 'dq']], returns: 'number[]', doc: 'its 4×4 matrix' },
      {
        name: 'dualQuatFromMatrix',
        args: [['m', 'm4']],
        returns: 'DualQuat',
        doc: 'of a 4×4 rigid-motion matrix (refuses others as `rigidMotionFromMatrix`)',
      },
      {
        name: 'dualQuatScrew',
        args: [['dq', 'dq']],
        returns: 'Screw',
        doc: 'Chasles: rotate by `angle` ∈ [0, π] about the line through `point` (nearest the origin) along `direction`, slide by `slide`; `moment` = point × direction, `pitch` = slide / angle; `pureTranslation` when angle = 0 (direction along t, pitch ∞)',
      },
      {
        name: 'dualQuatFromScrew',
        args: [['screw', 'screw']],
        returns: 'DualQuat',
        doc: 'the motion of a screw (reads angle, slide, direction, point)',
      },
      {
        name: 'sclerp',
        args: [
          ['dq0', 'dq'],
          ['dq1', 'dq'],
          ['t', 'num'],
        ],
        returns: 'DualQuat',
        doc: '$\\sigma_0 (\\sigma_0^* \\sigma_1)^t$: the relative screw scaled by `t`; short path ($\\sigma_1$ negated when $r_0 \\cdot r_1 < 0$)',
      },
      {
        name: 'rigidInterpolationPath',
        args: [
          ['method', 'rigidPathMethod'],
          ['dq0', 'dq'],
          ['dq1', 'dq'],
          ['n', 'int'],
        ],
        returns: 'RigidInterpolationPath',
        doc: '`n` ≥ 2 samples at $t = k/(n-1)$: rotations (4 each) and translations (3 each); sclerp, separate (SLERP + LERP) or dlb',
        custom: true,
      },
      {
        name: 'linearBlendRigid',
        args: [
          ['motions', 'motion[]'],
          ['weights', 'num[]'],
        ],
        returns: 'LinearBlendRigid',
        doc: "$\\sum w_i [R_i\\ t_i]$ entry by entry (LBS), its 3×3 block's determinant and $\\lVert M^TM - I\\rVert_F$: not a rotation",
        custom: true,
      },
    ],
  },
  {
    title: 'Reading a typed number',
    functions: [
      {
        name: 'readNumber',
        args: [
          ['text', 'str'],
          ['unit', 'unit', { default: 'plain' }],
        ],
        returns: 'NumberReading',
        doc: 'the one reader of what a person types in a box (the exercise engine reads answers with it): `{ ok, value }`, or a refusal with its `code`, the `fragment` it is about and its place `at` (docs/conventions.md, "Numbers typed by a student")',
      },
    ],
  },
];

/**
 * The batch entry points (`core.batch`): n items over flat Float64Arrays. `leading` are plain arguments before the
 * arrays; `inputs` name each array with its numbers per item; `out` is the result's numbers per item.
 * @type {readonly { name: string, leading: ArgSpec[], inputs: [string, number][], out: number }[]}
 */
export const BATCH_API = [
  {
    name: 'quatMultiply',
    leading: [],
    inputs: [
      ['a', 4],
      ['b', 4],
    ],
    out: 4,
  },
  { name: 'matrixFromQuat', leading: [], inputs: [['q', 4]], out: 9 },
  { name: 'quatFromMatrix', leading: [], inputs: [['m', 9]], out: 4 },
  {
    name: 'matrixFromEuler',
    leading: [
      ['seq', 'seq'],
      ['kind', 'kind'],
    ],
    inputs: [['angles', 3]],
    out: 9,
  },
  {
    name: 'slerp',
    leading: [],
    inputs: [
      ['q0', 4],
      ['q1', 4],
      ['t', 1],
    ],
    out: 4,
  },
  {
    name: 'quatRotate',
    leading: [],
    inputs: [
      ['q', 4],
      ['v', 3],
    ],
    out: 3,
  },
  { name: 'stereographicFromQuats', leading: [], inputs: [['q', 4]], out: 3 },
  {
    name: 'matMul',
    leading: [],
    inputs: [
      ['a', 9],
      ['b', 9],
    ],
    out: 9,
  },
  {
    name: 'matApply',
    leading: [],
    inputs: [
      ['m', 9],
      ['v', 3],
    ],
    out: 3,
  },
];

/**
 * The batch samplers (`core.batch.<name>(n, seed, ...leading, out?)`): n rotations drawn with the core's seeded PRNG
 * (the exercises' xoshiro256**), 4 numbers per item; a seed (a whole number from 0 to 2^53) gives the same numbers
 * in every browser (natively too, up to the last bit of sin and cos).
 * @type {readonly { name: string, leading: ArgSpec[], out: number, doc: string }[]}
 */
export const BATCH_SAMPLERS = [
  {
    name: 'randomQuatsUniform',
    leading: [],
    out: 4,
    doc: "uniform over rotations (Haar), Shoemake's method; sign as drawn ($w \\ge 0$ not forced)",
  },
  {
    name: 'randomQuatsEulerUniform',
    leading: [['seq', 'seq']],
    out: 4,
    doc: 'intrinsic Euler angles of `seq` each uniform in its range (outer $[-\\pi, \\pi)$, middle $[0, \\pi]$ or $[-\\frac\\pi2, \\frac\\pi2]$): the naive way, NOT uniform',
  },
];

/** Every function of the table, in order. */
export const CORE_FUNCTIONS = CORE_API.flatMap((group) => group.functions);
